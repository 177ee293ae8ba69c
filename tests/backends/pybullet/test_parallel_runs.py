"""Plans run in parallel on the simulated robot: the microwave really heats while the arm works elsewhere.

The same command runs twice on PyBullet (seed 1), its steps overlapped and then one at a time; the
times come from the run's events (the simulated clock), the outcome from perception.
"""

from __future__ import annotations

import pytest

from cogplan.events import EventKind
from cogplan.goals import tidy_goals
from cogplan.planning import plan_for_goals
from cogplan.planning.scheduling import plan_orderer
from cogplan.trees import execute_stages
from cogplan.world import goal_objects, parse_atom

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

STAGES = [["(hot tomato)"], ["(hot tomato)", "(in red_cup sink)"]]  # "heat the tomato and put the red cup in the sink"


def _run(kitchen, backend, parallel: bool):
    goals = [[parse_atom(text) for text in stage] for stage in STAGES]
    named = goal_objects(atom for stage in goals for atom in stage)
    events = []
    report = execute_stages(
        goals, backend, lambda state, stage: plan_for_goals(kitchen, state, stage, timeout=60),
        recoverable=kitchen.domain.recovers, on_event=events.append,
        tidy=lambda state, stage: tidy_goals(kitchen, kitchen.initial_state, state, stage, named),
        orderer=plan_orderer(kitchen) if parallel else None)
    spans, started = {}, {}
    for event in events:
        if event.kind is EventKind.ACTION_START:
            started[event.data["action"]] = event.data["t"]
        elif event.kind is EventKind.ACTION_END:
            spans[event.data["action"]] = (started[event.data["action"]], event.data["t"])
    return report, spans


def test_the_microwave_heats_while_the_robot_puts_the_cup_away(kitchen, make_backend):
    backend = make_backend(seed=1)
    report, spans = _run(kitchen, backend, parallel=True)
    assert report.success, report.error
    heating = spans["(heat tomato microwave)"]
    meanwhile = [action for action, (start, end) in spans.items()
                 if "red_cup" in action and start < heating[1] and end > heating[0]]
    assert "(pick red_cup counter)" in meanwhile, spans  # the arm grasped the cup while the oven ran
    state = backend.perceive_state()
    assert parse_atom("(hot tomato)") in state and parse_atom("(in red_cup sink)") in state
    assert parse_atom("(switched-on microwave)") not in state, "the microwave's timer switched it off"
    from cogplan.backends.pybullet.appliances import appliances_of

    assert appliances_of(backend.ctx).temperature("tomato") > appliances_of(backend.ctx).params.hot_at


def test_overlapping_shortens_the_run_against_one_step_at_a_time(kitchen, make_backend):
    parallel, _ = _run(kitchen, make_backend(seed=1), parallel=True)
    sequential, spans = _run(kitchen, make_backend(seed=1), parallel=False)
    assert parallel.success and sequential.success
    heating = spans["(heat tomato microwave)"]
    assert all(end <= heating[0] or start >= heating[1] for action, (start, end) in spans.items()
               if action != "(heat tomato microwave)"), "one at a time: nothing runs while it heats"
    assert parallel.makespan_s < 0.9 * sequential.makespan_s, (parallel.makespan_s, sequential.makespan_s)
