"""Importing ALFRED tasks: loadable symbolic scenes with the household types, words and facts of each object."""

import pytest

from alfred.helpers import small_task, train_tasks, write_tasks

from cogplan.alfred import read_tasks, scene_tables, task_slug, write_scenes
from cogplan.errors import UsageError
from cogplan.world import load_scene
from cogplan.world.layout import needs_layout


def test_small_task_becomes_a_scene_with_types_properties_and_facts(tmp_path):
    (path,) = write_scenes([small_task()], tmp_path)
    assert path.name == "train__pick_and_place_simple-Apple-None-CounterTop-1__trial_T1.toml"
    scene = load_scene(path)
    types = {name: obj.type for name, obj in scene.objects.items()}
    assert types == {"kitchen": "room", "user": "location", "counter_top_1": "surface", "fridge_1": "container",
                     "microwave_1": "container", "sink_basin_1": "container", "faucet_1": "appliance",
                     "dining_table_1": "surface", "kitchen_floor": "surface", "apple_1": "item", "apple_2": "item",
                     "mug_1": "vessel", "knife_1": "item", "dish_sponge_1": "item"}
    facts = set(scene.initial_state.sorted_strings())
    assert {"(robot-at kitchen)", "(hand-empty)", "(in apple_1 fridge_1)", "(on apple_2 counter_top_1)",
            "(in dish_sponge_1 sink_basin_1)", "(open sink_basin_1)", "(openable fridge_1)", "(cools fridge_1)",
            "(heats microwave_1)", "(switchable microwave_1)", "(faucet-at faucet_1 sink_basin_1)",
            "(switchable faucet_1)", "(sliceable apple_1)", "(cuts knife_1)", "(wipes dish_sponge_1)"} <= facts
    assert "(open fridge_1)" not in facts and "(open microwave_1)" not in facts
    assert not any(f.startswith("(clean ") for f in facts), "items start dirty: a (clean X) goal needs a rinse"
    assert scene.layout["backend"] == "symbolic"
    assert scene.object("counter_top_1").noun == "counter"
    # words several types answer to: the kind people usually mean, the first of the catalog's list the room has
    assert scene.usual["island"] == ("dining_table_1",) and scene.usual["knife"] == ("knife_1",)
    assert scene.synonyms["refrigerator"] == "fridge" and scene.synonyms["cup"] == "mug"


def test_a_kind_of_room_and_a_floor_plan_may_order_a_word_their_own_way():
    side_table = {"name": "side_table_1", "type": "SideTable", "openable": False}
    kitchen = small_task(receptacles=[*small_task()["receptacles"], side_table])
    assert scene_tables(kitchen)["usual"]["table"] == ["side_table_1"]
    assert scene_tables({**kitchen, "room": "bedroom"})["usual"]["table"] == ["dining_table_1"]
    assert "counter" not in scene_tables(kitchen)["usual"]
    # FloorPlan3 labels the counter its tasks use a side table
    assert scene_tables({**kitchen, "floorplan": "FloorPlan3"})["usual"]["counter"] == ["side_table_1"]


def test_a_synonym_never_hides_a_noun_of_the_scene():
    task = small_task(items=[{"name": "mug_1", "type": "Mug", "at": "counter_top_1"},
                             {"name": "cup_1", "type": "Cup", "at": "counter_top_1"}])
    synonyms = scene_tables(task)["synonyms"]
    assert "cup" not in synonyms and "mug" not in synonyms and synonyms["glass"] == "cup"


def test_the_first_training_tasks_load_with_their_names(tmp_path):
    tasks = train_tasks(3)
    for task, path in zip(tasks, write_scenes(tasks, tmp_path)):
        assert path.stem == task_slug(task["id"])
        scene = load_scene(path)
        names = {x["name"] for x in task["receptacles"] + task["items"]}
        assert set(scene.objects) == names | {task["room"], f"{task['room']}_floor", "user"}
        for item in task["items"]:
            support = scene.object(item["at"]).type
            relation = "in" if support == "container" else "on"
            assert f"({relation} {item['name']} {item['at']})" in scene.initial_state.sorted_strings()


