"""The whole pipeline in one place: command → goals → plan → tree → execution, for the CLI to call."""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Sequence

from cogplan.errors import CogplanError, ModelReaderFailed, UsageError
from cogplan.goals import GoalStages, intents_to_goals, left_as_commanded, tidy_goals
from cogplan.world import Atom, Scene, WorldState

Chooser = Callable[[str, Sequence[str], Sequence[str]], str]


@dataclass(frozen=True)
class Understanding:
    """A command as cogplan understood it: the parse and the goal stages it yields."""

    command: str
    parsed: Any  # cogplan.language.ParsedCommand; None when the language model read the command
    goals: GoalStages
    reader: str = "spacy"  # which reader produced the goals: "spacy" (the rules) or "llm"
    reader_note: str | None = None  # why the model's goals were not taken, when it was asked
    answer: Any = None  # cogplan.language.questions.Answer: a question, answered; nothing is to be done
    named: tuple = ()  # what a reading without a parse named, for "it" next (shorthand's: the place, then the thing)
    constraints: Any = None  # cogplan.language.constraints.Constraints: what no plan may do on the way
    habits: tuple = ()  # cogplan.language.habits.Habit: the household's habits in force after this command
    noted: tuple = ()  # the habits this command stated

    @property
    def mentions(self) -> tuple:
        """What this command named, for "it" in the next one (a session's)."""
        if self.named:
            return self.named
        if self.answer is not None:
            from cogplan.language.references import Mention

            return (Mention(self.answer.about, len(self.answer.about) > 1, "object"),) if self.answer.about else ()
        if self.parsed is not None:
            return tuple(self.parsed.mentions)
        from cogplan.language.llm import mentions_in_goals

        return mentions_in_goals(self.goals)

    def reader_fields(self) -> dict:
        """What the JSON output says of the reader."""
        return {"reader": self.reader, **({"reader_note": self.reader_note} if self.reader_note else {})}


@dataclass(frozen=True)
class CommandPlan:
    """The plan of every stage, found by planning each from the state the one before leaves."""

    understanding: Understanding
    stage_plans: tuple[Any, ...]  # cogplan.planning.PlanResult per stage, the tidy stage last if any
    final_state: WorldState  # what the plan's effects predict, not an observation
    scene: Scene | None = None
    tidy: tuple[Atom, ...] = ()  # what the last stage undoes to leave things as found

    @property
    def actions(self) -> tuple:
        return tuple(action for plan in self.stage_plans for action in plan.actions)

    @property
    def optimal(self) -> bool:
        """Every stage's plan proven shortest (the whole may still be longer than one plan for all stages)."""
        return all(plan.optimal for plan in self.stage_plans)

    def tree(self, retries: int | None = None):
        from cogplan.planning import action_parameters
        from cogplan.trees import compile_plan_to_tree
        from cogplan.trees.compiler import DEFAULT_RETRIES, no_recovery

        recoverable = self.scene.domain.recovers if self.scene is not None else no_recovery
        parameters = action_parameters(self.scene) if self.scene is not None else None
        return compile_plan_to_tree(self.actions, retries=retries or DEFAULT_RETRIES, recoverable=recoverable,
                                    parameters=parameters)


