"""Intents compiled to goal atoms, and what the domain cannot express refused."""

import pytest

from cogplan.errors import InvalidGoal
from cogplan.goals import intents_to_goals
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
