"""The surfaces, open containers and switches of other rooms, judged on the physics: items really
rest on or lie in what they are put on or in, buttons really switch the appliances.

The scenes are tests/data/scenes/rooms.toml (a bedroom and a bathroom) and living.toml (a living
room and a dining room).
"""

from __future__ import annotations

import pybullet as p
import pytest
from checks import finger_contacts, lying_in, resting_on

from cogplan.backends.pybullet.appliances import BULB_OFF, BULB_ON, DISPLAY_OFF, DISPLAY_ON, appliances_of
from cogplan.world import Atom

pytestmark = pytest.mark.pybullet

MOVES = {
    "bedroom": ("rooms", [("book", "dresser", "bed"), ("ball", "dresser", "shelf"),
                          ("pot", "dresser", "stove_burner")]),
    "bathroom": ("rooms", [("soap", "side_table", "toilet"), ("towel", "side_table", "towel_holder")]),
    "living_room": ("living", [("book", "desk", "coffee_table"), ("ball", "desk", "armchair"),
                               ("remote", "desk", "ottoman"), ("apple", "desk", "tv_stand")]),
    "dining_room": ("living", [("mug", "dining_table", "coffee_machine"), ("soap", "dining_table", "cart"),
                               ("roll", "dining_table", "paper_hanger"),
                               ("candle", "dining_table", "painting_hanger")]),
    "bins": ("living", [("towel", "dining_table", "hamper"), ("sock", "dining_table", "box")]),
}
SWITCHES = {"bedroom": ("rooms", ["desk_lamp", "light_switch", "stove_knob"]), "living_room": ("living", ["radio"])}


def colour(backend, body):
    return tuple(p.getVisualShapeData(body, physicsClientId=backend.client)[0][7])


@pytest.mark.slow
@pytest.mark.parametrize("scene_backend, moves", MOVES.values(), ids=MOVES, indirect=["scene_backend"])
def test_items_put_on_or_in_furniture_rest_there(scene_backend, succeed, moves):
    backend = scene_backend
    for item, start, place in moves:
        container = backend.scene.is_a(place, "container")
        succeed(backend, "pick", item, start)
        succeed(backend, "put-in" if container else "place", item, place)
        assert (lying_in if container else resting_on)(backend, item, place), (item, place)
        assert finger_contacts(backend, item) == [0, 0]
    perceived = backend.perceive_state()
    for item, _, place in moves:
        assert Atom("in" if backend.scene.is_a(place, "container") else "on", (item, place)) in perceived


@pytest.mark.parametrize("scene_backend, names", SWITCHES.values(), ids=SWITCHES, indirect=["scene_backend"])
def test_the_buttons_switch_their_appliances_on_and_off(scene_backend, succeed, names):
    """A lamp's bulb lights, any other appliance's display."""
    backend = scene_backend
    state = appliances_of(backend.ctx)
    shown = {}
    for name in names:
        app = state.appliances[name]
        shown[name] = (app.bulb, BULB_OFF, BULB_ON) if app.bulb is not None else (app.indicator, DISPLAY_OFF, DISPLAY_ON)
    for name, (body, off, on) in shown.items():
        assert colour(backend, body) == pytest.approx(off)
        succeed(backend, "switch-on", name)
        assert colour(backend, body) == pytest.approx(on), name
    perceived = backend.perceive_state()
    assert all(Atom("switched-on", (name,)) in perceived for name in names)
    for name, (body, off, _) in shown.items():
        succeed(backend, "switch-off", name)
        assert not state.is_on(name) and colour(backend, body) == pytest.approx(off), name
    assert not [a for a in backend.perceive_state() if a.predicate == "switched-on"]
