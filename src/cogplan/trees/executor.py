"""Executes goal stages: plan, compile, tick the tree against a backend, and replan from what is observed."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, Sequence

import py_trees
from py_trees.common import Status

from cogplan.backends.base import Backend
from cogplan.events import Event, EventKind, StepStatus
from cogplan.errors import CannotBeDone, CogplanError, ExecutionFailed, Interrupted, PlanningTimeout, Unsolvable
from cogplan.trees.behaviours import STATE_KEY, Recover, RunAction, TimeLimit
from cogplan.trees.compiler import DEFAULT_RETRIES, Recoverable, no_recovery, compile_plan_to_tree
from cogplan.trees.render import render_tree
from cogplan.world import Atom, GroundAction, WorldState

DEFAULT_MAX_REPLANS = 3
DEFAULT_MAX_TICKS = 200_000


class _Plan(Protocol):
    actions: tuple[GroundAction, ...]


Planner = Callable[[WorldState, Sequence[Atom]], _Plan]
# What to undo to leave things as found (see goals.tidy_goals): (observed state, stage goals) -> atoms.
Tidier = Callable[[WorldState, Sequence[Atom]], Sequence[Atom]]


@dataclass
class ExecutionReport:
    """What happened in a run, for the JSON output and the account to the operator."""

    success: bool = False
    plans: list[list[str]] = field(default_factory=list)
    executed: list[str] = field(default_factory=list)  # steps that succeeded, in order
    replans: int = 0
    ticks: int = 0
    final_state: WorldState | None = None
    error: CogplanError | None = None
    tidied: list[str] = field(default_factory=list)  # atoms made true again to leave things as found
    notes: list[str] = field(default_factory=list)
    retries: int = 0  # attempts of a step after its first
    incidents: list[str] = field(default_factory=list)  # what went wrong, and what was done, in plain words
    # Tidying given up on at the end, the command done: {"goals": [atoms], "why": the reason}.
    tidy_left: list[dict] = field(default_factory=list)
    # Every step begun, in order: {"action", "status" (a StepStatus), "stage", "plan" (its index in plans)}.
    steps: list[dict] = field(default_factory=list)


# A py_trees status that ends a step or an action, in the protocol's words.
_STATUS_OF = {Status.SUCCESS: StepStatus.SUCCEEDED, Status.FAILURE: StepStatus.FAILED}


class ExecutionInterrupted(KeyboardInterrupt):
    """Ctrl-C (or a cancel) stopped the run: still a KeyboardInterrupt, carrying the report up to the stop.

    The report's error is an Interrupted naming the step that was stopped; its `steps` end with it.
    """

    def __init__(self, report: ExecutionReport) -> None:
        super().__init__(report.error.message if report.error is not None else "interrupted")
        self.report = report


def execute_stages(
    stages: Sequence[Sequence[Atom]],
    backend: Backend,
    planner: Planner,
    retries: int = DEFAULT_RETRIES,
    max_replans: int = DEFAULT_MAX_REPLANS,
    max_ticks: int = DEFAULT_MAX_TICKS,
    on_event: Callable[[Event], None] | None = None,
    recoverable: Recoverable = no_recovery,
    tidy: Tidier | None = None,
) -> ExecutionReport:
    """Reach each stage's goals in turn; planning errors end the run, failures trigger replanning.

    `stages` are the goals that must hold after each stage (see GoalStages.cumulative). With
    `tidy`, each later stage also undoes what the stages before it left (a container open, a
    tool out), and a last stage what the last one left, planned with the stage's goals so that
    a door is shut while the robot stands at it. Tidying never fails a command: it replans on a
    budget of its own, and what it cannot do is put off to the end, then left, with a note, an
    incident and an entry in `tidy_left`; the stage's goals, if they no longer hold, are reached
    alone on theirs (`max_replans` for the goals of the whole command).
    """
    report = ExecutionReport()
    emit = _timestamped(on_event or (lambda event: None), backend)
    blackboard = py_trees.blackboard.Client(name="executor")
    blackboard.register_key(key=STATE_KEY, access=py_trees.common.Access.WRITE)
    run = dict(backend=backend, planner=planner, retries=retries, max_ticks=max_ticks,
               report=report, blackboard=blackboard, emit=emit, recoverable=recoverable)
    budget = _Budget(max_replans)  # the goals'; tidying's attempts have budgets of their own
    try:
        for index, goals in enumerate(stages):
            if tidy is None or index == 0:
                _run_stage(index, tuple(goals), budget=budget, **run)
            else:
                _tidy_stage(index, tuple(goals), tidy, run, budget)
        if tidy is not None and stages:
            _tidy_stage(len(stages), tuple(stages[-1]), tidy, run, budget, name="tidy up")
        report.success = True
    except CogplanError as error:
        report.error = error
    except KeyboardInterrupt as stop:  # the tree has been stopped (see _run_stage); the caller decides what next
        stopped = [step["action"] for step in report.steps if step["status"] == StepStatus.CANCELLED]
        during = f" during {stopped[-1]}" if stopped else ""
        report.error = Interrupted(f"interrupted{during}: the world is as the robot left it")
        report.final_state = backend.perceive_state()
        raise ExecutionInterrupted(report) from stop
    report.final_state = backend.perceive_state()
    return report


@dataclass
class _Budget:
    """Replans allowed, and those spent."""

    limit: int
    spent: int = 0


def _tidy_stage(index: int, goals: tuple, tidy: Tidier, run: dict, budget: _Budget, name: str | None = None) -> None:
    """Run a stage with what tidying adds to it, on a replan budget of its own. When the additions cannot
    be planned or done, they are put off to the end (a door an item lies in the way of shuts then), and
    there left as they are, the command done; the stage's goals, if they do not hold, are reached alone."""
    report, backend = run["report"], run["backend"]
    extra = tuple(atom for atom in tidy(backend.perceive_state(), goals) if atom not in goals)
    if not extra:
        if name is None:
            _run_stage(index, goals, budget=budget, **run)
        return
    try:
        _run_stage(index, goals + extra, name=name, budget=_Budget(budget.limit), **run)
    except (Unsolvable, PlanningTimeout, CannotBeDone, ExecutionFailed) as error:
        state = backend.perceive_state()
        left = [str(atom) for atom in extra if not state.holds(atom)] or [str(atom) for atom in extra]
        at_the_end = name is not None
        report.notes.append(f"{'left as it is' if at_the_end else 'put off to the end'}: {' '.join(left)} "
                            f"({error.message})")
        if at_the_end:
            report.tidy_left.append({"goals": left, "why": error.message})
            report.incidents.append(f"tidying was given up, the command done: {' '.join(left)} left ({error.message})")
        if not state.holds_all(goals):
            _run_stage(index, goals, budget=budget, **run)
        return
    report.tidied.extend(str(atom) for atom in extra if str(atom) not in report.tidied)


