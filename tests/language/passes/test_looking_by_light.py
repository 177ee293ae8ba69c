"""Looking at a thing by a lamp's light: "check X in the light of the floor lamp" examines it, and "the
floor lamp's light" is the floor lamp."""

import pytest
from alfred.helpers import small_task
from goal_layer import parse_command

from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.world import load_scene


@pytest.fixture(scope="module")
def lit_room(tmp_path_factory):
    task = small_task()
    task["receptacles"] = [*task["receptacles"],
                           {"name": "desk_lamp_1", "type": "DeskLamp", "openable": False, "appliance": True},
                           {"name": "floor_lamp_1", "type": "FloorLamp", "openable": False, "appliance": True}]
    path = tmp_path_factory.mktemp("alfred") / "lit.toml"
    path.write_text(scene_text(scene_tables(task, load_catalog(), name="lit")))
    return load_scene(path)


def intents_of(text, scene):
    return [(i.verb, i.obj, i.target) for stage in parse_command(text, scene).stages for i in stage]


@pytest.mark.parametrize("text", ["check the mug in the light of the floor lamp",
                                  "examine the mug under the floor lamp's light",
                                  "look at the mug by the floor lamp's light"])
def test_the_mug_is_examined_by_the_floor_lamp(lit_room, text):
    assert intents_of(text, lit_room) == [("examine", "mug_1", "floor_lamp_1")]


def test_looking_for_a_thing_by_a_light_still_looks_for_it(lit_room):
    assert [verb for verb, _, _ in intents_of("look for the mug by the light of the floor lamp", lit_room)] == ["find"]


def test_what_a_possessive_owns_is_read_when_it_names_something_else(lit_room):
    assert intents_of("pick up the counter's mug", lit_room) == [("pick", "mug_1", None)]
