"""Indefinite phrases ("a cup", "any book") let any fitting object do; definite ones still ask."""

import pytest

from goal_layer import parse_command

from cogplan.errors import AmbiguousReference
from cogplan.goals import intents_to_goals
from cogplan.language.intent import Intent
from cogplan.world import AnyOf, WorldState


def stages(text, scene, **kwargs):
    return parse_command(text, scene, **kwargs).stages


@pytest.mark.parametrize(
    "text, intent",
    [
        ("put a cup in the sink", Intent("place", "red_cup", "sink", "in", any_of=("red_cup", "blue_cup"))),
        ("grab a book", Intent("pick", "blue_book", any_of=("blue_book", "red_book"))),
        ("put any book on the sofa", Intent("place", "blue_book", "sofa", "on", any_of=("blue_book", "red_book"))),
        ("bring me a mug", Intent("bring", "red_cup", any_of=("red_cup", "blue_cup"))),
        ("take a thing from the counter", Intent("pick", "red_cup", any_of=("red_cup", "bowl", "tomato"))),
    ],
)
def test_a_singular_indefinite_gives_one_intent_on_any_of_its_candidates(kitchen, text, intent):
    assert stages(text, kitchen) == ((intent,),)


def test_an_indefinite_asks_no_question(kitchen):
    def choose(question, names, descriptions):
        raise AssertionError(f"asked {question}")

    assert stages("put a cup in the sink", kitchen, choose=choose)[0][0].any_of == ("red_cup", "blue_cup")


def test_any_of_becomes_an_any_of_goal(kitchen):
    (stage,) = intents_to_goals(stages("put a cup in the sink", kitchen), kitchen).stages
    assert len(stage) == 1 and isinstance(stage[0], AnyOf)
    assert str(stage[0]) == "(or (in red_cup sink) (in blue_cup sink))"


def test_an_indefinite_with_one_candidate_is_that_object(kitchen):
    assert stages("grab an apple", kitchen) == ((Intent("pick", "apple"),),)
    assert stages("pick up some fruit", kitchen) == ((Intent("pick", "apple"),),)


def test_it_after_an_indefinite_is_still_any_of_them(kitchen):
    parsed = parse_command("pick up a cup and put it in the sink", kitchen)
    assert [stage[0].any_of for stage in parsed.stages] == [("red_cup", "blue_cup"), ("red_cup", "blue_cup")]


def test_an_indefinite_keeps_only_candidates_the_goal_is_not_met_for(kitchen):
    assert stages("wash a cup", kitchen) == ((Intent("clean", "red_cup"),),)  # the blue cup is clean


def test_a_definite_singular_with_several_candidates_still_asks(kitchen):
    with pytest.raises(AmbiguousReference) as caught:
        parse_command("put the cup in the sink", kitchen)
    assert set(caught.value.candidates) == {"red_cup", "blue_cup"}
    assert stages("put the cup on the table in the sink", kitchen) == ((Intent("place", "blue_cup", "sink", "in"),),)


@pytest.mark.parametrize("text", ["put two cups in the sink", "put both cups in the sink", "put all the cups in the sink",
                                  "put some cups in the sink"])
def test_plurals_still_take_every_one(kitchen, text):
    assert [(i.obj, i.any_of) for i in stages(text, kitchen)[0]] == [("red_cup", ()), ("blue_cup", ())]


def test_floors_are_surfaces_named_floor(kitchen):
    moved = WorldState.of(["(on red_cup kitchen_floor)", "(on blue_cup table)", "(robot-at kitchen)", "(hand-empty)"])
    for text in ("pick up the red cup from the floor", "pick up the cup on the kitchen floor", "grab the thing on the floor"):
        assert stages(text, kitchen, state=moved) == ((Intent("pick", "red_cup"),),), text
    assert stages("put the ball on the floor in the living room", kitchen) == (
        (Intent("place", "ball", "living_room_floor", "on"),),
    )
    with pytest.raises(AmbiguousReference):
        parse_command("mop the floor", kitchen)


@pytest.mark.parametrize(
    "text, intent",
    [
        ("grab one of the cups", Intent("pick", "red_cup", any_of=("red_cup", "blue_cup"))),
        ("grab either cup", Intent("pick", "red_cup", any_of=("red_cup", "blue_cup"))),
        ("bring me something red", Intent("bring", "red_cup", any_of=("red_cup", "red_book", "tomato"))),
        ("pick something up from the counter", Intent("pick", "red_cup", any_of=("red_cup", "bowl", "tomato"))),
    ],
)
def test_one_of_either_and_something_are_indefinite(kitchen, text, intent):
    assert stages(text, kitchen) == ((intent,),)


def test_an_indefinite_destination_is_any_of_its_candidates(kitchen):
    (intent,) = stages("put the spoon in a cup", kitchen)[0]
    assert (intent.target, intent.any_target) == ("red_cup", ("red_cup", "blue_cup"))
    assert intents_to_goals([[intent]], kitchen).as_strings() == [["(or (in spoon red_cup) (in spoon blue_cup))"]]
    # "a table" is any table, not only the one named "table" exactly
    assert stages("go to a table", kitchen) == ((Intent("go", None, "table", any_target=("table", "coffee_table")),),)
