"""Questions about the world, answered from the observed state with nothing done; and "put it down"."""

from __future__ import annotations

import pytest

from goal_layer import read_shorthand

from cogplan.errors import UnknownObject
from cogplan.language.readers.questions import read_question
from cogplan.session import RunConfig, Session
from cogplan.world import parse_atom


def _state(kitchen, add=(), delete=()):
    return kitchen.initial_state.with_changes(add=[parse_atom(a) for a in add], delete=[parse_atom(d) for d in delete])


@pytest.mark.parametrize("question, text, facts", [
    ("Is the fridge open?", "No: the fridge is not open.", ["(not (open fridge))"]),
    ("is the fridge closed?", "Yes: the fridge is closed.", ["(not (open fridge))"]),
    ("is the lamp on?", "No: the lamp is not on.", ["(not (switched-on lamp))"]),
    ("Where is the red cup?", "The red cup is on the counter in the kitchen.", ["(on red_cup counter)"]),
    ("where's the spoon?", "The silver spoon is in the drawer in the kitchen.", ["(in spoon drawer)"]),
    ("What is on the table?", "On the table: the blue cup.", ["(on blue_cup table)"]),
    ("what's in the fridge?", "In the fridge: the green apple.", ["(in apple fridge)"]),
    ("Is the apple in the fridge?", "Yes: the green apple is in the fridge.", ["(in apple fridge)"]),
    ("is the red cup on the table?", "No: the red cup is on the counter in the kitchen.", ["(on red_cup counter)"]),
    ("What are you holding?", "Nothing: my hand is empty.", ["(hand-empty)"]),
    ("where are you?", "I am in the kitchen.", ["(robot-at kitchen)"]),
])
def test_a_question_is_answered_from_the_state(kitchen, question, text, facts):
    answer = read_question(question, kitchen, kitchen.initial_state)
    assert answer.text == text and sorted(answer.facts) == sorted(facts)


def test_the_answer_follows_the_state_not_the_scene_file(kitchen):
    moved = _state(kitchen, add=["(holding red_cup)", "(open fridge)"], delete=["(on red_cup counter)", "(hand-empty)"])
    assert read_question("what are you holding?", kitchen, moved).text == "I am holding the red cup."
    assert read_question("where is the red cup?", kitchen, moved).text == "I am holding the red cup."
    assert read_question("is the fridge open?", kitchen, moved).text == "Yes: the fridge is open."


def test_a_phrase_fitting_several_things_is_answered_for_each(kitchen):
    answer = read_question("where is the cup?", kitchen, kitchen.initial_state)
    assert set(answer.about) == {"red_cup", "blue_cup"}
    assert "The red cup is on the counter" in answer.text and "The blue cup is on the table" in answer.text


def test_a_question_about_nothing_in_the_room_is_unknown_object(kitchen):
    with pytest.raises(UnknownObject):
        read_question("where is the purple elephant?", kitchen, kitchen.initial_state)


@pytest.mark.parametrize("text", ["Could you put the ball on the sofa?", "where is the ball? find it",
                                  "Clean The Table?", "pick up the red cup", "where is the ball"])
def test_requests_and_commands_are_not_questions(kitchen, text):
    assert read_question(text, kitchen, kitchen.initial_state) is None


def test_put_it_down_puts_what_is_held_where_the_robot_stands(kitchen):
    at_table = _state(kitchen, add=["(holding blue_cup)", "(robot-at table)"],
                      delete=["(on blue_cup table)", "(hand-empty)", "(robot-at kitchen)"])
    for text in ("put it down", "set the cup down", "leave it there", "Drop it here!"):
        goals, named = read_shorthand(text, kitchen, at_table)
        assert goals.as_strings() == [["(on blue_cup table)"]], text
        assert named[-1].names == ("blue_cup",)  # "it" next is the cup, not the table


def test_put_it_down_in_a_room_puts_it_on_that_rooms_floor(kitchen):
    in_kitchen = _state(kitchen, add=["(holding blue_cup)"], delete=["(on blue_cup table)", "(hand-empty)"])
    goals, _ = read_shorthand("put it down", kitchen, in_kitchen)
    assert goals.as_strings() == [["(on blue_cup kitchen_floor)"]]


def test_with_nothing_held_put_it_down_is_left_to_the_rules(kitchen):
    assert read_shorthand("put it down", kitchen, kitchen.initial_state) is None
    assert read_shorthand("put the cup on the table", kitchen, kitchen.initial_state) is None


def test_in_a_session_a_question_does_nothing_and_it_carries_over(kitchen):
    session = Session(RunConfig(backend="symbolic"), kitchen)
    try:
        before = session.state
        asked = session.run("where is the red cup?")
        assert asked.report.success and asked.report.executed == [] and session.state == before
        payload = asked.to_json()
        assert payload["answer"]["facts"] == ["(on red_cup counter)"] and payload["plan"] == []
        assert asked.account() == "The red cup is on the counter in the kitchen."
        brought = session.run("pick it up")  # "it" is what the question was about
        assert "(holding red_cup)" in {str(a) for a in session.state}
        assert brought.report.success
        put = session.run("put it down")
        assert put.report.executed == ["(place red_cup counter)"]
        assert session.run("what are you holding?").understanding.answer.text == "Nothing: my hand is empty."
    finally:
        session.close()


@pytest.mark.pybullet
@pytest.mark.slow
def test_on_pybullet_questions_read_the_physics_and_put_it_down_sets_it_down(physics_session):
    session, checks = physics_session
    answer = session.run("what is on the table?").understanding.answer
    assert answer.facts == ("(on blue_cup table)",)  # perceived from the bodies
    assert session.run("pick up the blue cup").report.success
    lifted = checks.position(session.backend, "blue_cup")[2]
    assert session.run("what are you holding?").understanding.answer.text == "I am holding the blue cup."
    put = session.run("put it down")
    assert put.report.success and put.report.executed == ["(place blue_cup table)"]
    assert checks.resting_on(session.backend, "blue_cup", "table")  # the cup really rests on the table again
    assert checks.position(session.backend, "blue_cup")[2] < lifted


@pytest.mark.parametrize("question, text, facts", [
    ("Is there anything in the fridge?", "Yes: the green apple is in the fridge.", ["(in apple fridge)"]),
    ("is anything on the sofa?", "Yes: the orange ball is on the sofa.", ["(on ball sofa)"]),
    ("Is there anything in the microwave?", "No: nothing is in the microwave.", []),
    ("Is there a cup on the table?", "Yes: the blue cup is on the table.", ["(on blue_cup table)"]),
    ("are there any cups on the sofa?",
     "No: the red cup is on the counter in the kitchen. The blue cup is on the table in the kitchen.",
     ["(on red_cup counter)", "(on blue_cup table)"]),
])
def test_a_yes_no_question_is_answered_for_what_it_asks_in_one_line(kitchen, question, text, facts):
    """Not a line for every object of the house: "anything" asks what is there, "a cup" whether one is."""
    answer = read_question(question, kitchen, kitchen.initial_state)
    assert answer.text == text and sorted(answer.facts) == sorted(facts)
    assert answer.text.count("Yes") + answer.text.count("No:") == 1


def test_anything_follows_the_state(kitchen):
    emptied = _state(kitchen, add=["(on apple counter)"], delete=["(in apple fridge)"])
    assert read_question("is there anything in the fridge?", kitchen, emptied).text == "No: nothing is in the fridge."
