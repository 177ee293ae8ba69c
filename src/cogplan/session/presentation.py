"""What a person or a program is told of a command: the JSON of a plan and a run, and the accounts in words."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Sequence

from cogplan.errors import CogplanError
from cogplan.events import StepStatus

if TYPE_CHECKING:
    from cogplan.session.plans import CommandPlan
    from cogplan.session.result import RunResult
    from cogplan.session.understanding import Understanding
    from cogplan.trees import ExecutionReport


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
        "order": [list(edge) for edge in result.order],
        **_schedule_fields(result),
        "success": True,
        "final_state": result.final_state.sorted_strings() if result.final_state is not None else [],
        "replans": 0,
        "error": None,
        "tree": render_tree(result.tree(), "unicode"),
        "tidy": [str(atom) for atom in result.tidy],
        "engines": [plan.planner for plan in result.stage_plans],
        "optimal": result.optimal,
        **understanding_fields(understanding),
    }


def _schedule_fields(result: CommandPlan) -> dict:
    schedule = result.schedule()
    return {"schedule": schedule.to_json(), "makespan_s": round(schedule.makespan_s, 2), "sequential": result.sequential}


def understanding_fields(understanding: Understanding | None) -> dict:
    """What the JSON says of how a command was read: the reader, the answer, the constraints, the habits."""
    if understanding is None:
        return {"habits": []}
    reading = understanding.reading
    return {
        **understanding.reader_fields(),
        **({"answer": understanding.answer.to_json()} if understanding.answer is not None else {}),
        **({"constraints": understanding.constraints.to_json()} if understanding.constraints else {}),
        "habits": [habit.to_json() for habit in understanding.habits],
        **({"noted": [habit.to_json() for habit in understanding.noted]} if understanding.noted else {}),
        **({"told": [item.to_json() for item in reading.told]} if reading is not None and reading.told else {}),
        **({"chosen": list(reading.chosen)} if reading is not None and reading.chosen else {}),
    }


def run_payload(result: RunResult) -> dict:
    """The JSON object `cogplan run --json` prints for a run (`RunResult.to_json`)."""
    report = result.report
    where = {key: value for key, value in (("session", result.session), ("trace", result.trace),
                                           ("record", result.record), ("recording", result.recording)) if value}
    observed = report.final_state.sorted_strings() if report.final_state is not None else []
    error = report.error.to_json() if report.error is not None else None
    if result.understanding is None:
        notes = {"reader": "spacy", "reader_note": report.error.reader_note} \
            if report.error is not None and report.error.reader_note else {}
        return {**unfinished_payload(result.command, final_state=observed, backend=result.backend, **notes),
                "error": error, **where}
    return {
        "command": result.command,
        "goals": result.understanding.goals.as_strings(),
        "plan": report.executed,
        "success": report.success,
        "final_state": observed,
        "replans": report.replans,
        "error": error,
        "plans": report.plans, "steps": report.steps, "backend": result.backend, "ticks": report.ticks,
        "tidied": report.tidied, "tidy_left": report.tidy_left, "notes": report.notes, "retries": report.retries,
        "incidents": report.incidents, "makespan_s": report.makespan_s,
        **understanding_fields(result.understanding),
        **dict(result.figures),
        **where,
        "wall_time_s": round(result.wall_time_s, 3),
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
    if payload["plan"]:
        lines.append(describe_order(len(payload["plan"]), payload["order"]))
        lines.extend(describe_schedule(payload))
    lines += ["Tree:", payload["tree"].rstrip("\n")]
    if payload.get("pddl"):
        lines.append(f"PDDL written: {' '.join(payload['pddl'])}")
    return "\n".join(lines)


def describe_schedule(payload: dict) -> list[str]:
    """The expected schedule, a line a step in order of start: when it starts and ends, in simulated seconds."""
    how = "one step at a time" if payload.get("sequential") else "each robot one step at a time, appliances beside"
    lines = [f"Schedule (expected, {how}; {payload['makespan_s']:.0f} s in all):"]
    for slot in sorted(payload["schedule"], key=lambda slot: (slot["start"], slot["step"])):
        lines.append(f"  {slot['start']:6.1f}-{slot['end']:6.1f} s  {slot['step'] + 1}. {payload['plan'][slot['step']]}")
    return lines


def describe_order(count: int, order) -> str:
    """The plan's partial order in a line: the groups of steps (numbered from 1) that may run at once, in turn."""
    from cogplan.planning.ordering import may_run_together

    layers = may_run_together(count, [tuple(edge) for edge in order])
    if all(len(layer) == 1 for layer in layers):
        return "Order: each step needs the one before it."
    groups = ("{" + ", ".join(str(step + 1) for step in layer) + "}" if len(layer) > 1 else str(layer[0] + 1)
              for layer in layers)
    return "Order (the steps in braces may run at once): " + " → ".join(groups)


