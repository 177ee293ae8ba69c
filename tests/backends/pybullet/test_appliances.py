"""The appliances judged on the physics and the simulated state, read straight from the simulation."""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from checks import body_of, position, resting_on

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet.appliances import BULB_OFF, BULB_ON, appliances_of
from cogplan.backends.pybullet.navigation import plan_path
from cogplan.backends.pybullet.world import interior_box_world, local_to_world
from cogplan.world import Atom

pytestmark = pytest.mark.pybullet


def state_of(backend):
    return appliances_of(backend.ctx)


def colour(backend, body):
    return tuple(p.getVisualShapeData(body, physicsClientId=backend.client)[0][7])


def bodies(backend):
    c = backend.client
    return {p.getBodyUniqueId(i, physicsClientId=c) for i in range(p.getNumBodies(physicsClientId=c))}


def floor_of(backend, container, at=(0.0, 0.0)):
    """A point on the floor of a container's interior, `at` off its middle (in its frame)."""
    pos, orn, box = interior_box_world(backend.client, backend.world.furniture[container])
    middle = ((box.lo[0] + box.hi[0]) / 2 + at[0], (box.lo[1] + box.hi[1]) / 2 + at[1], box.lo[2])
    return local_to_world(pos, orn, middle)


def put(backend, item, container, at=(0.0, 0.0)):
    x, y, z = floor_of(backend, container, at)
    backend.set_object_position(item, (x, y, z + backend.world.items[item].height / 2 + 0.003))


def seconds(backend, s):
    backend.ctx.advance(int(s / backend.sim.time_step))


def test_the_kitchen_stays_navigable(backend):
    grid = backend.ctx.grid()
    start = backend.world.waypoints["kitchen"]
    for name in ("microwave", "faucet", "lamp", "sink", "table", "counter", "fridge", "drawer", "sofa"):
        assert plan_path(grid, start, backend.world.approaches[name]) is not None, name
    assert plan_path(grid, start, backend.world.waypoints["user"]) is not None


def test_a_press_on_the_button_toggles_once(backend):
    """Pushing the cap in past its travel switches the lamp on; holding it in does not switch it back."""
    state, c = state_of(backend), backend.client
    button = state.appliances["lamp"].button
    for _ in range(120):  # half a second of pushing the cap in along its axis (its frame's -x)
        p.applyExternalForce(button, 0, (-8.0, 0.0, 0.0), (0, 0, 0), p.LINK_FRAME, physicsClientId=c)
        backend.ctx.advance(1)
    assert state.button_travel("lamp") > state.params.press_at
    assert state.is_on("lamp")
    seconds(backend, 0.5)  # let go: the spring pushes the cap back out
    assert state.button_travel("lamp") < state.params.release_at
    assert state.is_on("lamp")


def test_lamp_switched_on_by_hand_lights_its_bulb(backend, succeed):
    state = state_of(backend)
    bulb = state.appliances["lamp"].bulb
    assert colour(backend, bulb) == pytest.approx(BULB_OFF)
    succeed(backend, "switch-on", "lamp")
    assert colour(backend, bulb) == pytest.approx(BULB_ON)
    assert Atom("switched-on", ("lamp",)) in backend.perceive_state()
    succeed(backend, "switch-off", "lamp")
    assert colour(backend, bulb) == pytest.approx(BULB_OFF)
    assert Atom("switched-on", ("lamp",)) not in backend.perceive_state()


def test_running_faucet_has_a_water_stream_into_the_basin(backend, succeed):
    state = state_of(backend)
    before = bodies(backend)
    succeed(backend, "switch-on", "faucet")
    stream = state.appliances["faucet"].stream
    assert stream in bodies(backend) - before
    length = p.getVisualShapeData(stream, physicsClientId=backend.client)[0][3][0]  # a column of water
    z = p.getBasePositionAndOrientation(stream, physicsClientId=backend.client)[0][2]
    assert z - length / 2 == pytest.approx(floor_of(backend, "sink")[2], abs=0.01)  # down to the basin's floor
    assert z + length / 2 > backend.world.furniture["sink"].shape.top  # from above the rim
    succeed(backend, "switch-off", "faucet")
    assert stream not in bodies(backend)
    assert Atom("switched-on", ("faucet",)) not in backend.perceive_state()


def test_only_the_item_in_the_running_microwave_warms(backend, succeed):
    state = state_of(backend)
    put(backend, "tomato", "microwave")
    succeed(backend, "switch-on", "microwave")
    seconds(backend, 4.0)
    assert state.temperature("tomato") > state.params.hot_at
    assert state.temperature("red_cup") == pytest.approx(state.params.room_c, abs=0.5)  # on the counter
    perceived = backend.perceive_state()
    assert Atom("hot", ("tomato",)) in perceived and Atom("hot", ("red_cup",)) not in perceived
    succeed(backend, "switch-off", "microwave")
    warm = state.temperature("tomato")
    seconds(backend, 5.0)
    assert state.params.hot_at < state.temperature("tomato") < warm  # cooling slowly once off


def test_an_item_in_the_closed_fridge_gets_cold(backend):
    state = state_of(backend)
    put(backend, "tomato", "fridge", at=(0.0, 0.1))
    seconds(backend, 5.0)
    assert state.params.cold_at < state.temperature("tomato") < state.params.room_c - 2.0  # cooling, not yet cold
    seconds(backend, 25.0)
    assert state.temperature("tomato") < state.params.cold_at
    assert state.temperature("bowl") == pytest.approx(state.params.room_c, abs=0.5)
    assert Atom("cold", ("tomato",)) in backend.perceive_state()


