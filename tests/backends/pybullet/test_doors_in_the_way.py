"""A door with an item in its way: it stops rather than crush it, it is opened wider to free an
item it pins, and tidying that cannot shut it waits for the end and is then left with a note.

The items are put on the kitchen floor by hand, in front of the fridge's carcass where its door sweeps.
"""

from __future__ import annotations

import pytest
from checks import joint, position, resting_on

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import PyBulletBackend
from cogplan.pipeline import execute_understanding, understand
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
        assert joint(backend, "fridge") > 0.05  # the door stopped at the apple
    finally:
        backend.close()


def test_an_item_the_door_pins_is_freed_by_opening_the_door_wider_and_picked(kitchen):
    backend = fridge_open_with(kitchen, "apple")
    try:
        carry_out_skill(backend, "close", "fridge")  # stops at the apple, which it now pins
        assert 0.05 < joint(backend, "fridge") < 0.6
        understanding = understand("pick up the apple and put it on the table", kitchen)
        report = execute_understanding(understanding, kitchen, backend, "auto", 20, 3, 3, backend.perceive_state())
        assert report.success, report.error
        assert resting_on(backend, "apple", "table")  # read from the bodies
        assert any("opened wider" in incident for incident in report.incidents), report.incidents
        assert joint(backend, "fridge") < 0.03  # and, the apple gone, shut again: the robot had opened it
    finally:
        backend.close()


def test_tidying_stops_the_door_at_an_item_in_its_way_and_the_command_is_still_done(kitchen):
    backend = PyBulletBackend(kitchen, seed=0)
    ended = []
    try:
        def ball_in_the_doors_way(event):
            if event.kind == "stage_done" and event.stage == 0:  # the apple is out: the ball rolls in front
                backend.set_object_position("ball", IN_THE_DOORS_WAY)
            if event.kind == "action_end":
                ended.append(event.message)

        understanding = understand("take the apple out of the fridge and put it on the counter", kitchen)
        assert len(understanding.goals.stages) == 2
        report = execute_understanding(understanding, kitchen, backend, "auto", 20, 3, 3, kitchen.initial_state,
                                       on_event=ball_in_the_doors_way)
        assert report.success, report.error
        assert resting_on(backend, "apple", "counter")
        assert any(message.startswith("(close fridge): failure") and "the ball lies in the way of the fridge's door"
                   in message for message in ended), ended
        ball = position(backend, "ball")
        assert ball[0] > 0.771 + 0.035 - 0.005 and abs(ball[2] - 0.035) < 0.005  # not crushed into the carcass
        assert joint(backend, "fridge") > 0.05  # the door stopped at the ball
    finally:
        backend.close()