def describe_run(result: RunResult) -> str:
    """A short account for the operator of what was done (of a command not understood: why not)."""
    report, understanding = result.report, result.understanding
    if understanding is None:
        return f"Not understood: {report.error.message}" if report.error is not None else "Not understood."
    if understanding.answer is not None and not report.executed:
        return understanding.answer.text
    lines = [f"{'Done' if report.success else 'Not done'}: {understanding.command!r} on the {result.backend} backend."]
    if report.executed:
        lines.append("Carried out: " + ", ".join(report.executed) + ".")
    else:
        lines.append("Nothing needed doing: the goal already held." if report.success else "No step succeeded.")
    notes = understanding.reading.notes if understanding.reading is not None else ()
    if notes:
        lines.append("Where each thing goes: " + "; ".join(notes) + ".")
    if understanding.reading is not None and understanding.reading.chosen:
        lines.append("Chosen: " + "; ".join(understanding.reading.chosen) + ".")
    if not report.success:
        lines.extend(_steps_up_to_the_end(report))
    if report.makespan_s is not None and report.executed:
        lines.append(f"Makespan: {report.makespan_s:.1f} s of simulated time, first action's start to last one's end.")
    if report.replans:
        lines.append(f"Replanned {report.replans} time(s) from the observed state.")
    if report.incidents:
        lines.append("What went wrong on the way, and what was done about it:")
        for text, count in _runs_of(report.incidents):
            lines.append(f"  - {text}" + (f" ({count} times)" if count > 1 else ""))
    if report.tidied:
        lines.append("Left as found: " + " ".join(report.tidied) + ".")
    for left in report.tidy_left:
        lines.append(f"Tidying left undone: {' '.join(left['goals'])}, because {left['why']}.")
    lines.extend(f"Note: {note}" for note in report.notes)
    if understanding.noted:
        lines.append("Noted: " + "; ".join(habit.text for habit in understanding.noted) + ".")
    if understanding.constraints:
        lines.append("Kept to: " + "; ".join(understanding.constraints.said) + ".")
    goals = understanding.goals.final
    if goals:
        held = [str(atom) for atom in goals if report.final_state.holds(atom)]
        lines.append("Now true: " + (" ".join(held) if held else "none of the goals") + ".")
    if report.error is not None:
        lines.append(f"Reason: {report.error.message}")
    if understanding.answer is not None:
        lines.append(f"Answer, having looked: {understanding.answer.text}")
    return "\n".join(lines)


_STEP_WORDS = {StepStatus.SUCCEEDED: "done", StepStatus.FAILED: "failed", StepStatus.CANCELLED: "stopped while running",
               StepStatus.SKIPPED: "not needed: its effects held"}


def _steps_up_to_the_end(report: ExecutionReport) -> list[str]:
    """A run that did not succeed: each step begun and what became of it, then what was planned and not begun."""
    steps = report.steps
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


def _runs_of(texts: Sequence[str]) -> list[tuple[str, int]]:
    """Consecutive repeats folded: ["a", "a", "b"] -> [("a", 2), ("b", 1)]."""
    runs: list[tuple[str, int]] = []
    for text in texts:
        if runs and runs[-1][0] == text:
            runs[-1] = (text, runs[-1][1] + 1)
        else:
            runs.append((text, 1))
    return runs
