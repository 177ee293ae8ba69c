"""The surfaces and switches of a bedroom and a bathroom, judged on the physics: items really rest
where they are put, buttons really switch the desk lamp, the light and the stove.

The scene is tests/data/scenes/rooms.toml.
"""

from __future__ import annotations

import pybullet as p
import pytest
from checks import finger_contacts, resting_on

from cogplan.backends.pybullet.appliances import BULB_OFF, BULB_ON, DISPLAY_OFF, DISPLAY_ON, appliances_of
from cogplan.world import Atom

pytestmark = pytest.mark.pybullet

SCENE = "rooms"  # tests/data/scenes/rooms.toml


@pytest.fixture
def backend(scene_backend):
    return scene_backend


def colour(backend, body):
    return tuple(p.getVisualShapeData(body, physicsClientId=backend.client)[0][7])


@pytest.mark.parametrize("moves", [
    [("book", "dresser", "bed"), ("ball", "dresser", "shelf"), ("pot", "dresser", "stove_burner")],
    [("soap", "side_table", "toilet"), ("towel", "side_table", "towel_holder")],
], ids=["bedroom", "bathroom"])
def test_items_put_on_a_surface_rest_on_it(backend, succeed, moves):
    for item, start, surface in moves:
        succeed(backend, "pick", item, start)
        succeed(backend, "place", item, surface)
        assert resting_on(backend, item, surface), (item, surface)
        assert finger_contacts(backend, item) == [0, 0]
    perceived = backend.perceive_state()
    for item, _, surface in moves:
        assert Atom("on", (item, surface)) in perceived


def test_the_buttons_switch_the_desk_lamp_the_light_and_the_stove(backend, succeed):
    state = appliances_of(backend.ctx)
    lamp = state.appliances["desk_lamp"].bulb
    shown = {"light_switch": state.appliances["light_switch"].indicator,
             "stove_knob": state.appliances["stove_knob"].indicator}
    assert colour(backend, lamp) == pytest.approx(BULB_OFF)
    succeed(backend, "switch-on", "desk_lamp")
    assert colour(backend, lamp) == pytest.approx(BULB_ON)
    for name, indicator in shown.items():
        assert colour(backend, indicator) == pytest.approx(DISPLAY_OFF)
        succeed(backend, "switch-on", name)
        assert colour(backend, indicator) == pytest.approx(DISPLAY_ON)
    perceived = backend.perceive_state()
    assert all(Atom("switched-on", (n,)) in perceived for n in ("desk_lamp", *shown))
    for name in ("desk_lamp", *shown):
        succeed(backend, "switch-off", name)
        assert not state.is_on(name)
    assert colour(backend, lamp) == pytest.approx(BULB_OFF)
    assert all(colour(backend, i) == pytest.approx(DISPLAY_OFF) for i in shown.values())
    assert not [a for a in backend.perceive_state() if a.predicate == "switched-on"]