def test_a_heated_item_put_in_the_fridge_stays_hot_for_a_while(backend):
    state = state_of(backend)
    put(backend, "tomato", "fridge", at=(0.0, 0.1))
    state.items["tomato"].temperature = state.params.heat_to  # just out of the microwave
    seconds(backend, 30.0)
    assert Atom("hot", ("tomato",)) in backend.perceive_state()  # the fridge cools it no faster than its power
    seconds(backend, 90.0)
    assert Atom("hot", ("tomato",)) not in backend.perceive_state()


def test_the_microwave_switched_on_heats_the_tomato_and_its_timer_stops_it(backend, succeed):
    state = state_of(backend)
    put(backend, "tomato", "microwave")
    succeed(backend, "switch-on", "microwave")
    assert state.is_on("microwave") and state.temperature("tomato") < state.params.heat_to
    started = backend.sim_time_s
    succeed(backend, "heat", "tomato", "microwave")
    assert state.temperature("tomato") >= state.params.heat_to
    assert not state.is_on("microwave"), "the timer switched it off"
    assert 15.0 < backend.sim_time_s - started < 45.0, "heating takes about half a minute of simulated time"
    perceived = backend.perceive_state()
    assert Atom("hot", ("tomato",)) in perceived and Atom("switched-on", ("microwave",)) not in perceived


def test_heat_refuses_an_open_door_and_an_empty_oven(backend, run_skill, succeed):
    empty = run_skill(backend, "heat", "tomato", "microwave")
    assert empty.step() is SkillStatus.FAILED and "not in the microwave" in empty.feedback
    succeed(backend, "open", "microwave")
    put(backend, "tomato", "microwave")
    skill = run_skill(backend, "heat", "tomato", "microwave")
    assert skill.step() is SkillStatus.FAILED and "open" in skill.feedback
    assert not state_of(backend).is_on("microwave")


def test_heat_refuses_a_microwave_not_running(backend, run_skill):
    put(backend, "tomato", "microwave")
    skill = run_skill(backend, "heat", "tomato", "microwave")
    assert skill.step() is SkillStatus.FAILED and "not running" in skill.feedback


def test_cool_waits_by_the_fridge_until_the_tomato_is_cold(backend, succeed):
    state = state_of(backend)
    put(backend, "tomato", "fridge", at=(0.0, 0.1))
    succeed(backend, "cool", "tomato", "fridge")
    assert state.temperature("tomato") <= state.params.cool_to
    assert Atom("cold", ("tomato",)) in backend.perceive_state()


def test_rinse_washes_the_cup_under_the_running_water(backend, succeed):
    state = state_of(backend)
    put(backend, "red_cup", "sink", at=(0.0, 0.2))  # in the sink, away from the stream
    assert Atom("clean", ("red_cup",)) not in backend.perceive_state()
    succeed(backend, "rinse", "red_cup", "sink", "faucet")
    sx, sy, reach = state.stream_footprint("faucet")
    x, y, _ = position(backend, "red_cup")
    assert np.hypot(x - sx, y - sy) <= reach  # it was moved under the stream
    assert state.items["red_cup"].dirt == 0.0 and not state.is_on("faucet")
    perceived = backend.perceive_state()
    assert Atom("clean", ("red_cup",)) in perceived and Atom("in", ("red_cup", "sink")) in perceived


def test_slice_leaves_the_tomato_in_slices_on_the_counter(backend, succeed):
    c = backend.client
    counter = backend.world.furniture["counter"]
    tomato = body_of(backend, "tomato")
    where = position(backend, "tomato")
    backend.set_object_position("knife", (3.02, 3.5, counter.shape.top + 0.015))
    succeed(backend, "pick", "knife", "counter")
    succeed(backend, "slice", "tomato", "counter", "knife")
    assert tomato not in bodies(backend)
    pieces = state_of(backend).items["tomato"].pieces
    assert len(pieces) >= 2 and set(pieces) <= bodies(backend)
    for piece in pieces:
        lo, hi = p.getAABB(piece, physicsClientId=c)
        assert abs(lo[2] - counter.shape.top) < 0.01  # lying on the counter's top
        assert p.getContactPoints(piece, counter.body, physicsClientId=c)
        assert np.hypot((lo[0] + hi[0]) / 2 - where[0], (lo[1] + hi[1]) / 2 - where[1]) < 0.12
    perceived = backend.perceive_state()
    assert Atom("sliced", ("tomato",)) in perceived and Atom("holding", ("knife",)) in perceived
    assert Atom("on", ("tomato", "counter")) in perceived  # the name now stands for a slice
    assert resting_on(backend, "tomato", "counter")


def test_a_switch_is_pressed_with_an_item_in_the_hand(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    succeed(backend, "switch-on", "microwave")
    perceived = backend.perceive_state()
    assert Atom("switched-on", ("microwave",)) in perceived and Atom("holding", ("red_cup",)) in perceived


def test_a_switch_is_pressed_and_left_alone_with_the_knife_in_the_hand(backend, succeed):
    """The long knife must not brush the button again while the arm folds after the press."""
    counter = backend.world.furniture["counter"]
    backend.set_object_position("knife", (3.02, 3.5, counter.shape.top + 0.015))
    succeed(backend, "pick", "knife", "counter")
    succeed(backend, "slice", "tomato", "counter", "knife")
    succeed(backend, "switch-on", "lamp")
    assert state_of(backend).is_on("lamp") and Atom("holding", ("knife",)) in backend.perceive_state()