def test_cli_import_and_the_scene_runs_in_physics(cogplan, tmp_path, small_file):
    status, out, _ = cogplan("alfred", "import", small_file, "--out", str(tmp_path / "scenes"), "--json")
    assert status == 0 and len(out["scenes"]) == 1
    scene = out["scenes"][0]
    # Laid out automatically: the robot drives to the counter and the apple rises in its hand.
    status, out, _ = cogplan("run", "pick up the apple on the counter", "--scene", scene, "--backend", "pybullet",
                             "--json")
    assert status == 0 and out["backend"] == "pybullet" and out["sim_time_s"] > 0
    assert "(holding apple_2)" in out["final_state"]
    # The scene's own backend; the apple on the counter is nearer than the one in the closed fridge.
    status, out, _ = cogplan("run", "pick up the apple", "--scene", scene, "--choose", "nearest", "--json")
    assert status == 0 and out["backend"] == "symbolic" and out["plan"][-1] == "(pick apple_2 counter_top_1)"


@pytest.mark.parametrize("content, says", [
    ('{"id": "x", "room": "kitchen"\n', "line 1 is not JSON"),
    ('[1, 2]\n', "line 1 is not a JSON object"),
    ('{"id": "x", "room": "kitchen", "receptacles": [], "items": [{"name": "a", "type": "Apple", "at": "b"}], '
     '"descriptions": []}\n', "no receptacle"),
])
def test_malformed_task_files_name_the_line(tmp_path, cogplan, content, says):
    path = tmp_path / "bad.jsonl"
    path.write_text(content)
    with pytest.raises(UsageError, match=says):
        read_tasks(path)
    status, _, err = cogplan("alfred", "import", str(path), "--out", str(tmp_path / "out"))
    assert status == 2 and says in err


def test_a_missing_task_file_is_a_usage_error(cogplan, tmp_path):
    status, out, err = cogplan("alfred", "eval", str(tmp_path / "none.jsonl"), "--json")
    assert status == 2 and out["error"]["kind"] == "usage" and "does not exist" in err


def test_write_tasks_helper_round_trips(tmp_path):
    path = write_tasks(tmp_path / "t.jsonl", [small_task(), small_task(id="train/b")])
    assert [t["id"] for t in read_tasks(path, limit=1)] == [small_task()["id"]]


def test_cli_scene_layout_writes_every_pose_and_refuses_an_unwritable_file(cogplan, tmp_path, small_file):
    status, out, _ = cogplan("alfred", "import", small_file, "--out", str(tmp_path / "scenes"), "--json")
    scene = out["scenes"][0]
    laid = tmp_path / "laid.toml"
    status, out, _ = cogplan("scene", "--scene", scene, "--layout", "-o", str(laid), "--json")
    assert status == 0 and out["output"] == str(laid)
    written = load_scene(laid)
    assert not needs_layout(written.layout) and written.initial_state == load_scene(scene).initial_state
    assert all("position" in t for n, t in written.layout["furniture"].items() if t.get("model") != "floor")
    status, out, _ = cogplan("scene", "--scene", scene, "--layout", "-o", str(tmp_path / "no" / "x.toml"), "--json")
    assert status == 2 and out["error"]["kind"] == "usage" and "cannot be written: its folder does not exist" in out["error"]["message"]


def test_each_item_carries_the_categories_its_type_declares(tmp_path):
    from cogplan.language.words.categories import categories_of, members

    (path,) = write_scenes([small_task()], tmp_path)
    scene = load_scene(path)
    assert scene.object("apple_1").properties["is"] == ["fruit"] and categories_of(scene, "apple_1") == {"fruit", "food"}
    assert members(scene, "cleaning tool") == ("dish_sponge_1",) and members(scene, "dish") == ("mug_1",)
    assert "is" not in scene.object("fridge_1").properties  # receptacles are of no category
