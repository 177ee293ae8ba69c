"""A noun that is the own name of one kind in the room means that kind; the usual tables choose only among
kinds the words do not tell apart."""

import pytest
from alfred.helpers import small_task
from goal_layer import parse_command

from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.language.words.scene_words import kind_name
from cogplan.world import load_scene

@pytest.fixture(scope="module")
def kitchen_with_knives(tmp_path_factory):
    path = tmp_path_factory.mktemp("alfred") / "knives.toml"
    task = small_task()  # a kitchen knife on the table: add a butter knife, and a side table
    task["items"] = [*task["items"], {"name": "butter_knife_1", "type": "ButterKnife", "at": "counter_top_1"}]
    task["receptacles"] = [*task["receptacles"], {"name": "side_table_1", "type": "SideTable", "openable": False}]
    path.write_text(scene_text(scene_tables(task, load_catalog(), name="knives")))
    return load_scene(path)


def objects_of(text, scene):
    return [intent.obj for stage in parse_command(text, scene).stages for intent in stage]


def test_a_kind_is_named_by_its_identifier_less_its_number():
    assert kind_name("butter_knife_2") == "butter knife" and kind_name("knife_1") == "knife"
    assert kind_name("red_cup") == "red cup"


@pytest.mark.parametrize("text", ["put the cleaned knife on the counter", "rinse the knife", "pick up the knife"])
def test_the_knife_is_the_knife_not_the_butter_knife_people_usually_meant(kitchen_with_knives, text):
    assert kitchen_with_knives.usual["knife"] == ("butter_knife_1",), "the prior says people meant the butter knife"
    assert "knife_1" in objects_of(text, kitchen_with_knives)


def test_a_knife_may_be_any_knife_and_is_the_kind_people_usually_meant(kitchen_with_knives):
    # "a knife" picks out no one knife: a butter knife is a knife too, and the usual table chooses
    assert objects_of("pick up a knife", kitchen_with_knives) == ["butter_knife_1"]
    assert objects_of("pick up knife", kitchen_with_knives) == ["butter_knife_1"], "no determiner says which"


def test_the_butter_knife_is_still_named_by_its_own_name(kitchen_with_knives):
    assert objects_of("put the butter knife in the cup", kitchen_with_knives)[0] == "butter_knife_1"


def test_a_word_no_kind_owns_is_read_by_the_usual_table(kitchen_with_knives):
    # no kind here is named just "table": how often people meant which table chooses
    usual = kitchen_with_knives.usual["table"]
    assert objects_of("clean the table", kitchen_with_knives) == [usual[0]]