def _run_stage(
    index, goals, backend, planner, retries, budget: _Budget, max_ticks, report, blackboard, emit, recoverable,
    name: str | None = None,
) -> None:
    attempts = 0
    hopeless: dict[str, tuple[str, WorldState]] = {}  # action -> why it cannot be done, and the state it failed in
    while True:
        state = backend.perceive_state()
        if state.holds_all(goals):
            emit(Event(EventKind.STAGE_DONE, index, "goals hold: " + " ".join(map(str, goals))))
            return
        if attempts > 0:
            if budget.spent >= budget.limit:
                raise ExecutionFailed(
                    f"{name or f'stage {index + 1}'} failed after {budget.spent} replan(s); still unmet: "
                    + " ".join(map(str, state.unmet(goals))),
                    [str(atom) for atom in state.unmet(goals)],
                )
            report.replans += 1
            budget.spent += 1
            emit(Event(EventKind.REPLAN, index, f"replanning from the observed state (replan {report.replans})",
                                data={"replan": report.replans, "unmet": [str(a) for a in state.unmet(goals)]}))
        attempts += 1
        plan = planner(state, goals)
        _give_up_on_repeats(plan.actions, hopeless, state, goals)
        steps = [str(action) for action in plan.actions]
        report.plans.append(steps)
        if attempts > 1:
            report.incidents.append(
                "the robot replanned from what it saw and went on with " + (", ".join(steps) or "nothing left to do"))
        root = compile_plan_to_tree(plan.actions, retries=retries, name=name or f"stage {index + 1}", recoverable=recoverable)
        tree = py_trees.trees.BehaviourTree(root)
        tree.setup(backend=backend)
        blackboard.set(STATE_KEY, state)
        emit(Event(EventKind.PLAN, index, "plan: " + " ".join(steps), render_tree(root), data={"steps": steps}))
        monitor = _Monitor(root, backend, report, index, emit, state)
        log = _StepLog(root, plan.actions, report, index, len(report.plans) - 1)
        try:
            _tick_until_done(tree, root, max_ticks, report, index, emit, monitor, log)
        except KeyboardInterrupt:  # Ctrl-C: the running skill is cancelled and the robot halts where it is
            log.stopped()
            root.stop(Status.INVALID)
            monitor.after_tick()
            raise
        tree.shutdown()
        cannot = {str(node.action): node.cannot for node in root.iterate() if isinstance(node, RunAction) and node.cannot}
        if cannot:
            failed_in = backend.perceive_state()
            hopeless.update((action, (why, failed_in)) for action, why in cannot.items())


