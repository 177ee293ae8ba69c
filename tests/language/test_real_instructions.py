"""Constructs of crowd-written household instructions, in a small ALFRED-like room the test writes."""

import pytest

from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.goals import intents_to_goals
from cogplan.language import parse_command
from cogplan.world import load_scene

_TASK = {
    "room": "living_room",
    "receptacles": [
        {"name": "desk_1", "type": "Desk", "openable": False},
        {"name": "sofa_1", "type": "Sofa", "openable": False},
        {"name": "dresser_1", "type": "Dresser", "openable": False},
        {"name": "shelf_1", "type": "Shelf", "openable": False},
        {"name": "desk_lamp_1", "type": "DeskLamp", "openable": False, "appliance": True},
    ],
    "items": [
        {"name": "key_chain_1", "type": "KeyChain", "at": "sofa_1"},
        {"name": "mug_1", "type": "Mug", "at": "desk_1"},
        {"name": "pencil_1", "type": "Pencil", "at": "desk_1"},
        {"name": "watch_1", "type": "Watch", "at": "sofa_1"},
        {"name": "watch_2", "type": "Watch", "at": "desk_1"},
        {"name": "watch_3", "type": "Watch", "at": "shelf_1"},
    ],
    "descriptions": [],
}


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    path = tmp_path_factory.mktemp("alfred") / "room.toml"
    path.write_text(scene_text(scene_tables(_TASK, load_catalog(), name="room")))
    return load_scene(path)


def goals(text, scene):
    parsed = parse_command(text, scene, choose=lambda question, names, descriptions: names[0])
    return intents_to_goals(parsed.stages, scene).as_strings()


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Examine the keys under the lamp.", [["(holding key_chain_1)", "(switched-on desk_lamp_1)"]]),
        ("look at the keys by the light of the lamp", [["(holding key_chain_1)", "(switched-on desk_lamp_1)"]]),
        ("Turn on the lamp on the chest of drawers by the door.", [["(switched-on desk_lamp_1)"]]),
        ("turn on the lamp while holding the keys", [["(switched-on desk_lamp_1)", "(holding key_chain_1)"]]),
        ("Put the pencil in the mug and the mug on the sofa.", [["(in pencil_1 mug_1)", "(on mug_1 sofa_1)"]]),
        ("put a mug with a pencil in it on the sofa", [["(in pencil_1 mug_1)", "(on mug_1 sofa_1)"]]),
        ("put the keys on the self", [["(on key_chain_1 shelf_1)"]]),
    ],
)
def test_crowd_constructs(room, text, expected):
    assert goals(text, room) == expected


def test_two_of_three_watches_is_any_pair(room):
    (stage,) = goals("put two watches on the sofa", room)
    (goal,) = stage
    assert goal.startswith("(or (and") and goal.count("(and") == 3
