"""A door with an item in its way: it stops rather than crush it and swings back, a door left ajar
on an item is opened wider to free it, and tidying that cannot shut it waits for the end and is
then left with a note.

The items are put on the kitchen floor by hand, in front of the fridge's carcass where its door sweeps.
"""

from __future__ import annotations

import pybullet as p
import pytest
from checks import joint, position, resting_on

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import PyBulletBackend
from cogplan.events import EventKind
from cogplan.session import RunConfig, execute_understanding, understand
from cogplan.world import GroundAction

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

IN_THE_DOORS_WAY = (0.81, 3.2, 0.035)  # the carcass's front at x = 0.771; the door's free edge swings through here


def carry_out_skill(backend, name: str, *args: str):
    skill = backend.start(GroundAction(name, tuple(args)))
    for _ in range(20_000):
        if skill.step() is not SkillStatus.RUNNING:
            break
    return skill


def fridge_open_with(kitchen, item: str) -> PyBulletBackend:
    backend = PyBulletBackend(kitchen, seed=0)
    assert carry_out_skill(backend, "open", "fridge").step() is SkillStatus.SUCCEEDED
    backend.set_object_position(item, IN_THE_DOORS_WAY)
    backend.advance(240)
    return backend


def test_a_door_closing_on_an_item_stops_and_says_what_is_in_its_way(kitchen):
    backend = fridge_open_with(kitchen, "apple")
    try:
        skill = carry_out_skill(backend, "close", "fridge")
        assert skill.step() is SkillStatus.FAILED
        assert skill.cannot and "the apple lies in the way of the fridge's door" in skill.cannot, skill.feedback
        apple = position(backend, "apple")
        assert apple[0] > 0.771 + 0.035 - 0.005  # not pressed into the carcass
        assert abs(apple[1] - IN_THE_DOORS_WAY[1]) < 0.05 and abs(apple[2] - 0.035) < 0.005  # still on the floor
        assert joint(backend, "fridge") > 1.0  # stopped at the apple, then swung back open: not left ajar
        assert "(open fridge)" in {str(atom) for atom in backend.perceive_state().facts}
    finally:
        backend.close()


def test_an_item_between_a_door_left_ajar_and_its_carcass_is_freed_by_opening_the_door_wider(kitchen):
    """The hand cannot come down between them (without widening, the pick fails from every side)."""
    backend = PyBulletBackend(kitchen, seed=0)
    try:
        p.resetJointState(backend.world.furniture["fridge"].body, 0, 0.25, physicsClientId=backend.client)
        backend.advance(10)
        backend.set_object_position("apple", (0.807, 3.2, 0.035))  # in the gap between the carcass and the door
        backend.advance(240)
        assert abs(joint(backend, "fridge") - 0.25) < 0.02 and abs(position(backend, "apple")[0] - 0.807) < 0.005
        understanding = understand("pick up the apple and put it on the table", kitchen)
        report = execute_understanding(understanding, kitchen, backend, RunConfig(timeout=20), backend.perceive_state())
        assert report.success, report.error
        assert resting_on(backend, "apple", "table")  # read from the bodies
        assert any("opened wider" in incident for incident in report.incidents), report.incidents
        assert joint(backend, "fridge") < 0.03  # and, the apple gone, shut again: the robot had opened it
    finally:
        backend.close()


def run_with_the_ball_rolling_in_front_of_the_fridge(kitchen, backend, command: str, stages: int):
    """Run `command`; once its first stage's goals hold, the ball rolls in front of the fridge's door."""
    def ball_in_the_doors_way(event):
        if event.kind == EventKind.STAGE_DONE and event.stage == 0:
            backend.set_object_position("ball", IN_THE_DOORS_WAY)

    understanding = understand(command, kitchen)
    assert len(understanding.goals.stages) == stages
    report = execute_understanding(understanding, kitchen, backend, RunConfig(timeout=20), kitchen.initial_state,
                                   on_event=ball_in_the_doors_way)
    assert report.success, report.error
    ball = position(backend, "ball")
    assert ball[0] > 0.771 + 0.035 - 0.005 and abs(ball[2] - 0.035) < 0.005  # not crushed into the carcass
    assert joint(backend, "fridge") > 1.0  # left open
    return report


def test_tidying_a_door_an_item_blocks_is_put_off_then_left_open_with_a_note(kitchen):
    backend = PyBulletBackend(kitchen, seed=0)
    try:  # the apple is out of the fridge when the ball rolls in front
        report = run_with_the_ball_rolling_in_front_of_the_fridge(
            kitchen, backend, "take the apple out of the fridge and put it on the counter", stages=2)
        assert resting_on(backend, "apple", "counter")
        assert [note.split(":")[0] for note in report.notes] == ["put off to the end", "left as it is"], report.notes
        assert all("the ball lies in the way of the fridge's door" in note for note in report.notes)
        assert report.tidied == [] and [left["goals"] for left in report.tidy_left] == [["(not (open fridge))"]]
    finally:
        backend.close()


def test_a_door_blocked_once_the_goal_holds_is_left_open_and_the_command_is_done(kitchen):
    backend = PyBulletBackend(kitchen, seed=0)
    try:  # one stage: the apple is on the table when the ball rolls in front; only tidying is left
        report = run_with_the_ball_rolling_in_front_of_the_fridge(kitchen, backend, "put the apple on the table", stages=1)
        assert resting_on(backend, "apple", "table")  # read from the bodies
        [left] = report.tidy_left
        assert left["goals"] == ["(not (open fridge))"] and "the ball lies in the way of the fridge's door" in left["why"]
        assert any("tidying was given up" in text for text in report.incidents), report.incidents
    finally:
        backend.close()
