"""Bodies at rest sleep (SimParams.sleep_threshold), and wake for whatever the robot or the world does to them."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from checks import body_of, joint, position

from cogplan.backends.pybullet import grasp
from cogplan.backends.pybullet.params import SimParams

pytestmark = pytest.mark.pybullet

REST_STEPS = 720  # 3 s: a body still for 2 s falls asleep


def asleep(backend, name) -> bool:
    """A sleeping body's velocity is exactly zero; one awake at rest still trembles a little."""
    linear, angular = p.getBaseVelocity(body_of(backend, name), physicsClientId=backend.client)
    return not any(linear) and not any(angular)


def test_items_at_rest_fall_asleep(backend):
    backend.advance(REST_STEPS)
    assert all(asleep(backend, name) for name in backend.world.items)


def test_a_sleeping_item_put_in_the_air_by_hand_falls(backend):
    backend.advance(REST_STEPS)
    start = position(backend, "red_cup")
    backend.set_object_position("red_cup", start + (0.0, 0.0, 0.1))
    backend.advance(240)
    assert abs(position(backend, "red_cup")[2] - start[2]) < 0.003  # back down on the counter


def test_a_falling_item_pushes_a_sleeping_one_as_it_pushes_an_awake_one(make_backend):
    moved = []
    for sim in (SimParams(), SimParams(sleep_threshold=None)):
        backend = make_backend(seed=0, sim=sim)
        backend.advance(REST_STEPS)
        start = position(backend, "red_cup")
        backend.set_object_position("apple", start + (0.03, 0.0, 0.15))  # onto the cup's rim
        woke = False
        for _ in range(120):
            backend.advance(1)
            woke = woke or not asleep(backend, "red_cup")
        assert woke
        moved.append(position(backend, "red_cup") - start)
    assert np.linalg.norm(moved[0]) > 2e-4
    assert np.allclose(moved[0], moved[1], atol=1e-4)


def test_what_lies_in_a_sleeping_drawer_rides_out_with_it(backend, succeed):
    backend.advance(REST_STEPS)
    assert asleep(backend, "knife")
    before = position(backend, "knife")
    succeed(backend, "open", "drawer")
    nx, ny = backend.world.furniture["drawer"].normal
    after = position(backend, "knife")
    assert joint(backend, "drawer") > 0.3
    assert (after[0] - before[0]) * nx + (after[1] - before[1]) * ny > 0.25


def test_a_sleeping_item_is_picked_up_and_falls_when_let_go_after_a_still_hold(backend, succeed):
    backend.advance(REST_STEPS)
    start = position(backend, "red_cup")
    succeed(backend, "pick", "red_cup", "counter")  # the fingers wake it
    assert position(backend, "red_cup")[2] > start[2] + 0.05
    backend.advance(REST_STEPS)  # held still
    held = position(backend, "red_cup")
    grasp.release(backend.ctx)
    backend.robot.set_fingers(backend.robot.params.finger_open)
    backend.advance(240)
    assert position(backend, "red_cup")[2] < held[2] - 0.3


def test_a_sleeping_world_is_perceived_as_an_awake_one(make_backend):
    asleep_world, awake_world = make_backend(seed=0), make_backend(seed=0, sim=SimParams(sleep_threshold=None))
    for backend in (asleep_world, awake_world):
        backend.set_object_position("red_cup", (2.5, 1.4, 0.06))  # on the kitchen floor
        backend.advance(REST_STEPS)
    assert asleep(asleep_world, "red_cup") and not asleep(awake_world, "red_cup")
    assert asleep_world.perceive_state() == awake_world.perceive_state()
