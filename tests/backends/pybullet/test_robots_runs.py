"""Two robots in one simulation: each carries an item at the same time as the other, and they never meet.

The kitchen with a second robot starting in the living room (seed 1): "put the red cup on the table
and the blue book on the sofa" is shared between them, each taking the errand nearer to it. When each held its item comes from the run's events (the simulated
clock); where the items end and how near the bases came, from the physics.
"""

from __future__ import annotations

import math

import pytest

from cogplan.backends.pybullet import PyBulletBackend
from cogplan.events import EventKind
from cogplan.planning.allocation import plan_for_robots
from cogplan.planning.scheduling import plan_orderer
from cogplan.trees import execute_stages
from cogplan.world import parse_atom
from cogplan.world.robots import with_robots

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

GOALS = (parse_atom("(on red_cup table)"), parse_atom("(on blue_book sofa)"))


@pytest.fixture(scope="module")
def two_robot_run(kitchen):
    from dataclasses import replace

    two = with_robots(replace(kitchen, layout={**kitchen.layout, "robots": [{"at": "living_room"}]}), 2)
    backend = PyBulletBackend(two, seed=1)
    closest = [math.inf]

    def watch(ctx) -> None:
        a, b = (robot.base_pose() for robot in ctx.shared.robots)
        closest[0] = min(closest[0], math.hypot(a.x - b.x, a.y - b.y))

    backend.ctx.on_step.append(watch)
    events = []
    try:
        report = execute_stages([GOALS], backend, lambda state, goals: plan_for_robots(two, state, goals, "auto", 60),
                                recoverable=two.domain.recovers, on_event=events.append, orderer=plan_orderer(two))
        state = backend.perceive_state()
        radius = backend.robot.params.radius
    finally:
        backend.close()
    return report, events, state, closest[0], radius


def _carrying(events, robot: str) -> tuple[float, float]:
    """From the end of the robot's pick to the start of its place: the item in its hand."""
    picked = next(e.data["t"] for e in events if e.kind is EventKind.ACTION_END
                  and e.data["action"].startswith(f"(pick {robot} ") and e.data["status"] == "succeeded")
    placing = next(e.data["t"] for e in events if e.kind is EventKind.ACTION_START
                   and e.data["action"].startswith(f"(place {robot} ") and e.data["t"] >= picked)
    return picked, placing


def test_two_robots_carry_two_items_at_once(two_robot_run):
    report, events, state, _, _ = two_robot_run
    assert report.success, report.error
    assert {step.split()[1] for step in report.executed} == {"robot1", "robot2"}
    assert any(step.startswith("(pick robot2 blue_book") for step in report.executed), "the nearer robot took the book"
    (a_start, a_end), (b_start, b_end) = _carrying(events, "robot1"), _carrying(events, "robot2")
    overlap = min(a_end, b_end) - max(a_start, b_start)
    assert overlap > 2.0, f"the robots carried at once for {overlap:.1f} s"
    assert state.holds_all(GOALS), "the cup rests on the sofa and the book on the table"
    assert parse_atom("(hand-empty robot1)") in state and parse_atom("(hand-empty robot2)") in state


def test_the_robots_bases_never_meet(two_robot_run):
    _, _, _, closest, radius = two_robot_run
    assert closest > 2 * radius, f"the bases came {closest:.2f} m apart (each {radius:.2f} m in radius)"
