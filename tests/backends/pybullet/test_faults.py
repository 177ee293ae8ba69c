"""Faults injected into the simulated world: each run still succeeds, and its trace shows the fault and the recovery."""

from __future__ import annotations

import pytest

from cogplan.backends.pybullet.fault_kinds import parse_injections
from cogplan.backends.pybullet.faults import FaultInjector
from cogplan.trace import read_trace

pytestmark = [pytest.mark.pybullet]

PICK = "pick up the red cup"
PICK_AND_PLACE = "Pick up the red cup and place it on the table"


def run_with(kitchen, tmp_path, command: str, fault: str):
    from cogplan.session import RunConfig, run_once

    config = RunConfig(backend="pybullet", planner="pyperplan", timeout=60, seed=1, faults=(f"{fault}=1",),
                       trace=str(tmp_path / "trace.jsonl"))
    outcome = run_once(command, config, kitchen)
    assert outcome.report.success, outcome.report.error
    events = read_trace(tmp_path / "trace.jsonl")
    faults = [e for e in events if e["kind"] == "fault"]
    assert [e["fault"] for e in faults] == [fault]
    return outcome.report, events


def kinds_after_fault(events) -> list[str]:
    at = next(i for i, e in enumerate(events) if e["kind"] == "fault")
    return [e["kind"] for e in events[at:]]


def test_a_slipped_cup_is_picked_up_again_from_the_floor(kitchen, tmp_path):
    report, events = run_with(kitchen, tmp_path, PICK_AND_PLACE, "grasp-slip")
    assert "replan" in kinds_after_fault(events)
    assert any("kitchen_floor" in step and "pick" in step for step in report.executed)
    assert "(place red_cup table)" in report.executed
    assert any("slipped" in text for text in report.incidents)


def test_a_grasp_that_closes_on_nothing_is_tried_again(kitchen, tmp_path):
    report, events = run_with(kitchen, tmp_path, PICK, "grasp-miss")
    assert "retry" in kinds_after_fault(events) and report.retries >= 1
    assert report.executed[-1] == "(pick red_cup counter)"


@pytest.mark.parametrize("fault, where", [("object-moved", None), ("knocked-to-floor", "kitchen_floor")])
def test_a_cup_displaced_before_the_pick_is_fetched_from_where_it_is(kitchen, tmp_path, fault, where):
    report, events = run_with(kitchen, tmp_path, PICK, fault)
    moved_to = next(e for e in events if e["kind"] == "fault")["to"]
    assert where is None or moved_to == where
    assert "replan" in kinds_after_fault(events)
    failed = [e for e in events if e["kind"] == "action_end" and e["status"] == "failed"]
    assert failed and "not on the counter" in failed[0]["feedback"]  # the skill did not improvise
    assert report.executed[-1] == f"(pick red_cup {moved_to})"


def test_a_drawer_pushed_shut_is_opened_again(kitchen, tmp_path):
    report, events = run_with(kitchen, tmp_path, "put the spoon in the sink", "door-closed")
    assert "replan" in kinds_after_fault(events)
    assert report.executed.count("(open drawer)") == 2


def test_an_obstacle_on_the_path_is_driven_round(kitchen, tmp_path):
    report, events = run_with(kitchen, tmp_path, "go to the sofa", "nav-blocked")
    assert "recovery" in kinds_after_fault(events)
    assert report.executed == ["(navigate kitchen sofa)"]


def test_a_book_the_camera_missed_is_looked_at_again(kitchen, tmp_path):
    report, events = run_with(kitchen, tmp_path, "find the blue book", "perception-miss")
    assert "retry" in kinds_after_fault(events)
    assert report.executed[-1] == "(find blue_book bookshelf)"


def test_the_same_seed_arms_the_same_faults():
    chances = {"grasp-slip": 0.5, "object-moved": 0.5, "nav-blocked": 0.5}
    draws = [FaultInjector.drawn(chances, seed).armed for seed in range(20)]
    assert draws == [FaultInjector.drawn(chances, seed).armed for seed in range(20)]
    assert len({frozenset(d) for d in draws}) > 1


def test_injections_are_read_with_messages():
    assert parse_injections(["grasp-slip=0.3", "door-closed"]) == {"grasp-slip": 0.3, "door-closed": 1.0}
    for bad in (["slippery=1"], ["grasp-slip=2"], ["grasp-slip=nan"], ["grasp-slip=x"]):
        with pytest.raises(ValueError, match="fault|probability"):
            parse_injections(bad)


def test_a_navigation_cut_off_by_its_time_limit_leaves_the_base_standing_still(backend):
    import numpy as np
    import py_trees
    from py_trees.common import Status

    from cogplan.trees.behaviours import RunAction, TimeLimit
    from cogplan.world import GroundAction

    action = GroundAction("navigate", ("kitchen", "living_room"))
    limit = TimeLimit("within 2 s", RunAction(str(action), action), seconds=2.0)
    tree = py_trees.trees.BehaviourTree(limit)
    tree.setup(backend=backend)
    for _ in range(100):
        tree.tick()
        if limit.status is not Status.RUNNING:
            break
    assert limit.status is Status.FAILURE and limit.timed_out
    track = []
    for _ in range(10):  # a second of whatever runs next
        backend.advance(backend.sim.steps_per_tick)
        pose = backend.robot.base_pose()
        track.append(np.array([pose.x, pose.y]))
    assert np.linalg.norm(track[-1] - track[2]) < 2e-3
    assert backend.robot.goal == backend.robot.commanded  # no drive left pending for the next skill
