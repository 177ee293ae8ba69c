"""Tidying: what is closed again after a command."""

from cogplan.goals import tidy_goals
from cogplan.world import parse_atom


def atoms(*texts):
    return tuple(parse_atom(t) for t in texts)


def test_a_container_things_are_only_put_in_is_shut_again(kitchen):
    initial = kitchen.initial_state
    opened = initial.with_changes(add=[parse_atom("(open fridge)")])
    put = atoms("(in tomato fridge)")
    assert tidy_goals(kitchen, initial, opened, put) == atoms("(not (open fridge))")
    asked = atoms("(in tomato fridge)", "(open fridge)")
    assert tidy_goals(kitchen, initial, opened, asked) == ()
