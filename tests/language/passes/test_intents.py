"""Emitting intents: each settled phrase recorded, the discourse returned with what was named."""

import pytest

from cogplan.errors import InvalidGoal


def test_emitting_records_each_phrase_and_returns_the_last_destination(read_clauses):
    (reading,), context = read_clauses("put the red cup in the sink")
    assert [(p.role, p.names) for p in reading.phrases] == [("object", ("red_cup",)), ("target", ("sink",))]
    assert context.last_target.names == ("sink",) and context.last_object.names == ("red_cup",)


def test_a_plural_gives_one_intent_for_each_thing_it_names(read_clauses):
    (reading,), _ = read_clauses("put both books on the table")
    assert {str(i) for i in reading.intents} == {"place red_book on table", "place blue_book on table"}


def test_a_thing_cannot_be_put_on_itself(read_clauses):
    with pytest.raises(InvalidGoal, match="itself"):
        read_clauses("put the bowl in the bowl")
