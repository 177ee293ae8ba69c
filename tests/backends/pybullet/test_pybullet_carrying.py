"""Items off the floor by the torso lift, an apple carried in the bowl, things handed to the operator.

Judged on the simulation: positions, bounding boxes and finger contacts read from PyBullet.
"""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest

from cogplan.world import Atom
from checks import body_of, finger_contacts, position, resting_on

pytestmark = pytest.mark.pybullet


def aabb(backend, name):
    lo, hi = p.getAABB(body_of(backend, name), physicsClientId=backend.client)
    return np.array(lo), np.array(hi)


def test_a_cup_on_the_kitchen_floor_is_picked_up(backend, succeed):
    backend.set_object_position("red_cup", (1.2, 2.6, 0.051))  # put down on the floor by hand
    assert Atom("on", ("red_cup", "kitchen_floor")) in backend.perceive_state()
    floor_z = position(backend, "red_cup")[2]
    succeed(backend, "pick", "red_cup", "kitchen_floor")
    assert position(backend, "red_cup")[2] > floor_z + 0.3  # lifted well clear of the floor
    assert all(n > 0 for n in finger_contacts(backend, "red_cup"))
    state = backend.perceive_state()
    assert Atom("holding", ("red_cup",)) in state
    assert Atom("on", ("red_cup", "kitchen_floor")) not in state


def test_the_torso_lift_moves_the_arm_down_and_up_smoothly(backend):
    robot = backend.robot
    z0 = p.getBasePositionAndOrientation(robot.body, physicsClientId=backend.client)[0][2]
    robot.lift_to(robot.params.lift_range[0])
    heights = []
    for _ in range(20):
        backend.advance(24)
        heights.append(p.getBasePositionAndOrientation(robot.body, physicsClientId=backend.client)[0][2])
    steps = np.diff([z0] + heights)
    assert heights[-1] < z0 - 0.35  # the Panda's base came down by the lift's travel
    assert np.all(steps <= 1e-4) and np.max(np.abs(steps)) < 0.04  # never up, never a jump


def test_the_cup_is_put_down_on_the_floor_and_seen_there(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    succeed(backend, "navigate", "counter", "kitchen_floor")
    succeed(backend, "place", "red_cup", "kitchen_floor")
    lo, _ = aabb(backend, "red_cup")
    assert lo[2] < 0.01 and finger_contacts(backend, "red_cup") == [0, 0]
    assert 0.0 < position(backend, "red_cup")[0] < 5.0  # in the kitchen
    succeed(backend, "find", "red_cup", "kitchen_floor")
    state = backend.perceive_state()
    assert Atom("on", ("red_cup", "kitchen_floor")) in state
    assert Atom("found", ("red_cup",)) in state


def test_the_apple_rides_in_the_bowl_to_the_table(backend, succeed):
    backend.set_object_position("apple", (3.3, 3.5, 0.9 + 0.036))  # on the counter beside the bowl
    succeed(backend, "pick", "apple", "counter")
    succeed(backend, "put-in-vessel", "apple", "bowl", "counter")
    assert Atom("in", ("apple", "bowl")) in backend.perceive_state()
    succeed(backend, "pick", "bowl", "counter")
    assert all(n > 0 for n in finger_contacts(backend, "bowl"))
    assert finger_contacts(backend, "apple") == [0, 0]  # the apple is carried by the bowl, not the hand
    succeed(backend, "navigate", "counter", "table")
    succeed(backend, "place", "bowl", "table")
    backend.advance(120)
    apple_lo, apple_hi = aabb(backend, "apple")
    bowl_lo, bowl_hi = aabb(backend, "bowl")
    assert np.all(bowl_lo <= apple_lo) and np.all(apple_hi <= bowl_hi), (apple_lo, apple_hi, bowl_lo, bowl_hi)
    assert resting_on(backend, "bowl", "table")
    assert p.getContactPoints(body_of(backend, "apple"), body_of(backend, "bowl"), physicsClientId=backend.client)
    state = backend.perceive_state()
    assert Atom("in", ("apple", "bowl")) in state
    assert Atom("on", ("bowl", "table")) in state
    assert Atom("on", ("apple", "table")) not in state
    rim = bowl_hi[2]
    succeed(backend, "take-from-vessel", "apple", "bowl", "table")
    assert aabb(backend, "apple")[0][2] > rim  # lifted out over the rim
    assert all(n > 0 for n in finger_contacts(backend, "apple"))
    assert resting_on(backend, "bowl", "table")  # the bowl stayed where it stood
