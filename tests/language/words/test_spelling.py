"""Misspellings of any known word put right before parsing, by the word's place; correct words kept."""

import pytest

from goal_layer import parse_command

from cogplan.language.words.spelling import correct_spelling


@pytest.mark.parametrize("text, meant", [
    ("put a clened cup in the sink", "put a cleaned cup in the sink"),
    ("put a heatd apple on the table", "put a heated apple on the table"),
    ("rinsse the mug and plce it in the fridg", "rinse the mug and place it in the fridge"),
    ("cut the apple, coold a slice", "cut the apple, cool a slice"),  # a verb where a clause begins
    ("examin the book", "examine the book"),
    ("put the wiped cup in the sink", "put the cleaned cup in the sink"),  # a participle of a domain verb
    ("pick up the apple carefuly", "pick up the apple carefully"),  # no domain word is that close: English's
])
def test_a_one_letter_slip_is_read_as_the_word_meant(kitchen, text, meant):
    assert correct_spelling(text, kitchen) == meant


@pytest.mark.parametrize("text", [
    "put the cup on the counter",
    "don't touch the red cup",  # an apostrophe: left as it is
    "put the self on the fridge",  # an English word: the noun's own reader (heads.py) reads it
    "put 2 cups in the sink",
    "take the mug, then rinse it",
])
def test_known_words_are_kept(kitchen, text):
    assert correct_spelling(text, kitchen) == text


def test_a_misspelt_verb_and_state_make_the_reading_they_meant(kitchen):
    ((intent,),) = parse_command("Plce a clened mug in the sink.", kitchen).stages
    assert (intent.verb, intent.target, intent.states) == ("place", "sink", ("(clean ?object)",))
    assert set(intent.any_of) == {"red_cup", "blue_cup"}, "a mug: any cup"
