"""Splitting commands into clauses: coordination, gapped verbs, sequence words and reordering."""

import pytest

from goal_layer import parse_command

from cogplan.errors import UnparseableCommand
from cogplan.language.intent import Intent


def test_a_gapped_verb_gives_one_intent_per_pair(kitchen):
    parsed = parse_command("Put the red cup on the table and the blue cup on the counter", kitchen)
    assert parsed.stages == ((Intent("place", "red_cup", "table", "on"), Intent("place", "blue_cup", "counter", "on")),)


def test_then_repeats_the_verb_in_a_new_stage(kitchen):
    parsed = parse_command("put the red cup in the sink, then the blue cup", kitchen)
    assert parsed.stages == ((Intent("place", "red_cup", "sink", "in"),), (Intent("place", "blue_cup", "sink", "in"),))
    assert parsed.explanation.frames[1].inherited_verb


def test_and_shares_the_destination_between_objects(kitchen):
    parsed = parse_command("put the red cup and the blue cup in the sink", kitchen)
    assert [i.target for i in parsed.stages[0]] == ["sink", "sink"]


@pytest.mark.parametrize(
    "text",
    [
        "open the drawer, then take the spoon",
        "first open the drawer and then take the spoon",
        "After opening the drawer, take the spoon",
        "take the spoon after you open the drawer",
        "Before taking the spoon, open the drawer",
        "take the spoon, but first open the drawer",
    ],
)
def test_every_way_of_ordering_gives_the_same_stages(kitchen, text):
    assert parse_command(text, kitchen).stages == ((Intent("open", "drawer"),), (Intent("pick", "spoon"),))


def test_going_to_two_places_goes_one_after_the_other(kitchen):
    parsed = parse_command("go to the kitchen and the living room", kitchen)
    assert parsed.stages == ((Intent("go", None, "kitchen"),), (Intent("go", None, "living_room"),))


def test_a_purpose_clause_is_a_later_step(kitchen):
    parsed = parse_command("go to the kitchen to get the apple", kitchen)
    assert parsed.stages == ((Intent("go", None, "kitchen"),), (Intent("pick", "apple"),))


def test_interjections_are_skipped_but_unknown_actions_are_not(kitchen):
    assert parse_command("hmm, pick up the bowl", kitchen).stages == ((Intent("pick", "bowl"),),)
    with pytest.raises(UnparseableCommand):
        parse_command("pick up the bowl and dance", kitchen)
    with pytest.raises(UnparseableCommand) as caught:
        parse_command("eat the apple", kitchen)
    assert "eat" in caught.value.message


@pytest.mark.parametrize("text", ["go and grab the ball", "go get the ball", "go fetch the ball"])
def test_a_bare_go_before_another_verb_is_part_of_it(kitchen, text):
    assert parse_command(text, kitchen).stages == ((Intent("pick", "ball"),),)


def test_go_with_a_verb_keeps_the_verb_not_a_destination(kitchen):
    assert parse_command("go open the fridge", kitchen).stages == ((Intent("open", "fridge"),),)


def test_a_trailing_first_moves_its_own_clause(kitchen):
    in_place = parse_command("go to the kitchen first, then clean the table", kitchen)
    assert in_place.stages == ((Intent("go", None, "kitchen"),), (Intent("clean", "table"),))
    moved = parse_command("clean the table, pick up the blue cup first", kitchen)
    assert moved.stages == ((Intent("pick", "blue_cup"),), (Intent("clean", "table"),))


def test_start_by_orders_like_first(kitchen):
    parsed = parse_command("start by opening the fridge, then take the apple", kitchen)
    assert parsed.stages == ((Intent("open", "fridge"),), (Intent("pick", "apple"),))


def test_a_comma_after_a_sequence_phrase_still_joins(kitchen):
    parsed = parse_command("put the bowl in the sink. after that, clean the counter", kitchen)
    assert parsed.stages == ((Intent("place", "bowl", "sink", "in"),), (Intent("clean", "counter"),))


@pytest.mark.parametrize("text", ["go to the fridge and eat the apple", "go to the kitchen and make me a sandwich"])
def test_an_unknown_action_after_and_is_refused_even_with_a_known_noun(kitchen, text):
    with pytest.raises(UnparseableCommand):
        parse_command(text, kitchen)


def test_next_before_a_preposition_is_not_a_sequence_word(kitchen):
    parsed = parse_command("grab the apple, then put it on the counter next to the bowl", kitchen)
    assert parsed.stages == ((Intent("pick", "apple"),), (Intent("place", "apple", "counter", "on"),))


@pytest.mark.parametrize(
    "text, expected",
    [
        ("slice and heat the tomato in the microwave", ((Intent("slice", "tomato"),), (Intent("heat", "tomato", "microwave", "in"),))),
        ("wash and put the red cup in the drawer", ((Intent("clean", "red_cup"),), (Intent("place", "red_cup", "drawer", "in"),))),
    ],
)
def test_a_verb_with_no_words_of_its_own_shares_the_next_verbs_object(kitchen, text, expected):
    assert parse_command(text, kitchen).stages == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        ("slice the tomato and cool in the fridge", ((Intent("slice", "tomato"),), (Intent("cool", "tomato", "fridge", "in"),))),
        ("heat the red cup and put in the drawer", ((Intent("heat", "red_cup"),), (Intent("place", "red_cup", "drawer", "in"),))),
        ("pick up the ball and move to the kitchen", ((Intent("pick", "ball"),), (Intent("go", None, "kitchen"),))),
    ],
)
def test_a_put_or_act_verb_with_only_a_destination_takes_the_last_object(kitchen, text, expected):
    assert parse_command(text, kitchen).stages == expected
