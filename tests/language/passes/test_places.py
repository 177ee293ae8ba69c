"""Resolving places: next to a thing is where it stands; the rule that decided is kept for the explanation."""

import pytest

from cogplan.errors import InvalidGoal


def test_next_to_a_graspable_thing_is_where_it_stands(read_clauses):
    (reading,), _ = read_clauses("put the apple next to the bowl")
    (args,) = reading.read
    assert args.target.names == ("counter",) and args.placed == ("beside",)


def test_put_it_back_is_where_it_was(read_clauses):
    readings, _ = read_clauses("pick up the apple, then put it back")
    assert readings[1].read[0].placed == ("back",)
    assert [str(i) for i in readings[1].intents] == ["place apple in fridge"]


def test_next_to_furniture_its_scene_says_nothing_of_is_refused(read_clauses):
    with pytest.raises(InvalidGoal, match="next to"):
        read_clauses("put the apple next to the sink")
