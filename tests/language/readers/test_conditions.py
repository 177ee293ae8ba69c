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


# --- an order, not an act: "after using X, ..." ---------------------------------------------------------------

from cogplan.language.readers.conditions import drop_used_clause  # noqa: E402
from cogplan.session import understand  # noqa: E402


@pytest.mark.parametrize("said, meant", [
    ("after using the knife, put it in the drawer", "put the knife in the drawer"),
    ("Once you have used the sponge, please put it back in the sink", "put the sponge back in the sink"),
    ("when you're done with the red book, put it on the shelf", "put the red book on the shelf"),
    ("put the spoon on the table when you are done with it.", "put the spoon on the table."),
])
def test_a_clause_of_using_a_thing_first_sets_the_order_and_names_it(said, meant):
    assert drop_used_clause(said) == meant


def test_using_a_thing_for_an_act_is_left_to_the_passes():
    assert drop_used_clause("after using the sponge to wipe the table, put it in the sink") is None
    assert drop_used_clause("put the knife in the drawer") is None


def test_after_using_it_the_thing_goes_where_it_is_told(kitchen):
    assert understand("after using the knife, put it in the drawer", kitchen).goals.as_strings() == [["(in knife drawer)"]]
    assert understand("when you are done with the ball, put it on the table", kitchen).goals.as_strings() == [
        ["(on ball table)"]]


# --- a question asked of what cannot be seen from here: the robot goes and looks ------------------------------

def test_a_check_inside_a_shut_container_opens_it_looks_and_closes_it(kitchen):
    understanding = understand("see if the apple is in the fridge", kitchen)
    assert understanding.answer is None and understanding.reading.asked == "is the apple in the fridge?"
    assert understanding.goals.as_strings() == [["(open fridge)"], ["(not (open fridge))"]]


def test_a_check_of_what_can_be_seen_is_answered_at_once(kitchen):
    understanding = understand("check whether the fridge is open", kitchen)
    assert understanding.answer.text == "No: the fridge is not open." and understanding.goals.as_strings() == []
    assert understand("see if the tomato is in the sink", kitchen).answer is not None  # the sink stands open


def test_the_answer_comes_after_the_look(cogplan):
    status, out, _ = cogplan("run", "find out if there is anything in the drawer", "--backend", "symbolic", "--json")
    assert status == 0 and [step.split()[0] for step in out["plan"]][-2:] == ["(open", "(close"]
    assert out["answer"]["text"].startswith("Yes:") and "spoon" in out["answer"]["text"]
    assert "(in spoon drawer)" in out["answer"]["facts"] and "(open drawer)" not in out["final_state"]
    status, text, _ = cogplan("run", "see if the apple is in the fridge", "--backend", "symbolic")
    assert status == 0 and "Carried out: (navigate kitchen fridge), (open fridge), (close fridge)." in text
    assert "Answer, having looked: Yes: the green apple is in the fridge." in text
