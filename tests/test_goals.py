import pytest

from cogplan.errors import InvalidGoal
from cogplan.goals import GoalStages, intents_to_goals, tidy_goals
from cogplan.language.intent import Intent
from cogplan.world import AnyOf, parse_atom


def atoms(*texts):
    return tuple(parse_atom(t) for t in texts)


def test_each_verb_maps_to_its_goal_atoms(kitchen):
    cases = {
        Intent("pick", "red_cup"): ["(holding red_cup)"],
        Intent("place", "red_cup", "table", "on"): ["(on red_cup table)"],
        Intent("place", "spoon", "sink", "in"): ["(in spoon sink)"],
        Intent("go", target="living_room"): ["(robot-at living_room)"],
        Intent("go", target="counter"): ["(robot-at counter)"],
        Intent("go", target="user"): ["(robot-at user)"],
        Intent("clean", "counter"): ["(clean counter)"],
        Intent("clean", "apple"): ["(clean apple)"],
        Intent("clean", "red_cup", "sink", "in"): ["(clean red_cup)"],
        Intent("heat", "tomato", "microwave", "in"): ["(hot tomato)"],
        Intent("cool", "tomato"): ["(cold tomato)"],
        Intent("slice", "tomato"): ["(sliced tomato)"],
        Intent("switch-on", "lamp"): ["(switched-on lamp)"],
        Intent("switch-off", "faucet"): ["(not (switched-on faucet))"],
        Intent("place", "spoon", "red_cup", "in"): ["(in spoon red_cup)"],
        Intent("find", "blue_book"): ["(found blue_book)"],
        Intent("open", "fridge"): ["(open fridge)"],
        Intent("close", "fridge"): ["(not (open fridge))"],
        Intent("bring", "red_book"): ["(delivered red_book)"],
    }
    for intent, expected in cases.items():
        assert intents_to_goals([[intent]], kitchen).as_strings() == [expected], intent


@pytest.mark.parametrize("intent", [
    Intent("place", "table", "red_cup", "on"),   # furniture is not graspable
    Intent("pick", "kitchen"),
    Intent("clean", "kitchen"),                  # a room is neither a surface nor an item
    Intent("slice", "red_cup"),                  # not sliceable
    Intent("switch-on", "table"),                # not switchable
    Intent("heat", "tomato", "table", "on"),     # heated in a container, not on a table
    Intent("open", "table"),
    Intent("open", "sink"),                      # always open, not openable
    Intent("place", "red_cup", "kitchen", "in"),
])
def test_goals_impossible_by_type_are_invalid(kitchen, intent):
    with pytest.raises(InvalidGoal):
        intents_to_goals([[intent]], kitchen)


def test_later_stages_keep_lasting_results_and_drop_superseded_ones(kitchen):
    stages = GoalStages((
        atoms("(holding red_cup)"),
        atoms("(on red_cup table)"),
        atoms("(holding blue_cup)"),
        atoms("(on blue_cup counter)", "(robot-at kitchen)"),
        atoms("(robot-at living_room)"),
    ), kitchen)
    cumulative = [[str(a) for a in stage] for stage in stages.cumulative()]
    assert cumulative[0] == ["(holding red_cup)"]
    assert cumulative[1] == ["(on red_cup table)"]
    assert cumulative[2] == ["(on red_cup table)", "(holding blue_cup)"]
    assert cumulative[3] == ["(on red_cup table)", "(on blue_cup counter)", "(robot-at kitchen)"]
    assert cumulative[4] == ["(on red_cup table)", "(on blue_cup counter)", "(robot-at living_room)"]


def test_holding_lasts_until_the_hand_or_the_object_is_needed_elsewhere(kitchen):
    stages = GoalStages((atoms("(open fridge)"), atoms("(holding apple)"), atoms("(not (open fridge))")), kitchen)
    assert [str(a) for a in stages.final] == ["(holding apple)", "(not (open fridge))"]
    swapped = GoalStages((atoms("(holding red_cup)"), atoms("(holding blue_cup)")), kitchen)
    assert [str(a) for a in swapped.final] == ["(holding blue_cup)"]


def test_one_stage_cannot_ask_for_two_places_of_one_object(kitchen):
    with pytest.raises(InvalidGoal, match="cannot both hold"):
        intents_to_goals([[Intent("place", "red_cup", "table", "on"), Intent("place", "red_cup", "sink", "in")]], kitchen)


def test_an_intent_on_any_of_several_objects_is_one_any_of_goal(kitchen):
    intent = Intent("place", "red_cup", "sink", "in", any_of=("red_cup", "blue_cup"))
    (stage,) = intents_to_goals([[intent]], kitchen).stages
    assert stage == (AnyOf(((parse_atom("(in red_cup sink)"),), (parse_atom("(in blue_cup sink)"),))),)


def test_two_things_can_be_delivered_in_one_stage(kitchen):
    stages = intents_to_goals([[Intent("bring", "apple"), Intent("bring", "ball")]], kitchen)
    assert stages.as_strings() == [["(delivered apple)", "(delivered ball)"]]


