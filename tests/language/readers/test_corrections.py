"""Self-corrections: each replaces what it corrects, read from the correction's first word, and is shown."""

import pytest

from cogplan.language.readers.corrections import apply_corrections
from cogplan.language.words.verb_forms import domain_word_forms


@pytest.fixture(scope="module")
def verbs(kitchen):
    return domain_word_forms(kitchen.domain).verbs


@pytest.mark.parametrize("said, meant, replaced", [
    ("Put the ball in the sink, no wait, on the table", "Put the ball on the table", "in the sink"),
    ("put the cup on the table, actually on the counter", "put the cup on the counter", "on the table"),
    ("pick up the red cup, sorry, the blue one", "pick up the blue cup", "the red cup"),
    ("bring me the red book, I mean the blue book", "bring me the blue book", "the red book"),
    ("put the apple in the bowl or rather the fridge", "put the apple in the fridge", "the bowl"),
    ("put the apple on the table, wait, no, bring me the ball", "bring me the ball", "put the apple on the table"),
])
def test_a_correction_replaces_what_it_corrects(verbs, said, meant, replaced):
    text, corrections = apply_corrections(said, verbs)
    assert text == meant
    assert [c.replaced for c in corrections] == [replaced]


def test_a_marker_opening_the_command_corrects_nothing(verbs):
    assert apply_corrections("Actually, bring me the ball", verbs) == ("bring me the ball", ())


def test_a_command_without_a_correction_is_left_as_it_is(verbs):
    assert apply_corrections("put the red cup on the table", verbs) == ("put the red cup on the table", ())


def test_two_corrections_are_put_in_turn(verbs):
    text, corrections = apply_corrections("put the ball in the sink, no wait, on the table, sorry, the sofa", verbs)
    assert text == "put the ball on the sofa" and len(corrections) == 2


def test_the_corrected_command_is_carried_out_and_parse_shows_the_correction(cogplan):
    status, out, _ = cogplan("run", "Put the ball in the sink, no wait, on the table", "--backend", "symbolic", "--json")
    assert status == 0 and out["goals"] == [["(on ball table)"]] and "(on ball table)" in out["final_state"]
    status, out, _ = cogplan("parse", "pick up the red cup, sorry, the blue one", "--json")
    assert status == 0
    shown = {found["reader"]: found["output"] for found in out["readers"]}
    assert shown["corrections"]["corrections"] == [{"replaced": "the red cup", "by": "the blue cup"}]
    assert out["goals"] == [["(holding blue_cup)"]]
