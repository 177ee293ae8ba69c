"""Grounding noun phrases: exact names, relations, plurals, pronouns, errors and the choose callback."""

import pytest

from goal_layer import parse_command

from cogplan.errors import AmbiguousReference, InvalidGoal, UnknownObject
from cogplan.goals import intents_to_goals
from cogplan.language.intent import Intent
from cogplan.world import WorldState


def objects_of(text, scene, **kwargs):
    return [intent.obj for stage in parse_command(text, scene, **kwargs).stages for intent in stage]


def targets_of(text, scene, **kwargs):
    return [intent.target for stage in parse_command(text, scene, **kwargs).stages for intent in stage]


def test_exact_name_beats_a_noun_match(kitchen):
    assert objects_of("clean the table", kitchen) == ["table"]
    assert objects_of("clean the coffee table", kitchen) == ["coffee_table"]
    assert objects_of("clean the kitchen table", kitchen) == ["table"]


def test_a_relation_can_overrule_the_exact_name(kitchen):
    assert objects_of("clean the table in the living room", kitchen) == ["coffee_table"]
    assert objects_of("pick up the book on the table", kitchen) == ["red_book"]


@pytest.mark.parametrize(
    "text, obj",
    [
        ("pick up the cup on the table", "blue_cup"),
        ("pick up the cup that is on the counter", "red_cup"),
        ("take the book from the coffee table", "red_book"),
        ("grab the thing in the sink", "sponge"),
        ("take the fruit out of the fridge", "apple"),
    ],
)
def test_relations_ground_against_the_state(kitchen, text, obj):
    assert objects_of(text, kitchen) == [obj]


def test_relations_use_the_given_state(kitchen):
    moved = WorldState.of(["(on red_cup table)", "(on blue_cup counter)", "(robot-at kitchen)"])
    assert objects_of("pick up the cup on the table", kitchen, state=moved) == ["red_cup"]


def test_colour_and_synonym(kitchen):
    assert objects_of("pick up the red mug", kitchen) == ["red_cup"]
    assert objects_of("put the blue glass on the counter", kitchen) == ["blue_cup"]


def test_plurals_and_quantifiers_take_every_match(kitchen):
    for text in ("put both cups in the sink", "put the cups in the sink", "put all the mugs in the sink"):
        assert objects_of(text, kitchen) == ["red_cup", "blue_cup"]
    assert objects_of("find every book", kitchen) == ["blue_book", "red_book"]


def test_pronouns_follow_the_last_fitting_mention(kitchen):
    assert objects_of("open the drawer, take the spoon and close it", kitchen) == ["drawer", "spoon", "drawer"]
    parsed = parse_command("find both cups and put them in the sink", kitchen)
    assert [i.obj for i in parsed.stages[1]] == ["red_cup", "blue_cup"]
    assert targets_of("go to the sofa and put the ball there", kitchen) == ["sofa", "sofa"]


def test_it_without_a_mention_is_what_the_robot_holds(kitchen):
    holding = WorldState.of(["(holding apple)", "(robot-at kitchen)"])
    assert parse_command("put it on the table", kitchen, state=holding).stages == ((Intent("place", "apple", "table", "on"),),)


def test_ambiguity_asks_choose_when_given(kitchen):
    asked = []

    def choose(question, names, descriptions):
        asked.append((question, list(names), list(descriptions)))
        return "blue_cup"

    assert objects_of("pick up the cup", kitchen, choose=choose) == ["blue_cup"]
    assert asked == [("Which cup: red_cup or blue_cup?", ["red_cup", "blue_cup"], ["red_cup on the counter", "blue_cup on the table"])]


def test_a_choice_outside_the_candidates_is_still_ambiguous(kitchen):
    with pytest.raises(AmbiguousReference):
        parse_command("pick up the cup", kitchen, choose=lambda q, n, d: "ball")


def test_unknown_objects_name_the_closest_things(kitchen):
    with pytest.raises(UnknownObject) as caught:
        parse_command("find the green cup", kitchen)
    assert set(caught.value.candidates) == {"red_cup", "blue_cup"}
    with pytest.raises(UnknownObject) as caught:
        parse_command("pick up the purple elephant", kitchen)
    assert caught.value.candidates


@pytest.mark.parametrize(
    "text", ["put the table on a cup", "pick up the kitchen", "slice the red cup", "open the table", "turn on the sofa",
             "heat the table"]
)
def test_impossible_by_type_is_invalid_goal(kitchen, text):
    with pytest.raises(InvalidGoal):
        intents_to_goals(parse_command(text, kitchen).stages, kitchen)


def test_a_synonym_of_a_name_reads_as_that_name(kitchen):
    assert objects_of("wipe the desk", kitchen) == ["table"]
    assert targets_of("put the ball on the desk", kitchen) == ["table"]


