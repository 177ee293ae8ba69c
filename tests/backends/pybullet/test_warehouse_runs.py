"""The warehouse's hub in PyBullet: three robots standing in for forklifts ship its six crates to dock 2.

"take every crate to dock 2" as goals, planned for the three robots and run in one simulation. Where
the crates end and how near the bases came are read from the bodies; when each robot carried a crate,
from the run's events (the simulated clock).
"""

from __future__ import annotations

import itertools
import math

import pytest
from checks import resting_on

from cogplan.backends.pybullet import PyBulletBackend
from cogplan.events import EventKind
from cogplan.planning.allocation import plan_for_robots
from cogplan.planning.scheduling import plan_orderer
from cogplan.trees import execute_stages
from cogplan.world import load_scene, parse_atom
from cogplan.world.robots import robots_in, with_robots

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

CRATES = ("red_crate", "blue_crate", "green_crate", "yellow_crate", "white_crate", "black_crate")
GOALS = tuple(parse_atom(f"(stored {crate} dock_2)") for crate in CRATES)


@pytest.fixture(scope="module")
def hub_run():
    hub = load_scene("hub")
    three = with_robots(hub, robots_in(hub))
    backend = PyBulletBackend(three, seed=1)
    closest = [math.inf]

    def watch(ctx) -> None:
        for a, b in itertools.combinations([robot.base_pose() for robot in ctx.shared.robots], 2):
            closest[0] = min(closest[0], math.hypot(a.x - b.x, a.y - b.y))

    backend.ctx.on_step.append(watch)
    events = []
    try:
        report = execute_stages([GOALS], backend, lambda state, goals: plan_for_robots(three, state, goals, "auto", 60),
                                recoverable=three.domain.recovers, on_event=events.append, orderer=plan_orderer(three))
        resting = {crate: resting_on(backend, crate, "dock_2") for crate in CRATES}
        radius = backend.robot.params.radius
    finally:
        backend.close()
    return report, events, resting, closest[0], radius


def carrying_spans(events) -> list[tuple[str, float, float]]:
    """(robot, from, to) for each crate carried: from the end of a lift to the start of that robot's next lower."""
    spans = []
    for lifted in events:
        if lifted.kind is EventKind.ACTION_END and lifted.data["status"] == "succeeded" \
                and lifted.data["action"].startswith("(lift "):
            robot = lifted.data["action"].split()[1]
            lowered = next((e.data["t"] for e in events if e.kind is EventKind.ACTION_START and e.data["t"] >= lifted.data["t"]
                            and e.data["action"].startswith(f"(lower {robot} ")), None)
            assert lowered is not None, f"{lifted.data['action']} was never followed by a lower of {robot}"
            spans.append((robot, lifted.data["t"], lowered))
    return spans


def test_three_robots_ship_the_six_crates_to_dock_2(hub_run):
    report, _, resting, _, _ = hub_run
    assert report.success, report.error
    away = [crate for crate, rests in resting.items() if not rests]
    assert not away, f"not resting on dock 2 in the physics: {', '.join(away)}"


def test_two_robots_carry_crates_at_overlapping_times(hub_run):
    report, events, _, _, _ = hub_run
    spans = carrying_spans(events)
    assert len({robot for robot, _, _ in spans}) >= 2, f"only {spans} carried crates"
    overlaps = [min(a_end, b_end) - max(a_start, b_start) for (a, a_start, a_end), (b, b_start, b_end)
                in itertools.combinations(spans, 2) if a != b]
    assert max(overlaps) > 2.0, f"no two robots carried crates at once for over 2 s (the longest overlap {max(overlaps):.1f} s)"


def test_the_robots_bases_never_meet(hub_run):
    _, _, _, closest, radius = hub_run
    assert closest > 2 * radius, f"two bases came {closest:.2f} m apart (each {radius:.2f} m in radius)"