def _give_up_on_repeats(actions: Sequence[GroundAction], hopeless: dict[str, tuple[str, WorldState]],
                        state: WorldState, goals: Sequence[Atom]) -> None:
    """A replan that would run again an action that said it cannot be done, in the state it said
    so, would fail the same way: the run ends, saying plainly what cannot be done and why."""
    for action in actions:
        why, failed_in = hopeless.get(str(action), (None, None))
        if why is not None and failed_in.facts == state.facts:
            raise CannotBeDone(f"{action} cannot be done: {why}", [str(atom) for atom in state.unmet(goals)])


class _StepLog:
    """Puts each step of a plan's tree in the report once, as it ends (or is stopped)."""

    def __init__(self, root, actions, report: ExecutionReport, stage: int, plan: int):
        self.steps = list(zip(root.children, actions))  # the compiler makes one child per action, in order
        self.report, self.stage, self.plan = report, stage, plan
        self.logged: set = set()

    def ended(self) -> list:
        """The steps that ended since the last call, logged."""
        ended = []
        for step, action in self.steps:
            if step.status not in (Status.SUCCESS, Status.FAILURE) or step.id in self.logged:
                continue
            skipped = step.children[0].status is Status.SUCCESS  # its effects held already
            if step.status is Status.SUCCESS and not skipped:
                self.report.executed.append(str(action))
            self._log(step, action, StepStatus.SKIPPED if skipped else _STATUS_OF[step.status])
            ended.append(step)
        return ended

    def stopped(self) -> None:
        """Before the tree is stopped: what had ended, and the step that was running, cancelled."""
        self.ended()
        for step, action in self.steps:
            if step.status is Status.RUNNING and step.id not in self.logged:
                self._log(step, action, StepStatus.CANCELLED)

    def _log(self, step, action, status: StepStatus) -> None:
        self.logged.add(step.id)
        self.report.steps.append({"action": str(action), "status": status, "stage": self.stage, "plan": self.plan})


def _timestamped(emit: Callable[[Event], None], backend: Backend) -> Callable[[Event], None]:
    """`emit` with the backend's simulated time put in each event's data (where it simulates)."""
    def stamped(event: Event) -> None:
        clock = getattr(backend, "sim_time_s", None)
        if clock is not None and "t" not in event.data:
            event.data["t"] = round(float(clock), 3)
        emit(event)
    return stamped


