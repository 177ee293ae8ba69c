import pytest

from cogplan.errors import UsageError
from cogplan.world import Atom, load_scene


def test_kitchen_scene_has_the_fixed_names_and_start(kitchen):
    types = {name: obj.type for name, obj in kitchen.objects.items()}
    assert {n for n, t in types.items() if t == "room"} == {"kitchen", "living_room"}
    assert {n for n, t in types.items() if t == "surface"} == {
        "table", "counter", "coffee_table", "bookshelf", "sofa", "kitchen_floor", "living_room_floor"}
    assert {n for n, t in types.items() if t == "container"} == {"fridge", "drawer", "sink", "microwave"}
    assert {n for n, t in types.items() if t == "appliance"} == {"faucet", "lamp"}
    assert {n for n, t in types.items() if t == "vessel"} == {"bowl", "red_cup", "blue_cup"}
    assert types["user"] == "location" and kitchen.object("user").room == "living_room"
    state = kitchen.initial_state
    for fact in ["(on red_cup counter)", "(on blue_cup table)", "(in apple fridge)", "(in sponge sink)",
                 "(in spoon drawer)", "(robot-at kitchen)", "(hand-empty)", "(open sink)", "(on tomato counter)",
                 "(in knife drawer)", "(on pen coffee_table)"]:
        assert fact in state.sorted_strings()
    assert Atom("open", ("fridge",)) not in state and Atom("clean", ("counter",)) not in state
    assert Atom("clean", ("red_cup",)) not in state and Atom("clean", ("blue_cup",)) in state


def test_scene_implies_static_facts_from_its_tables_as_the_domain_declares(kitchen):
    facts = kitchen.initial_state.sorted_strings()
    assert "(openable fridge)" in facts and "(openable sink)" not in facts
    assert "(wipes sponge)" in facts and "(cuts knife)" in facts
    assert "(heats microwave)" in facts and "(cools fridge)" in facts
    assert "(faucet-at faucet sink)" in facts
    assert {"(switchable lamp)", "(switchable faucet)", "(switchable microwave)"} <= set(facts)
    assert "(sliceable tomato)" in facts and "(sliceable ball)" not in facts


def test_types_follow_the_domain_hierarchy(kitchen):
    assert kitchen.is_a("bowl", "item") and kitchen.is_a("bowl", "vessel")
    assert not kitchen.is_a("apple", "vessel")
    assert kitchen.is_a("sofa", "location") and kitchen.is_a("lamp", "furniture")
    assert {o.name for o in kitchen.of_type("item")} >= {"bowl", "apple", "knife"}


def test_unknown_scene_name_lists_known_scenes():
    with pytest.raises(UsageError) as caught:
        load_scene("garage")
    assert "kitchen" in caught.value.candidates


def test_scene_fact_with_unknown_object_is_a_clear_error(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('domain = "household"\n[items.cup]\nnoun = "cup"\n[state]\nfacts = ["(on cup shelf)"]\n')
    with pytest.raises(UsageError, match="shelf"):
        load_scene(path)


def test_scene_object_of_a_type_the_domain_lacks_is_a_clear_error(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('domain = "household"\n[furniture.bench]\ntype = "pew"\nroom = "hall"\n')
    with pytest.raises(UsageError, match="type 'pew'"):
        load_scene(path)


def test_usual_senses_name_objects_of_the_scene(tmp_path):
    path = tmp_path / "usual.toml"
    head = 'domain = "household"\n[items.cup]\nnoun = "cup"\n[items.mug]\nnoun = "mug"\n'
    path.write_text(head + '[usual]\ncup = ["mug"]\n')
    assert load_scene(path).usual == {"cup": ("mug",)}
    path.write_text(head + '[usual]\ncup = ["glass"]\n')
    with pytest.raises(UsageError, match="usual.cup names unknown object"):
        load_scene(path)


_PLACES = ('domain = "household"\n[rooms.kitchen]\n[furniture.table]\ntype = "surface"\nroom = "kitchen"\n'
           '[furniture.box]\ntype = "container"\nroom = "kitchen"\n[items.cup]\nnoun = "cup"\n'
           '[items.bowl]\ntype = "vessel"\nnoun = "bowl"\n')


@pytest.mark.parametrize("facts, named", [
    (["(on cup cup)"], "(on cup cup) puts cup on itself"),
    (["(in box box)"], "(in box box) puts box in itself"),
    (["(on cup table)", "(in cup box)"], "(in cup box) and (on cup table) put cup in 2 places at once"),
    (["(in cup bowl)", "(in bowl cup)"], "put bowl in what is in it"),
    (["(holding cup)", "(on cup table)"], "(holding cup) and (on cup table) cannot hold together"),
    (["(robot-at kitchen)", "(robot-at table)"], "fill one slot, 'robot'"),
])
def test_facts_that_cannot_hold_together_are_refused_when_the_scene_is_read(tmp_path, facts, named):
    path = tmp_path / "impossible.toml"
    path.write_text(_PLACES + f"[state]\nfacts = {facts!r}\n".replace("'", '"'))
    with pytest.raises(UsageError) as caught:
        load_scene(path)
    assert named in caught.value.message and str(path) in caught.value.message
    assert caught.value.kind == "usage"


def test_one_place_for_each_thing_is_a_scene(tmp_path):
    path = tmp_path / "possible.toml"
    path.write_text(_PLACES + '[state]\nfacts = ["(on bowl table)", "(in cup bowl)", "(robot-at kitchen)"]\n')
    assert load_scene(path).initial_state.holds(Atom("in", ("cup", "bowl")))
