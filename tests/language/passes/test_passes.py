"""The clause passes in order, the discourse a frozen value each returns anew, and what each pass gave."""

import dataclasses

import pytest

from goal_layer import goals_of, parse_command

from cogplan.language.passes.normalise import annotate_command
from cogplan.language.passes.clauses import split_clauses
from cogplan.language.records.discourse import Discourse
from cogplan.language.passes.order import read_clause
from cogplan.language.records.references import GroundingContext
from cogplan.language.passes.trace import PASS_ORDER


def _discourse(text, scene):
    command = annotate_command(text, scene)
    clauses, _ = split_clauses(command)
    return clauses, Discourse(GroundingContext(command, scene, scene.initial_state), None, goals_of=goals_of(scene))


def test_the_discourse_is_frozen_and_each_clause_returns_a_new_one(kitchen):
    clauses, start = _discourse("pick up the red cup, then put it in the sink", kitchen)
    with pytest.raises(dataclasses.FrozenInstanceError):
        start.last_object = None
    first, after_first = read_clause(clauses[0], start)
    assert start.mentions == () and start.last_object is None  # untouched
    assert after_first.last_object.names == ("red_cup",)
    second, after_second = read_clause(clauses[1], after_first)
    assert [str(i) for i in second.intents] == ["place red_cup in sink"]
    assert after_first.last_target is None and after_second.last_target.names == ("sink",)


def test_a_clause_reading_keeps_each_pass_output(kitchen):
    clauses, start = _discourse("put the red cup and the blue cup in the sink", kitchen)
    reading, _ = read_clause(clauses[0], start)
    assert [a.target is None for a in reading.read] == [True, False]  # as read: only the last names where
    assert [a.target.names for a in reading.shared] == [("sink",), ("sink",)]  # shared across the coordination
    assert {i.obj for i in reading.intents} == {"red_cup", "blue_cup"}


def test_parse_lists_every_pass_in_order_with_its_output(kitchen):
    parsed = parse_command("put the red cup next to the bowl, then take the red book to the table", kitchen)
    passes = parsed.explanation.passes
    assert tuple(p.name for p in passes) == PASS_ORDER
    output = {p.name: p.output for p in passes}
    assert output["normalise"]["words"][:4] == ["put", "the", "red", "cup"] and "take -> carry" in output["normalise"]["verbs"]
    assert [c["marker"] for c in output["clauses"]["clauses"]] == ["start", "then"]
    assert output["frames"][0]["groups"][0]["destination"] == "the bowl"
    place = output["places"][0]["groups"][0]
    assert place["rules"] == ["beside"] and place["destination"] == "counter" and "next to bowl" in place["why"]
    assert output["intents"] == [["place red_cup on counter"], ["place red_book on table"]]
    assert parsed.to_json()["passes"][0] == {"pass": "normalise", "output": output["normalise"]}


def test_the_text_shows_each_pass_under_its_number(kitchen):
    text = parse_command("rinse the red cup and put it in the sink", kitchen).describe()
    headings = [line for line in text.splitlines() if line.startswith("pass ")]
    assert headings == [f"pass {n} {name}:" for n, name in enumerate(PASS_ORDER, 1)]
    assert "stage 2: place red_cup in sink" in text


def test_the_normalise_pass_shows_the_words_put_right(kitchen):
    parsed = parse_command("plce the red cup in the sink", kitchen)
    normalised = parsed.explanation.passes[0].output
    assert normalised["spelling"] == ["plce -> place"] and normalised["words"][0] == "place"