def test_a_quantifier_takes_every_object_of_the_noun_not_only_the_named_one(kitchen):
    assert sorted(objects_of("clean every table", kitchen)) == ["coffee_table", "table"]


def test_a_participle_introduces_a_relation(kitchen):
    assert objects_of("grab the cup sitting on the table", kitchen) == ["blue_cup"]
    assert objects_of("take the book lying on the coffee table", kitchen) == ["red_book"]


def test_an_embedded_question_ends_with_its_copula(kitchen):
    assert objects_of("find out where the ball is", kitchen) == ["ball"]


@pytest.mark.parametrize(
    "text, objects",
    [
        ("put the red and the blue cup in the sink", ["red_cup", "blue_cup"]),
        ("put the red and blue books on the table", ["red_book", "blue_book"]),
        ("put the red cup into the sink and the blue one on the table", ["red_cup", "blue_cup"]),
        ("pick up the red cup and then the blue one", ["red_cup", "blue_cup"]),
    ],
)
def test_a_phrase_without_a_noun_borrows_the_one_named_nearby(kitchen, text, objects):
    assert objects_of(text, kitchen) == objects


def test_a_colour_alone_with_no_noun_nearby_is_still_ambiguous(kitchen):
    with pytest.raises(AmbiguousReference):
        parse_command("grab the red thing", kitchen)


def test_a_door_alone_is_a_thing_the_openable_predicate_holds_for_named_in_the_command(kitchen):
    assert objects_of("take the apple out of the fridge, then shut the door", kitchen) == ["apple", "fridge"]
    with pytest.raises(AmbiguousReference) as caught:
        parse_command("shut the door", kitchen)
    assert set(caught.value.candidates) == {"fridge", "drawer", "microwave"}


@pytest.mark.parametrize(
    "text, obj",
    [("pick up the cup that is red", "red_cup"), ("grab the cup which is blue", "blue_cup"), ("take the book that's red", "red_book")],
)
def test_a_colour_in_a_relative_clause_narrows_like_an_adjective(kitchen, text, obj):
    assert objects_of(text, kitchen) == [obj]


@pytest.mark.parametrize("text, obj", [("search the kitchen for the spoon", "spoon"), ("look in the fridge for the apple", "apple")])
def test_what_is_searched_for_follows_for(kitchen, text, obj):
    assert parse_command(text, kitchen).stages == ((Intent("find", obj),),)


def test_both_before_coordinated_phrases_pairs_them_and_counts_nothing(kitchen):
    assert objects_of("clean both the table and the counter", kitchen) == ["table", "counter"]
    assert objects_of("put both cups and the bowl in the sink", kitchen) == ["red_cup", "blue_cup", "bowl"]


def test_other_excludes_what_an_earlier_group_of_the_clause_names(kitchen):
    assert objects_of("put the red cup in the sink and the other cup on the counter", kitchen) == ["red_cup", "blue_cup"]


def test_there_can_be_the_place_a_relation_named(kitchen):
    assert targets_of("pick up the ball from the sofa and put the red book there", kitchen) == [None, "sofa"]


@pytest.mark.parametrize(
    "text, obj",
    [("pick up the cup next to the bowl", "red_cup"), ("grab the bowl beside the red cup", "bowl")],
)
def test_next_to_means_sharing_a_place(kitchen, text, obj):
    assert objects_of(text, kitchen) == [obj]


def test_a_destination_next_to_an_object_is_what_holds_it(kitchen):
    assert targets_of("put the apple on the counter next to the bowl", kitchen) == ["counter"]


def test_a_destination_that_can_take_the_object_beats_a_room(kitchen):
    assert targets_of("put the red book on the table in the living room", kitchen) == ["coffee_table"]


def test_put_next_to_an_object_puts_it_where_that_object_is(kitchen):
    assert targets_of("put the ball next to the red book", kitchen) == ["coffee_table"]
    assert targets_of("put the spoon beside the sponge", kitchen) == ["sink"]
    with pytest.raises(InvalidGoal):
        parse_command("put the red cup next to the sink", kitchen)


def test_there_with_no_place_mentioned_is_where_the_last_object_is(kitchen):
    assert targets_of("find the ball and go there", kitchen) == [None, "sofa"]


def test_it_before_its_reordered_clause_can_be_a_relations_landmark(kitchen):
    assert objects_of("grab the apple out of the fridge after you open it", kitchen) == ["fridge", "apple"]


def test_a_definite_phrase_several_fit_means_the_one_mentioned_before(kitchen):
    assert objects_of("pick up the red cup and put the cup in the sink", kitchen) == ["red_cup", "red_cup"]
    any_cup = parse_command("pick up a cup and put the cup in the sink", kitchen).stages
    assert [stage[0].any_of for stage in any_cup] == [("red_cup", "blue_cup"), ("red_cup", "blue_cup")]
    with pytest.raises(AmbiguousReference):
        parse_command("pick up the ball and put the cup in the sink", kitchen)
