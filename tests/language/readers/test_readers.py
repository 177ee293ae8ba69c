"""The readers that run before the passes, in their one order, and `read_command`: what each found and did,
the reading it gives, and the reading so far an error carries."""

import dataclasses
import typing

import pytest
from goal_layer import goals_of

from cogplan.errors import InvalidGoal, UnknownObject
from cogplan.goals import GoalStages, intents_to_goals
from cogplan.language import Reading, read_command
from cogplan.language.intent import Intent
from cogplan.language.readers.order import READERS_IN_ORDER
from cogplan.world import parse_atom

RULES = ["corrections", "addressee", "household", "habits", "habit destinations", "constraints", "conditions", "clearing", "question", "shorthand"]


def read(text, scene, **given):
    return read_command(text, scene, goals_of=goals_of(scene), **given)


def _holds_any(hint) -> bool:
    return hint is typing.Any or any(_holds_any(arg) for arg in typing.get_args(hint))


def test_the_readers_run_in_the_order_of_one_list():
    assert [name for name, _ in READERS_IN_ORDER] == ["model", *RULES]


def test_a_command_for_the_passes_is_read_by_every_rule_reader_first(kitchen):
    reading = read("put the red cup in the sink, but leave the bowl where it is", kitchen)
    assert [found.reader for found in reading.readers] == RULES  # the model is not asked with --nlu spacy
    said = {found.reader: found.output for found in reading.readers}
    assert said["constraints"]["untouched"] == ["bowl"] and said["question"] is None and said["habits"] is None
    assert reading.reader == "spacy" and reading.atoms is None and reading.reader_note is None
    assert reading.intents == reading.parsed.stages == ((Intent("place", "red_cup", "sink", "in"),),)
    assert reading.passes == reading.parsed.explanation.passes and reading.constraints.untouched == ("bowl",)
    assert intents_to_goals(reading.intents, kitchen).as_strings() == [["(in red_cup sink)"]]  # as the core makes goals


def test_the_reading_is_a_frozen_value_with_no_field_left_untyped():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Reading("x").reader = "llm"
    hints = typing.get_type_hints(Reading)
    assert set(hints) >= {"command", "reader", "reader_note", "parsed", "intents", "atoms", "answer", "named",
                          "constraints", "habits", "noted", "readers", "passes"}
    assert not [name for name, hint in hints.items() if _holds_any(hint)]


def test_a_command_that_only_states_habits_ends_with_the_habits_reader(kitchen):
    reading = read("we keep the cups in the drawer", kitchen)
    assert [found.reader for found in reading.readers] == ["corrections", "addressee", "household", "habits"]
    assert reading.answer.text.startswith("noted: ") and [h.where for h in reading.noted] == ["drawer"]
    assert reading.habits == reading.noted and reading.intents == () and reading.parsed is None
    assert reading.readers[3].output == {"stated": ["cups go in drawer"], "rest": ""}


def test_where_a_habit_sends_things_is_written_in_before_the_passes(kitchen):
    reading = read("We keep the cups in the drawer. Put the red cup away.", kitchen)
    destinations = next(found.output for found in reading.readers if found.reader == "habit destinations")
    assert destinations == {"text": "Put the red cup in drawer", "habits": ["cups go in drawer"]}
    assert reading.parsed.text == "Put the red cup in drawer" and reading.noted == reading.habits


def test_a_question_is_answered_by_the_question_reader_and_the_shorthand_not_asked(kitchen):
    reading = read("where is the red cup?", kitchen)
    assert [found.reader for found in reading.readers] == RULES[:9]
    assert reading.answer.facts == ("(on red_cup counter)",) and reading.readers[-1].output == reading.answer.to_json()
    assert reading.mentions[0].names == ("red_cup",)


def test_a_shorthand_gives_stages_of_intents_and_what_it_named(kitchen):
    state = kitchen.initial_state.with_changes(
        add=[parse_atom(a) for a in ("(holding blue_cup)", "(robot-at table)")],
        delete=[parse_atom(d) for d in ("(on blue_cup table)", "(hand-empty)", "(robot-at kitchen)")])
    reading = read("put it down", kitchen, state=state)
    assert reading.intents == ((Intent("place", "blue_cup", "table"),),) and reading.parsed is None
    assert reading.readers[-1].output == {"intents": [["place blue_cup to table"]]}
    assert [m.names for m in reading.mentions] == [("table",), ("blue_cup",)]
    assert intents_to_goals(reading.intents, kitchen).as_strings() == [["(on blue_cup table)"]]


def test_a_refusal_by_a_reader_carries_the_readers_so_far_and_its_error(kitchen):
    with pytest.raises(UnknownObject) as refused:
        read("put the cup in the sink, but don't touch the dragon", kitchen)
    trace = refused.value.reading.trace_json()
    assert [r["reader"] for r in trace["readers"]] == RULES[:6] and trace["passes"] == []
    assert "dragon" in trace["readers"][-1]["output"]["error"]


def test_a_refusal_by_a_pass_carries_every_reader_and_the_passes_up_to_it(kitchen):
    with pytest.raises(UnknownObject) as refused:
        read("pick up the ball, then put the dragon in the sink", kitchen)
    reading = refused.value.reading
    assert isinstance(reading, Reading) and [r.reader for r in reading.readers] == RULES
    assert reading.passes[-1].name == "intents" and "dragon" in reading.passes[-1].output["error"]
    assert "reader 10 shorthand: -" in reading.describe_trace() and "pass 8 intents:" in reading.describe_trace()


def test_the_model_reader_asked_first_says_why_its_goals_were_not_used(kitchen, monkeypatch):
    for name in ("OPENAI_BASE_URL", "OPENAI_API_KEY", "COGPLAN_LLM_MODEL"):
        monkeypatch.delenv(name, raising=False)
    reading = read("put the red cup in the sink", kitchen, nlu="llm")
    assert [found.reader for found in reading.readers] == ["model", *RULES]
    assert "no model named" in reading.readers[0].output["not used"]
    assert reading.reader == "spacy" and reading.reader_note.startswith("the language model's goals were not used")
    with pytest.raises(UnknownObject) as refused:
        read("put the dragon in the sink", kitchen, nlu="auto")
    assert [r.reader for r in refused.value.reading.readers] == [*RULES, "model"]
    assert refused.value.reader_note == refused.value.reading.reader_note and "no model named" in refused.value.reader_note


def test_the_core_makes_goal_stages_of_a_reading_and_checks_its_constraints(kitchen):
    from cogplan.language.readers.constraints import check_goals

    reading = read("put the bowl in the sink, but leave the bowl where it is", kitchen)
    goals = GoalStages(reading.atoms, kitchen) if reading.atoms is not None else intents_to_goals(reading.intents, kitchen)
    with pytest.raises(InvalidGoal, match="leave bowl alone"):
        check_goals(reading.constraints, [goal for stage in goals.stages for goal in stage])
