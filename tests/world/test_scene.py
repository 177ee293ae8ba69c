import pytest

from cogplan.errors import UsageError
from cogplan.world import Atom, load_scene


def test_kitchen_scene_has_the_fixed_names_and_start(kitchen):
    types = {name: obj.type for name, obj in kitchen.objects.items()}
    assert {n for n, t in types.items() if t == "room"} == {"kitchen", "living_room"}
    assert {n for n, t in types.items() if t == "surface"} == {"table", "counter", "coffee_table", "bookshelf", "sofa"}
    assert {n for n, t in types.items() if t == "container"} == {"fridge", "drawer", "sink"}
    assert types["user"] == "location" and kitchen.object("user").room == "living_room"
    state = kitchen.initial_state
    for fact in ["(on red_cup counter)", "(on blue_cup table)", "(in apple fridge)", "(in sponge sink)",
                 "(in spoon drawer)", "(robot-at kitchen)", "(hand-empty)", "(open sink)"]:
        assert fact in state.sorted_strings()
    assert Atom("open", ("fridge",)) not in state and Atom("clean", ("counter",)) not in state


def test_scene_implies_static_facts_from_its_tables(kitchen):
    facts = kitchen.initial_state.sorted_strings()
    assert "(in-room counter kitchen)" in facts and "(in-room sofa living_room)" in facts
    assert "(openable fridge)" in facts and "(openable sink)" not in facts
    assert "(wipes sponge)" in facts


def test_unknown_scene_name_lists_known_scenes():
    with pytest.raises(UsageError) as caught:
        load_scene("garage")
    assert "kitchen" in caught.value.candidates


def test_scene_fact_with_unknown_object_is_a_clear_error(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('domain = "household"\n[items.cup]\nnoun = "cup"\n[state]\nfacts = ["(on cup shelf)"]\n')
    with pytest.raises(UsageError, match="shelf"):
        load_scene(path)