@dataclass
class RunOutcome:
    """A finished run: the execution report and the figures around it."""

    understanding: Understanding | None
    report: Any  # cogplan.trees.ExecutionReport
    backend: str
    wall_time_s: float
    extras: dict = field(default_factory=dict)


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped `run_command`'s run: still a KeyboardInterrupt, carrying the outcome up to the stop
    (its report's error an Interrupted, its steps ending with the one stopped)."""

    def __init__(self, outcome: RunOutcome) -> None:
        super().__init__(outcome.report.error.message if outcome.report.error is not None else "interrupted")
        self.outcome = outcome


def understand(
    command: str, scene: Scene, state: WorldState | None = None, choose: Chooser | None = None, mentions: Sequence = (),
    nlu: str = "spacy", habits: Sequence = (),
) -> Understanding:
    """Parse and ground a command, then turn it into goal stages; `mentions` are an earlier command's, for "it";
    `habits` the household's habits said before (the understanding carries those in force after it).

    `nlu` names the reader: ``spacy`` the rules; ``llm`` the language model first, the rules when its
    goals fail the checks; ``auto`` the model only for a command the rules refuse as unparseable or
    naming an unknown object. Whenever the model's goals are not taken, the rules' answer (or
    error) stands, with a `reader_note` saying why.
    """
    from cogplan.language.llm import ASKED_KINDS, READERS, read_with_model

    if nlu not in READERS:
        raise UsageError(f"--nlu takes {', '.join(READERS)}, not {nlu!r}")
    state = state or scene.initial_state
    note = None
    if nlu == "llm":
        try:
            return Understanding(command, None, read_with_model(command, scene, state), reader="llm",
                                 habits=tuple(habits))
        except ModelReaderFailed as failure:
            note = f"the language model's goals were not used: {failure.message}"
    try:
        return replace(_read_by_rules(command, scene, state, choose, mentions, habits), reader_note=note)
    except CogplanError as refusal:
        if nlu == "auto" and refusal.kind in ASKED_KINDS:
            try:
                return Understanding(command, None, read_with_model(command, scene, state), reader="llm",
                                     habits=tuple(habits))
            except ModelReaderFailed as failure:
                note = f"the language model's goals were not used: {failure.message}"
        refusal.reader_note = note
        raise


def _read_by_rules(command: str, scene: Scene, state: WorldState, choose: Chooser | None,
                   mentions: Sequence, habits: Sequence = ()) -> Understanding:
    from cogplan.language.constraints import check_goals, split_constraints
    from cogplan.language.habit_places import place_by_habit
    from cogplan.language.habits import in_force, read_statements

    said = read_statements(command, scene, state, mentions, choose)
    habits = in_force(habits, said.stated)
    if not said.rest:  # only statements: noted, nothing to do
        from cogplan.language.habits import acknowledgement
        from cogplan.language.questions import Answer

        noted = Answer(command, acknowledgement(said.stated), ())
        return Understanding(command, None, GoalStages((), scene), answer=noted, named=said.named, habits=habits,
                             noted=said.stated)
    mentions = (*mentions, *said.named)
    placed = place_by_habit(said.rest, scene, state, mentions, habits, choose)
    text, constraints = split_constraints(placed.text, scene, state, mentions)
    understanding = replace(_read_the_rest(command, text, scene, state, placed.choose, mentions),
                            habits=habits, noted=said.stated)
    if not constraints:
        return understanding
    check_goals(constraints, [goal for stage in understanding.goals.stages for goal in stage])
    return replace(understanding, constraints=constraints)


def _read_the_rest(command: str, text: str, scene: Scene, state: WorldState, choose: Chooser | None,
                   mentions: Sequence) -> Understanding:
    from cogplan.language import parse_command
    from cogplan.language.questions import read_question
    from cogplan.language.shorthand import read_shorthand

    answer = read_question(text, scene, state, mentions)
    if answer is not None:
        return Understanding(command, None, GoalStages((), scene), answer=answer)
    put_down = read_shorthand(text, scene, state, mentions)
    if put_down is not None:
        goals, named = put_down
        return Understanding(command, None, goals, named=named)

    parsed = parse_command(text, scene, state, choose=choose, mentions=mentions)
    return Understanding(command, parsed, intents_to_goals(parsed.stages, scene))


def plan_command(
    command: str, scene: Scene, planner: str, timeout: float, choose: Chooser | None = None,
    state: WorldState | None = None, mentions: Sequence = (), nlu: str = "spacy", habits: Sequence = (),
) -> CommandPlan:
    """Plan every stage of a command from `state` (the scene's initial state by default), leaving things as there."""
    from cogplan.planning import plan_for_goals, settle_choices

    from cogplan.errors import PlanningTimeout, Unsolvable

    found = scene.initial_state if state is None else state
    understanding = understand(command, scene, found, choose=choose, mentions=mentions, nlu=nlu, habits=habits)
    named = left_as_commanded(understanding.goals.stages, scene)
    state = found
    plans = []
    tidied: list[Atom] = []
    stages = understanding.goals.cumulative()
    # Each later stage also undoes what the ones before left, and a last stage what the last left.
    for index, goals in enumerate([*stages, stages[-1]] if stages else []):
        goals = settle_choices(goals, state, scene)
        tidy = () if index == 0 else tuple(
            a for a in tidy_goals(scene, found, state, goals, named) if a not in goals)
        if index == len(stages) and not tidy:
            break
        try:
            planning = understanding.constraints.planning_state(state) if understanding.constraints else state
            plan = plan_for_goals(scene, planning, goals + tidy, planner=planner, timeout=timeout)
        except (Unsolvable, PlanningTimeout):
            if index == len(stages):
                break
            plan, tidy = plan_for_goals(scene, state, goals, planner=planner, timeout=timeout), ()
        for action in plan.actions:
            state = action.apply(state)
        plans.append(plan)
        tidied.extend(a for a in tidy if a not in tidied)
    return CommandPlan(understanding, tuple(plans), state, scene, tuple(tidied))


def run_command(
    command: str,
    scene: Scene,
    backend_name: str,
    planner: str,
    timeout: float,
    retries: int,
    max_replans: int,
    backend_options: dict | None = None,
    on_event: Callable | None = None,
    choose: Chooser | None = None,
    prepare_backend: Callable | None = None,
    nlu: str = "spacy",
) -> RunOutcome:
    """Understand, then plan and execute stage after stage on a new backend, replanning on failure.

    Ctrl-C during execution raises RunInterrupted with the outcome so far, once the backend is closed.
    """
    from cogplan.backends import create_backend
    from cogplan.planning import plans_remembered
    from cogplan.trees import ExecutionInterrupted

    started = time.monotonic()
    stop = None
    with plans_remembered():  # choosing a candidate plans what executing it plans again
        understanding = understand(command, scene, choose=choose, nlu=nlu)
        backend = create_backend(backend_name, scene, **(backend_options or {}))
        try:
            if prepare_backend is not None:
                prepare_backend(backend)
            if understanding.answer is not None:  # answered from what the robot observes, not the file
                from cogplan.language.questions import read_question

                understanding = replace(understanding, answer=read_question(command, scene, backend.perceive_state())
                                        or understanding.answer)  # a statement's acknowledgement stays
            try:
                report = execute_understanding(
                    understanding, scene, backend, planner, timeout, retries, max_replans, scene.initial_state, on_event)
            except ExecutionInterrupted as interrupted:
                report, stop = interrupted.report, interrupted
            extras = _backend_figures(backend)
        finally:
            backend.close()
    recording = getattr(backend, "recording_path", None)
    if recording:
        extras["recording"] = str(recording)
    outcome = RunOutcome(understanding, report, backend_name, time.monotonic() - started, extras)
    if stop is not None:
        raise RunInterrupted(outcome) from stop
    return outcome


def execute_understanding(
    understanding: Understanding,
    scene: Scene,
    backend,
    planner: str,
    timeout: float,
    retries: int,
    max_replans: int,
    found: WorldState,
    on_event: Callable | None = None,
    recover: bool = True,
):
    """Plan and execute an understood command on a backend that is already running (an ExecutionReport).

    What the command opens or takes on the way is put back as it was in `found`; without
    `recover`, no step gets a recovery branch.
    """
    from cogplan.planning import plan_for_goals, settle_choices
    from cogplan.trees import ExecutionReport, execute_stages

    if understanding.answer is not None:  # a question: answered, nothing done
        return ExecutionReport(success=True, final_state=backend.perceive_state())

    kept = understanding.constraints

    def plan(state: WorldState, goals: Sequence[Atom]):
        planning = kept.planning_state(state) if kept else state
        return plan_for_goals(scene, planning, settle_choices(goals, state, scene), planner=planner, timeout=timeout)

    named = left_as_commanded(understanding.goals.stages, scene)

    def tidy(state: WorldState, goals: Sequence[Atom]):
        return tidy_goals(scene, found, state, goals, named)

    return execute_stages(
        understanding.goals.cumulative(), backend, plan, retries=retries, max_replans=max_replans,
        on_event=on_event, recoverable=scene.domain.recovers if recover else (lambda name: False), tidy=tidy,
    )


def unfinished_payload(command: str, error: CogplanError | None = None, **fields: Any) -> dict:
    """What `cogplan plan|run --json` prints for a command that came to nothing: no goals, no plan."""
    return {"command": command, "goals": [], "plan": [], "success": False, "final_state": [], "replans": 0,
            **({"error": error.to_json()} if error is not None else {}), **fields}


def plan_payload(result: CommandPlan) -> dict:
    """The JSON object `cogplan plan --json` prints for a planned command."""
    from cogplan.trees import render_tree

    understanding = result.understanding
    return {
        "command": understanding.command,
        "goals": understanding.goals.as_strings(),
        "plan": [str(action) for action in result.actions],
        "success": True,
        "final_state": result.final_state.sorted_strings() if result.final_state is not None else [],
        "replans": 0,
        "error": None,
        "tree": render_tree(result.tree(), "unicode"),
        "tidy": [str(atom) for atom in result.tidy],
        "engines": [plan.planner for plan in result.stage_plans],
        "optimal": result.optimal,
        **understanding.reader_fields(),
        **({"answer": understanding.answer.to_json()} if understanding.answer is not None else {}),
        **({"constraints": understanding.constraints.to_json()} if understanding.constraints else {}),
        **habits_fields(understanding),
    }


def describe_plan(payload: dict, planner: str = "auto") -> str:
    """`cogplan plan`'s text: the goals by stage, the validated plan and its tree, from `plan_payload`."""
    if payload.get("answer"):
        return f"Question: {payload['command']}\nAnswer: {payload['answer']['text']}"
    lines = [f"Command: {payload['command']}", "Goals:"]
    lines += [f"  stage {number}: {' '.join(stage)}" for number, stage in enumerate(payload["goals"], start=1)]
    if payload["tidy"]:
        lines.append(f"  then, to leave things as found: {' '.join(payload['tidy'])}")
    engines = ", ".join(dict.fromkeys(payload["engines"])) or planner
    quality = "proven optimal" if payload["optimal"] else "not proven optimal"
    lines.append(f"Plan ({len(payload['plan'])} steps, {engines}, {quality}, validated):")
    lines += [f"  {number}. {step}" for number, step in enumerate(payload["plan"], start=1)]
    lines += ["Tree:", payload["tree"].rstrip("\n")]
    if payload.get("pddl"):
        lines.append(f"PDDL written: {' '.join(payload['pddl'])}")
    return "\n".join(lines)


def run_payload(outcome: RunOutcome) -> dict:
    """The JSON object `cogplan run --json` prints for a finished run (without its record's path)."""
    report = outcome.report
    goals = outcome.understanding.goals if outcome.understanding is not None else None
    payload = {
        "command": outcome.understanding.command if outcome.understanding is not None else "",
        "goals": goals.as_strings() if goals is not None else [],
        "plan": report.executed,
        "success": report.success,
        "final_state": report.final_state.sorted_strings() if report.final_state is not None else [],
        "replans": report.replans,
        "error": None,
        "plans": report.plans, "steps": getattr(report, "steps", []), "backend": outcome.backend, "ticks": report.ticks,
        "tidied": report.tidied, "notes": report.notes,
        "retries": getattr(report, "retries", 0), "incidents": getattr(report, "incidents", []),
        **(outcome.understanding.reader_fields() if outcome.understanding is not None else {}),
    }
    if outcome.understanding is not None and outcome.understanding.answer is not None:
        payload["answer"] = outcome.understanding.answer.to_json()
    if outcome.understanding is not None and outcome.understanding.constraints:
        payload["constraints"] = outcome.understanding.constraints.to_json()
    payload.update(habits_fields(outcome.understanding))
    payload.update(outcome.extras)
    payload["wall_time_s"] = round(outcome.wall_time_s, 3)
    return payload


def habits_fields(understanding: Understanding | None) -> dict:
    """The JSON's habits in force for a command, and those it stated."""
    if understanding is None:
        return {"habits": []}
    return {"habits": [habit.to_json() for habit in understanding.habits],
            **({"noted": [habit.to_json() for habit in understanding.noted]} if understanding.noted else {})}


def _backend_figures(backend) -> dict:
    """Simulated seconds and the wall seconds spent simulating them, where the backend simulates."""
    figures = {}
    for name, key in (("sim_time_s", "sim_time_s"), ("wall_time_s", "physics_wall_time_s")):
        value = getattr(backend, name, None)
        if value is not None:
            figures[key] = round(float(value), 3)
    return figures


def _runs_of(texts: Sequence[str]) -> list[tuple[str, int]]:
    """Consecutive repeats folded: ["a", "a", "b"] -> [("a", 2), ("b", 1)]."""
    runs: list[tuple[str, int]] = []
    for text in texts:
        if runs and runs[-1][0] == text:
            runs[-1] = (text, runs[-1][1] + 1)
        else:
            runs.append((text, 1))
    return runs


_STEP_WORDS = {"succeeded": "done", "failed": "failed", "cancelled": "stopped while running",
               "skipped": "not needed: its effects held"}


def _steps_up_to_the_end(report) -> list[str]:
    """A run that did not succeed: each step begun and what became of it, then what was planned and not begun."""
    steps = getattr(report, "steps", [])
    if not steps and not report.plans:
        return []
    staged = len({step["stage"] for step in steps}) > 1
    lines = ["Steps, in order:"]
    lines += [f"  {number}. {step['action']}: {_STEP_WORDS.get(step['status'], step['status'])}"
              + (f" (stage {step['stage'] + 1})" if staged else "")
              for number, step in enumerate(steps, start=1)]
    if not steps:
        lines.append("  none begun")
    if report.plans:
        begun = sum(1 for step in steps if step.get("plan") == len(report.plans) - 1)
        left = report.plans[-1][begun:]
        if left:
            lines.append("Planned and not begun: " + ", ".join(left) + ".")
    return lines


def describe_run(outcome: RunOutcome) -> str:
    """A short account for the operator of what was done."""
    report = outcome.report
    if outcome.understanding is not None and outcome.understanding.answer is not None:
        return outcome.understanding.answer.text
    lines = []
    if report.success:
        lines.append(f"Done: {outcome.understanding.command!r} on the {outcome.backend} backend.")
    else:
        lines.append(f"Not done: {outcome.understanding.command!r} on the {outcome.backend} backend.")
    if report.executed:
        lines.append("Carried out: " + ", ".join(report.executed) + ".")
    else:
        lines.append("Nothing needed doing: the goal already held." if report.success else "No step succeeded.")
    if not report.success:
        lines.extend(_steps_up_to_the_end(report))
    if report.replans:
        lines.append(f"Replanned {report.replans} time(s) from the observed state.")
    incidents = getattr(report, "incidents", [])
    if incidents:
        lines.append("What went wrong on the way, and what was done about it:")
        for text, count in _runs_of(incidents):
            lines.append(f"  - {text}" + (f" ({count} times)" if count > 1 else ""))
    if report.tidied:
        lines.append("Left as found: " + " ".join(report.tidied) + ".")
    lines.extend(f"Note: {note}" for note in report.notes)
    if outcome.understanding is not None and outcome.understanding.noted:
        lines.append("Noted: " + "; ".join(habit.text for habit in outcome.understanding.noted) + ".")
    if outcome.understanding is not None and outcome.understanding.constraints:
        lines.append("Kept to: " + "; ".join(outcome.understanding.constraints.said) + ".")
    goals = outcome.understanding.goals.final
    if goals:
        held = [str(atom) for atom in goals if report.final_state.holds(atom)]
        lines.append("Now true: " + (" ".join(held) if held else "none of the goals") + ".")
    if report.error is not None:
        lines.append(f"Reason: {report.error.message}")
    return "\n".join(lines)
