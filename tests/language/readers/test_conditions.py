"""Conditions: "make sure X is Y" is the command reaching Y, "check whether X is Y" the question whether it is."""

import pytest

from cogplan.language.readers.conditions import read_conditions


@pytest.mark.parametrize("said, meant", [
    ("Make sure the fridge is closed", ("close the fridge", "goal")),
    ("please ensure the lamp is on.", ("turn on the lamp", "goal")),
    ("see to it that the tomato is hot", ("heat the tomato", "goal")),
    ("make sure the red cup is on the table", ("put the red cup on the table", "goal")),
    ("check that the apple is inside the fridge", ("put the apple in the fridge", "goal")),
    ("Go and check whether the fridge is open", ("is the fridge open?", "question")),
    ("check if the apple is in the fridge", ("is the apple in the fridge?", "question")),
    ("find out whether the cups are on the table", ("are the cups on the table?", "question")),
])
def test_a_condition_becomes_the_command_or_question_it_asks_for(kitchen, said, meant):
    assert read_conditions(said, kitchen.domain) == meant


@pytest.mark.parametrize("said", ["put the red cup on the table", "make sure of it", "make sure the fridge is purple",
                                  "check the fridge"])
def test_what_states_no_condition_it_knows_is_left_to_the_other_readers(kitchen, said):
    assert read_conditions(said, kitchen.domain) is None


def test_a_condition_is_carried_out_and_a_check_answered(cogplan):
    status, out, _ = cogplan("run", "make sure the fridge is open", "--backend", "symbolic", "--json")
    assert status == 0 and out["goals"] == [["(open fridge)"]] and "(open fridge)" in out["final_state"]
    status, out, _ = cogplan("run", "Go and check whether the fridge is open", "--backend", "symbolic", "--json")
    assert status == 0 and out["answer"]["text"] == "No: the fridge is not open." and out["plan"] == []
