"""The warehouse in PyBullet: three robots standing in for forklifts ship the hub's six crates to dock 2,
and the wrapping station wraps only a crate lying on it.

"take every crate to dock 2" as goals, planned for the three robots and run in one simulation. Where
the crates end and how near the bases came are read from the bodies; when each robot carried a crate,
from the run's events (the simulated clock).
"""

from __future__ import annotations

import itertools
import math

import pytest
from checks import resting_on

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import PyBulletBackend
from cogplan.events import EventKind
from cogplan.planning.allocation import plan_for_robots
from cogplan.planning.scheduling import plan_orderer
from cogplan.trees import execute_stages
from cogplan.errors import UsageError
from cogplan.world import load_scene, parse_atom
from cogplan.world.scene import scene_from_tables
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


@pytest.fixture
def warehouse_backend():
    sim = PyBulletBackend(load_scene("warehouse"), seed=0)
    yield sim
    sim.close()


def test_the_station_wraps_a_crate_lying_on_it_with_the_robot_beside_it(warehouse_backend, run_skill):
    sim, run = warehouse_backend, run_skill
    refused = run(sim, "wrap", "blue_crate", "wrapper")
    assert refused.status is SkillStatus.FAILED and "not resting on the wrapper" in refused.feedback
    top = sim.world.furniture["wrapper"].shape.top
    x, y = sim.world.furniture["wrapper"].center
    sim.set_object_position("blue_crate", (x, y, top + 0.036))
    sim.advance(240)
    refused = run(sim, "wrap", "blue_crate", "wrapper")
    assert refused.status is SkillStatus.FAILED and "the robot is not beside the wrapper" in refused.feedback
    assert run(sim, "drive", "rack_a", "wrapper").status is SkillStatus.SUCCEEDED
    assert run(sim, "wrap", "blue_crate", "wrapper").status is SkillStatus.SUCCEEDED
    state = sim.perceive_state()
    assert parse_atom("(wrapped blue_crate)") in state and parse_atom("(wrapped red_crate)") not in state
    assert resting_on(sim, "blue_crate", "wrapper"), "the crate still lies on the station, by the bodies"


def test_a_scene_with_no_floor_to_build_is_refused_with_what_to_do(tmp_path):
    tables = {"name": "bare", "domain": "warehouse",
              "objects": {"rack_a": {"type": "rack"}, "red_crate": {"type": "crate"}},
              "state": {"facts": ["(robot-in rack_a)", "(forks-free)", "(stored red_crate rack_a)"]}}
    bare = scene_from_tables(tmp_path / "bare.toml", tables)
    with pytest.raises(UsageError, match="no hall with an extent.*--backend symbolic"):
        PyBulletBackend(bare)
