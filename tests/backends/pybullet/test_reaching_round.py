"""An item on the floor the first approach cannot reach: another side is taken, else it is plainly out of reach.

The apple is put on the kitchen floor by hand: against the north wall, where the hand coming
from the side the robot arrives from would come down on the wall; in open floor with a grasp
that misses, so that the retry must come from elsewhere; and between the table and the south
wall, where the only floor within the arm's reach of it is too far for the arm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from checks import position, resting_on

from cogplan.backends.pybullet import PyBulletBackend
from cogplan.session import RunConfig, execute_understanding, understand
from cogplan.trees.executor import _give_up_on_repeats
from cogplan.errors import ExecutionFailed
from cogplan.world import Atom, GroundAction, WorldState

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

AGAINST_THE_WALL = (1.2, 3.9, 0.036)  # the wall's face is at y = 3.95
BETWEEN_TABLE_AND_WALL = (1.6, 0.5, 0.036)  # the table's edge at y = 0.6, the wall's face at y = 0.05


def carry_out(kitchen, command: str, apple_at, **options):
    backend = PyBulletBackend(kitchen, seed=0, **options)
    backend.set_object_position("apple", apple_at)
    backend.advance(240)
    understanding = understand(command, kitchen)
    report = execute_understanding(understanding, kitchen, backend, RunConfig(timeout=20), kitchen.initial_state)
    return backend, report


def test_an_apple_against_the_wall_is_approached_where_the_hand_fits(kitchen):
    from cogplan.backends.pybullet.manipulation import hand_fits
    from cogplan.backends.pybullet.motion import floor_stance

    backend = PyBulletBackend(kitchen, seed=0)
    try:
        backend.set_object_position("apple", AGAINST_THE_WALL)
        backend.advance(240)
        apple = backend.world.items["apple"]
        default = floor_stance(backend.ctx, AGAINST_THE_WALL[:2])  # from the side the robot comes from
        assert not hand_fits(backend.ctx, apple, default.yaw)  # the hand would come down on the wall
        chosen = floor_stance(backend.ctx, AGAINST_THE_WALL[:2], hand_fits=lambda yaw: hand_fits(backend.ctx, apple, yaw))
        assert chosen != default and hand_fits(backend.ctx, apple, chosen.yaw)
    finally:
        backend.close()
    backend, report = carry_out(kitchen, "pick up the apple and put it on the table", AGAINST_THE_WALL)
    try:
        assert report.success, report.error
        assert resting_on(backend, "apple", "table")  # really on the table, read from the bodies
        assert report.retries == 0 and report.replans == 0
    finally:
        backend.close()


def test_a_floor_pick_that_missed_is_tried_again_from_another_side(kitchen):
    backend, report = carry_out(kitchen, "pick up the apple", (2.5, 2.6, 0.036), faults={"grasp-miss": 1.0})
    try:
        assert report.success, report.error
        assert any("closed on nothing" in incident for incident in report.incidents), report.incidents
        assert any("approached from another side" in incident for incident in report.incidents), report.incidents
        assert position(backend, "apple")[2] > 0.5  # really up in the hand
    finally:
        backend.close()


def test_an_apple_out_of_reach_is_said_to_be_so_without_repeating_the_pick(kitchen):
    backend, report = carry_out(kitchen, "pick up the apple and put it on the table", BETWEEN_TABLE_AND_WALL)
    try:
        assert not report.success
        assert isinstance(report.error, ExecutionFailed)
        message = report.error.message
        assert "(pick apple kitchen_floor) cannot be done" in message and "cannot be reached" in message, message
        assert "(1.60, 0.50) on the kitchen floor" in message, message
        picks = [step for step in report.steps if step["action"] == "(pick apple kitchen_floor)"]
        assert [step["status"] for step in picks] == ["failed"]  # one step, not one per replan
        assert report.retries == 1  # the one stance there was tried; then no attempt repeated it
        apple = position(backend, "apple")
        assert math.hypot(apple[0] - 1.6, apple[1] - 0.5) < 0.03 and apple[2] < 0.05  # still on the floor there
    finally:
        backend.close()


def test_a_failed_floor_pick_is_approached_from_at_least_45_degrees_round(kitchen):
    from cogplan.backends.pybullet.motion import floor_stance

    backend = PyBulletBackend(kitchen, seed=0)
    try:
        target = (2.5, 2.6)  # open floor all round
        first = floor_stance(backend.ctx, target)
        second = floor_stance(backend.ctx, target, tried=[first])
        bearing = [math.atan2(s.y - target[1], s.x - target[0]) for s in (first, second)]
        turn = abs((bearing[1] - bearing[0] + math.pi) % (2 * math.pi) - math.pi)
        assert turn >= math.pi / 4 - 1e-9
        for stance in (first, second):  # both face the target
            facing = np.array([math.cos(stance.yaw), math.sin(stance.yaw)])
            towards = np.array(target) - np.array(stance[:2])
            assert facing @ towards / np.linalg.norm(towards) > 0.999
    finally:
        backend.close()


def test_after_four_failed_approaches_the_floor_spot_is_unreachable(kitchen):
    from cogplan.backends.pybullet.errors import Unreachable
    from cogplan.backends.pybullet.motion import FLOOR_APPROACHES, floor_stance

    backend = PyBulletBackend(kitchen, seed=0)
    try:
        tried = []
        for _ in range(FLOOR_APPROACHES):
            tried.append(floor_stance(backend.ctx, (2.5, 2.6), tried=tried))
        assert len({(round(s.x, 2), round(s.y, 2)) for s in tried}) == FLOOR_APPROACHES
        with pytest.raises(Unreachable, match="tried from 4 stances"):
            floor_stance(backend.ctx, (2.5, 2.6), tried=tried)
    finally:
        backend.close()


def test_a_replan_repeating_an_action_that_cannot_be_done_in_the_same_state_gives_up():
    pick = GroundAction("pick", ("apple", "kitchen_floor"))
    state = WorldState(frozenset({Atom("on", ("apple", "kitchen_floor"))}))
    why = "the apple at (1.60, 0.50) on the kitchen floor cannot be reached"
    goal = [Atom("on", ("apple", "table"))]
    with pytest.raises(ExecutionFailed, match=r"\(pick apple kitchen_floor\) cannot be done: the apple"):
        _give_up_on_repeats([pick], {str(pick): (why, state)}, state, goal)
    moved = WorldState(frozenset({Atom("on", ("apple", "counter"))}))
    _give_up_on_repeats([pick], {str(pick): (why, state)}, moved, goal)  # things changed: worth trying


def test_a_spot_on_furniture_beyond_the_arms_reach_from_free_floor_is_unreachable(kitchen):
    """The base stands straight out from the table's front where it can; a spot by the table's back
    edge is farther from any free floor than the arm reaches, and is said to be out of reach."""
    from cogplan.backends.pybullet.errors import Unreachable
    from cogplan.backends.pybullet.motion import stance_for

    backend = PyBulletBackend(kitchen, seed=0)
    try:
        table, params = backend.world.furniture["table"], backend.robot.params
        near_front = (1.6, 1.3)  # the table's front edge at y = 1.4
        stance = stance_for(backend.ctx, table, near_front)
        assert stance.x == pytest.approx(1.6) and stance.yaw == pytest.approx(-math.pi / 2)
        reach = math.hypot(stance.x - near_front[0], stance.y - near_front[1]) - params.mount_forward
        assert params.reach - 1e-9 <= reach <= params.max_reach
        with pytest.raises(Unreachable, match="within the arm's reach of \\(1.60, 0.65\\)"):
            stance_for(backend.ctx, table, (1.6, 0.65))  # its back edge at y = 0.6
    finally:
        backend.close()