def test_an_intent_with_any_of_several_targets_is_one_any_of_goal(kitchen):
    intent = Intent("place", "spoon", "red_cup", "in", any_target=("red_cup", "blue_cup"))
    assert str(intent) == "place spoon in any of red_cup|blue_cup"
    assert intents_to_goals([[intent]], kitchen).as_strings() == [["(or (in spoon red_cup) (in spoon blue_cup))"]]


def test_states_an_object_phrase_asks_for_join_its_goal(kitchen):
    chilled = Intent("place", "apple", "sink", "in", states=("(cold ?object)",))
    assert intents_to_goals([[chilled]], kitchen).stages == (atoms("(in apple sink)", "(cold apple)"),)
    any_apple = Intent("pick", "apple", any_of=("apple", "tomato"), states=("(hot ?object)",))
    (goal,) = intents_to_goals([[any_apple]], kitchen).stages[0]
    assert goal == AnyOf((atoms("(holding apple)", "(hot apple)"), atoms("(holding tomato)", "(hot tomato)")))


def test_a_state_whose_intent_the_object_cannot_take_describes_it(kitchen):
    # the spoon is not sliceable: "the sliced spoon" asks for nothing more
    sliced = Intent("pick", "spoon", states=("(sliced ?object)",))
    assert intents_to_goals([[sliced]], kitchen).stages == (atoms("(holding spoon)"),)


def test_examine_holds_the_object_and_switches_on_the_lamp_named(kitchen):
    assert intents_to_goals([[Intent("examine", "pen", "lamp", "under")]], kitchen).stages == (
        atoms("(holding pen)", "(switched-on lamp)"),
    )
    assert intents_to_goals([[Intent("examine", "pen")]], kitchen).stages == (atoms("(holding pen)"),)


def test_a_count_is_any_that_many_of_the_objects(kitchen):
    two = Intent("place", "apple", "sofa", "on", any_of=("apple", "ball", "pen"), count=2)
    (goal,) = intents_to_goals([[two]], kitchen).stages[0]
    assert goal == AnyOf((
        atoms("(on apple sofa)", "(on ball sofa)"),
        atoms("(on apple sofa)", "(on pen sofa)"),
        atoms("(on ball sofa)", "(on pen sofa)"),
    ))


def test_a_container_things_are_only_put_in_is_shut_again(kitchen):
    initial = kitchen.initial_state
    opened = initial.with_changes(add=[parse_atom("(open fridge)")])
    put = atoms("(in tomato fridge)")
    assert tidy_goals(kitchen, initial, opened, put) == atoms("(not (open fridge))")
    asked = atoms("(in tomato fridge)", "(open fridge)")
    assert tidy_goals(kitchen, initial, opened, asked) == ()


def test_a_choice_made_stays_made():
    from cogplan.goals import settle_choices
    from cogplan.world import WorldState

    heated = WorldState(frozenset(atoms("(hot egg_2)")))
    linked = AnyOf((atoms("(hot egg_1)", "(on egg_1 table)"), atoms("(hot egg_2)", "(on egg_2 table)"),
                    atoms("(hot egg_3)", "(on egg_3 table)")))
    assert settle_choices([linked], heated) == atoms("(hot egg_2)", "(on egg_2 table)")  # the egg heated
    either = AnyOf((atoms("(on egg_1 table)"), atoms("(on egg_2 table)")))
    on_table = WorldState(frozenset(atoms("(on egg_2 table)")))
    assert settle_choices([either], on_table) == atoms("(on egg_2 table)")
    assert settle_choices([either], heated) == (either,)  # nothing done yet: every option stays


def test_options_alike_but_for_objects_in_the_same_situation_are_planned_once(tmp_path):
    from cogplan.goals import settle_choices
    from cogplan.world import load_scene

    path = tmp_path / "room.toml"
    path.write_text('domain = "household"\n[rooms.kitchen]\n[furniture.table]\ntype = "surface"\nroom = "kitchen"\n'
                    '[furniture.sink]\ntype = "container"\nroom = "kitchen"\n'
                    '[items.egg_1]\nnoun = "egg"\n[items.egg_2]\nnoun = "egg"\n[items.egg_3]\nnoun = "egg"\n'
                    '[state]\nfacts = ["(robot-at kitchen)", "(hand-empty)", "(on egg_1 table)", "(on egg_2 table)", '
                    '"(in egg_3 sink)"]\n')
    scene = load_scene(path)
    eggs = AnyOf(tuple(atoms(f"(hot egg_{k})") for k in (1, 2, 3)), tuple(frozenset({f"egg_{k}"}) for k in (1, 2, 3)))
    (settled,) = settle_choices([eggs], scene.initial_state, scene)
    assert settled.options == (atoms("(hot egg_1)"), atoms("(hot egg_3)"))  # egg_2 is where egg_1 is, as egg_1 is
