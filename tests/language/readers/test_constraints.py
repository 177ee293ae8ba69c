"""Constraints a command puts on the way there: things left where they are, actions not taken."""

from __future__ import annotations

import pytest

from cogplan.errors import InvalidGoal
from cogplan.events import EventKind
from cogplan.language.readers.constraints import split_constraints
from cogplan.session import RunConfig, Session, understand
from cogplan.world import parse_atom


@pytest.mark.parametrize("command, rest, untouched, withheld", [
    ("put a cup in the sink but leave the red cup where it is", "put a cup in the sink", ("red_cup",), ()),
    ("put the red cup on the table and don't touch the blue cup", "put the red cup on the table", ("blue_cup",), ()),
    ("put the bowl on the table without opening the fridge", "put the bowl on the table", (), ("(openable fridge)",)),
    ("put the bowl on the table without moving the apple", "put the bowl on the table", ("apple",), ()),
    ("Put the bowl on the table, but keep the spoon as it is.", "Put the bowl on the table", ("spoon",), ()),
    ("put the bowl on the table", "put the bowl on the table", (), ()),
    ("Don't open the fridge, just bring me the tomato", "bring me the tomato", (), ("(openable fridge)",)),
    ("bring me the red book, but do not turn on the lamp", "bring me the red book", (), ("(switchable lamp)",)),
    ("don't forget to close the fridge", "don't forget to close the fridge", (), ()),  # no action is forgetting
])
def test_constraints_are_split_off_and_grounded(kitchen, command, rest, untouched, withheld):
    text, constraints = split_constraints(command, kitchen, kitchen.initial_state)
    assert text.rstrip(".") == rest
    assert constraints.untouched == untouched
    assert tuple(map(str, constraints.withheld)) == withheld


@pytest.mark.parametrize("command, says", [
    ("put the bowl on the table but leave the fridge alone", "without opening"),  # not a thing to pick up
    ("put the red cup on the table but leave the red cup where it is", "says to leave red_cup alone"),
    ("put the bowl on the table without juggling the apple", "no action of this domain"),
    ("put the bowl on the table without opening the bowl", "cannot keep a plan from"),
])
def test_a_constraint_the_domain_cannot_keep_is_invalid_goal(kitchen, command, says):
    with pytest.raises(InvalidGoal) as refused:
        understand(command, kitchen)
    assert says in refused.value.message


def test_a_thing_left_where_it_is_is_never_moved_and_another_is_taken(kitchen):
    session = Session(RunConfig(backend="symbolic"), kitchen)
    try:
        events = []
        outcome = session.run("put a cup in the sink but leave the red cup where it is", events.append)
        assert outcome.report.success
        assert outcome.report.executed[-1] == "(put-in blue_cup sink)"
        assert not any("red_cup" in e.message for e in events if e.kind == EventKind.STATE)  # no step changed it
        assert parse_atom("(on red_cup counter)") in session.state.facts
        assert outcome.to_json()["constraints"]["untouched"] == ["red_cup"]
    finally:
        session.close()


def test_without_opening_the_fridge_what_needs_it_open_cannot_be_planned(kitchen):
    session = Session(RunConfig(backend="symbolic"), kitchen)
    try:
        blocked = session.run("bring me the apple without opening the fridge")
        assert not blocked.report.success and blocked.report.error.kind == "unsolvable"
        assert parse_atom("(open fridge)") not in session.state.facts and blocked.report.executed == []
        fine = session.run("put the bowl on the table without opening the fridge")
        assert fine.report.success and parse_atom("(open fridge)") not in session.state.facts
    finally:
        session.close()


@pytest.mark.pybullet
@pytest.mark.slow
def test_on_pybullet_the_cup_left_where_it_is_stays_put(physics_session):
    import numpy as np

    session, checks = physics_session
    before = np.array(checks.position(session.backend, "red_cup"))
    outcome = session.run("put a cup in the sink but leave the red cup where it is")
    assert outcome.report.success and outcome.report.executed[-1] == "(put-in blue_cup sink)"
    assert np.linalg.norm(np.array(checks.position(session.backend, "red_cup")) - before) < 0.01  # untouched
    assert checks.lying_in(session.backend, "blue_cup", "sink")  # the other cup really lies in the sink


def test_plan_keeps_to_a_constraint_as_run_does(cogplan):
    """The apple is in the shut fridge: a plan that may not open it has no way there, in plan as in run."""
    for verb in ("plan", "run"):
        status, out, _ = cogplan(verb, "bring me the apple, but don't open the fridge", "--json",
                                 *(("--backend", "symbolic") if verb == "run" else ()))
        assert status != 0 and out["error"]["kind"] == "unsolvable", verb
    status, out, _ = cogplan("plan", "Don't open the fridge, just bring me the tomato", "--json")
    assert status == 0 and "(open fridge)" not in out["plan"] and out["plan"][-1] == "(hand-over tomato)"
