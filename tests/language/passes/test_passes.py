"""The clause passes in order, the discourse a frozen value each returns anew, and what each pass gave."""

import dataclasses

import pytest

from goal_layer import goals_of, parse_command

from cogplan.language.passes.normalise import annotate_command
from cogplan.language.passes.clauses import split_clauses
from cogplan.language.records.discourse import Discourse
from cogplan.language.passes.order import read_clause
from cogplan.language.records.references import GroundingContext
from cogplan.language.passes.order import PASS_ORDER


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


def test_the_order_and_the_trace_derive_from_the_one_list_of_passes(kitchen):
    from cogplan.language.passes.order import CLAUSE_PASSES, COMMAND_PASSES, GROUP_PASSES, PASSES

    assert PASSES == (*COMMAND_PASSES, *GROUP_PASSES, *CLAUSE_PASSES)
    assert PASS_ORDER == tuple(step.name for step in PASSES) == (
        "normalise", "clauses", "frames", "ground", "places", "vessels", "share", "intents")
    parsed = parse_command("put the red cup in the sink", kitchen)
    assert tuple(found.name for found in parsed.explanation.passes) == PASS_ORDER


def test_each_candidate_split_is_read_by_ground_places_and_vessels_before_one_is_kept(read_clauses):
    (reading,), _ = read_clauses("put the red cup on the counter in the sink")
    (group,) = reading.groups
    splits = [c for c in group.candidates if c.reading == "split"]
    assert [" ".join(w.text for w in c.target_words) for c in splits] == ["the counter in the sink", "the sink"]
    assert all(c.grounded is not None and c.placed is not None and c.carried is not None for c in splits)
    assert group.kept is splits[1] and group.arguments.target.names == ("sink",)


def test_a_failure_while_grounding_is_reported_as_the_ground_pass(kitchen, monkeypatch):
    # The grounder gives what it cannot find as a value, raised when a phrase is settled (the intents
    # pass); a grounder that raises, as a domain's error would, stops the ground pass itself.
    from cogplan.errors import UnknownObject
    from cogplan.language.passes import phrases

    grounder = phrases.ground_noun_phrase

    def refusing(words, *args, **kwargs):
        if any(w.lower == "dragon" for w in words):
            raise UnknownObject("the grounder refuses dragons")
        return grounder(words, *args, **kwargs)

    monkeypatch.setattr(phrases, "ground_noun_phrase", refusing)
    with pytest.raises(UnknownObject) as refused:
        parse_command("pick up the ball, then put the dragon in the sink", kitchen)
    trace = refused.value.reading.trace_json()["passes"]
    assert [p["pass"] for p in trace] == ["normalise", "clauses", "frames", "ground"]
    assert trace[-1]["output"] == {"error": "the grounder refuses dragons", "clause": 2}
    assert [c["groups"][0]["object"] for c in trace[2]["output"]] == ["the ball", "the dragon"]


def test_a_failure_while_resolving_places_is_reported_as_the_places_pass(kitchen, monkeypatch):
    from cogplan.errors import InvalidGoal
    from cogplan.language.passes import places

    def refusing(landmark, relation, context):
        raise InvalidGoal(f"no place {relation} {landmark.phrase}")

    monkeypatch.setattr(places, "place_by", refusing)
    with pytest.raises(InvalidGoal) as refused:
        parse_command("put the red cup next to the bowl", kitchen)
    trace = refused.value.reading.trace_json()["passes"]
    assert [p["pass"] for p in trace][-2:] == ["ground", "places"]
    assert trace[-1]["output"]["error"] == "no place beside the bowl"
    assert trace[-2]["output"][0]["groups"][0] == {"object": "red_cup", "destination": "bowl"}