class _Monitor:
    """Turns what changed in the tree and the world during a tick into events and incidents:
    actions started and ended, retries, recoveries, time-outs, faults the backend reports and
    atoms perception saw appear or vanish."""

    def __init__(self, root, backend: Backend, report: ExecutionReport, stage: int, emit, state: WorldState):
        self.root, self.backend, self.report, self.stage, self.emit = root, backend, report, stage, emit
        self.seen: dict[Any, tuple[int, Status]] = {}
        self._before: dict[Any, tuple[int, Status]] = {}
        self.state = state
        self.last_failure: dict[Any, str] = {}

    def after_tick(self) -> None:
        # In the order things happened: ends of what ran on, starts, what the world did, quick ends.
        changed = [node for node in self.root.iterate()
                   if isinstance(node, (RunAction, Recover)) and self._changed(node)]
        for node in changed:
            if node.starts == self._before[node.id][0]:
                self._ended(node)
        started = [node for node in changed if node.starts > self._before[node.id][0]]
        for node in started:
            self._started(node)
        for incident in getattr(self.backend, "take_incidents", lambda: [])():
            kind = EventKind(incident.get("kind", EventKind.FAULT))
            self.emit(Event(kind, self.stage, incident["message"], data=dict(incident)))
            self.report.incidents.append(incident["message"])
        for node in started:
            self._ended(node)
        for node in self.root.iterate():
            if isinstance(node, TimeLimit) and node.timed_out and self.seen.get(node.id) != (0, Status.FAILURE):
                self.seen[node.id] = (0, Status.FAILURE)
                self.emit(Event(EventKind.TIMEOUT, self.stage, f"{node.decorated.name}: {node.feedback_message}",
                                         data={"action": node.decorated.name}))
                self.report.incidents.append(f"{node.decorated.name} ran past its time limit and was stopped")

    @staticmethod
    def _label(node) -> str:
        return f"recovering from {node.action}" if isinstance(node, Recover) else str(node.action)

    def _changed(self, node) -> bool:
        before = self.seen.get(node.id, (0, Status.INVALID))
        now = (node.starts, node.status)
        self._before[node.id] = before
        self.seen[node.id] = now
        return now != before

    def _started(self, node) -> None:
        action = str(node.action)
        if isinstance(node, Recover):
            self.emit(Event(EventKind.RECOVERY, self.stage, f"{action}: back to a safe pose",
                                     data={"action": action}))
            self.report.incidents.append(f"after {action} failed, the arm went back to a safe pose")
        elif node.starts > 1:
            self.report.retries += 1
            why = self.last_failure.get(node.id, "it failed")
            self.emit(Event(EventKind.RETRY, self.stage, f"{action}: attempt {node.starts}",
                                     data={"action": action, "attempt": node.starts}))
            self.report.incidents.append(f"{action} was tried again after {why}")
        self.emit(Event(EventKind.ACTION_START, self.stage, self._label(node),
                                 data={"action": action, "attempt": node.starts, "recover": isinstance(node, Recover)}))

    def _ended(self, node) -> None:
        before = self._before[node.id]
        action = str(node.action)
        if node.status in (Status.SUCCESS, Status.FAILURE) or (node.status is Status.INVALID and before[1] is Status.RUNNING):
            status = StepStatus.CANCELLED if node.status is Status.INVALID else _STATUS_OF[node.status]
            if node.status is Status.FAILURE:
                self.last_failure[node.id] = "it failed: " + node.feedback_message.removeprefix("failed: ")
            self.emit(Event(EventKind.ACTION_END, self.stage, f"{self._label(node)}: {status} ({node.feedback_message})",
                                     data={"action": action, "status": status, "feedback": node.feedback_message,
                                           "recover": isinstance(node, Recover)}))
            self._state_change()

    def _state_change(self) -> None:
        state = self.backend.perceive_state()
        added = sorted(str(a) for a in state.facts - self.state.facts)
        removed = sorted(str(a) for a in self.state.facts - state.facts)
        self.state = state
        if added or removed:
            self.emit(Event(EventKind.STATE, self.stage, " ".join([f"+{a}" for a in added] + [f"-{a}" for a in removed]),
                                     data={"added": added, "removed": removed}))


def _tick_until_done(tree, root, max_ticks, report, index, emit, monitor: _Monitor, log: _StepLog) -> Status:
    last_feedback = ""
    while True:
        tree.tick()
        report.ticks += 1
        monitor.after_tick()
        emit(Event(EventKind.TICK, index, "", data={"root": root}))  # for live viewers; traces keep no ticks
        tip = root.tip()
        if isinstance(tip, (RunAction, Recover)) and tip.status is Status.RUNNING and tip.feedback_message != last_feedback:
            last_feedback = tip.feedback_message
            emit(Event(EventKind.FEEDBACK, index, f"{tip.name}: {last_feedback}"))
        for step in log.ended():
            emit(Event(EventKind.STEP, index, f"{step.name}: {step.status.value}", render_tree(root, show_status=True)))
        if root.status is not Status.RUNNING:
            return root.status
        if report.ticks >= max_ticks:
            log.stopped()
            root.stop(Status.INVALID)
            raise ExecutionFailed(f"the run used up its {max_ticks} ticks")
