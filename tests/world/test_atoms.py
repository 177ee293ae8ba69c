import pytest

from cogplan.world import Atom, GroundAction, WorldState, parse_atom


def test_parse_atom_reads_positive_and_negated_literals():
    assert parse_atom("(on red_cup table)") == Atom("on", ("red_cup", "table"))
    assert parse_atom(" ( not (open fridge) ) ") == Atom("open", ("fridge",), negated=True)
    assert str(parse_atom("(hand-empty)")) == "(hand-empty)"
    assert str(Atom("open", ("fridge",), negated=True)) == "(not (open fridge))"


@pytest.mark.parametrize("text", ["on red_cup table", "(on red_cup", "()", "(not on x)"])
def test_parse_atom_rejects_malformed_text(text):
    with pytest.raises(ValueError):
        parse_atom(text)


def test_state_holds_negated_literal_only_when_atom_absent():
    state = WorldState.of(["(open sink)"])
    assert state.holds(parse_atom("(open sink)"))
    assert not state.holds(parse_atom("(not (open sink))"))
    assert state.holds(parse_atom("(not (open fridge))"))
    assert state.unmet([parse_atom("(open fridge)")]) == [parse_atom("(open fridge)")]


def test_ground_action_applies_deletes_before_adds():
    pick = GroundAction(
        "pick", ("cup", "table", "kitchen"),
        preconditions=(parse_atom("(on cup table)"), parse_atom("(hand-empty)")),
        add_effects=(parse_atom("(holding cup)"),),
        delete_effects=(parse_atom("(on cup table)"), parse_atom("(hand-empty)")),
    )
    state = WorldState.of(["(on cup table)", "(hand-empty)"])
    assert pick.applicable(state) and not pick.effects_hold(state)
    after = pick.apply(state)
    assert after.sorted_strings() == ["(holding cup)"]
    assert pick.effects_hold(after) and not pick.applicable(after)
