"""`cogplan bench temporal`: a temporal engine's plan for each of bench parallel's commands, against cogplan's schedule.

For each command, the way cogplan runs it (its stages planned by the classical engines, each plan
deordered and scheduled along its critical path, `planning.scheduling.schedule_plan`) and a
temporal engine's plan of the same goals (the command's last stage's, with what tidying leaves as
found) from the same state, every action a durative one (`planning.temporal`). The figures, per
command: whether the engine found a plan (validated by unified-planning), each one's planning time
and makespan by the domain's durations, and the makespan ratio, temporal over scheduled; and the
medians per group.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from typing import Callable

from cogplan.bench.parallel import group_world
from cogplan.errors import CogplanError, UsageError
from cogplan.session import RunConfig, Session

DEFAULT_GROUPS = ("kitchen-1", "kitchen-2")


def bench_temporal(engine: str, groups: tuple[str, ...] = DEFAULT_GROUPS, timeout: float = 60.0,
                   limit: int | None = None, progress: Callable[[str], None] = lambda message: None) -> dict:
    """Each group's commands (its first `limit`) scheduled by cogplan and planned by temporal engine `engine`."""
    from cogplan.planning.temporal import INSTALL_HINT, TEMPORAL_ENGINES, temporal_engines

    if engine not in TEMPORAL_ENGINES:
        raise UsageError(f"no temporal engine {engine!r}; the engines are {', '.join(TEMPORAL_ENGINES)}")
    if engine not in temporal_engines():
        raise UsageError(f"the temporal engine {engine} is not installed here: {INSTALL_HINT} "
                         f"(or pip install {TEMPORAL_ENGINES[engine]})")
    results = []
    with tempfile.TemporaryDirectory(prefix="cogplan-temporal-") as folder:
        for group in groups:
            scene, robots, commands, _ = group_world(group, folder, limit)
            session = Session(RunConfig(scene=scene, backend="symbolic", robots=robots, keep_records=False),
                              front_end="bench", acts=False)
            rows = []
            for number, command in enumerate(commands, start=1):
                progress(f"temporal: {group} {number}/{len(commands)}: {command}")
                rows.append(_compare(session, command, engine, timeout))
            results.append({"group": group, "robots": robots, "commands": rows, **_medians(rows)})
    return {"engine": engine, "timeout_s": timeout, "groups": results}


def _compare(session: Session, command: str, engine: str, timeout: float) -> dict:
    from cogplan.planning import settle_choices
    from cogplan.planning.temporal import plan_temporally

    row: dict = {"command": command}
    try:
        planned = session.plan(command)
    except CogplanError as error:
        return {**row, "schedule": {"error": error.message}, "temporal": {"found": False, "error": None}, "ratio": None}
    started = time.monotonic()
    schedule = planned.schedule()
    scheduling_s = time.monotonic() - started
    row["schedule"] = {"makespan_s": round(schedule.makespan_s, 2), "steps": len(planned.actions),
                       "planning_time_s": round(sum(p.planning_time_s for p in planned.stage_plans) + scheduling_s, 3)}
    stages = planned.understanding.goals.cumulative()
    state = session.scene.initial_state
    goals = [*settle_choices(stages[-1], state, session.scene), *planned.tidy] if stages else []
    try:
        plan = plan_temporally(session.scene, state, goals, engine, timeout)
    except CogplanError as error:
        row["temporal"] = {"found": False, "error": error.message}
        row["ratio"] = None
        return row
    row["temporal"] = {"found": True, "makespan_s": round(plan.makespan_s, 2), "steps": len(plan.steps),
                       "planning_time_s": round(plan.planning_time_s, 3), "validation": plan.validation,
                       "plan": [str(step) for step in plan.steps]}
    row["ratio"] = round(plan.makespan_s / schedule.makespan_s, 3) if schedule.makespan_s else None
    return row


def _medians(rows: list[dict]) -> dict:
    def median(values: list) -> float | None:
        return round(statistics.median(values), 3) if values else None

    found = [row for row in rows if row["temporal"]["found"]]
    scheduled = [row for row in rows if "makespan_s" in row["schedule"]]
    return {
        "found": len(found),
        "median_ratio": median([row["ratio"] for row in found if row["ratio"] is not None]),
        "median_makespan_s": {"temporal": median([row["temporal"]["makespan_s"] for row in found]),
                              "schedule": median([row["schedule"]["makespan_s"] for row in scheduled])},
        "median_planning_time_s": {"temporal": median([row["temporal"]["planning_time_s"] for row in found]),
                                   "schedule": median([row["schedule"]["planning_time_s"] for row in scheduled])},
    }


def describe_temporal(result: dict) -> str:
    lines = [f"Temporal engine {result['engine']} (limit {result['timeout_s']:g} s) against cogplan's schedule:"]
    for group in result["groups"]:
        lines.append(f"\n{group['group']}: {group['robots']} robot(s)")
        for row in group["commands"]:
            temporal, schedule = row["temporal"], row["schedule"]
            if temporal["found"]:
                figures = (f"{row['ratio'] if row['ratio'] is not None else '-':>6}  {temporal['makespan_s']:6.1f} s "
                           f"in {temporal['planning_time_s']:5.2f} s")
            else:
                figures = f"{'-':>6}  no plan ({temporal['error']})"
            scheduled = (f"{schedule['makespan_s']:6.1f} s in {schedule['planning_time_s']:5.2f} s"
                         if "makespan_s" in schedule else f"no plan ({schedule['error']})")
            lines.append(f"  {figures}  vs {scheduled}  {row['command']}")
        makespans, times = group["median_makespan_s"], group["median_planning_time_s"]
        lines.append(f"Found {group['found']}/{len(group['commands'])}; median makespan {makespans['temporal']} s "
                     f"(temporal) vs {makespans['schedule']} s (schedule), median ratio {group['median_ratio']}; "
                     f"median planning time {times['temporal']} s vs {times['schedule']} s")
    if "machine" in result:
        lines.append(f"\nMachine: {result['machine']}")
    return "\n".join(lines)
