"""Named places and stated preferences read off commands in the kitchen: what is noted, what a name grounds to
afterwards, what is refused, and which one of a kind a preference settles on."""

import pytest
from goal_layer import goals_of

from cogplan.errors import AmbiguousReference, InvalidGoal, UnknownObject
from cogplan.language import read_command
from cogplan.language.readers.naming import NamedPlace, read_naming
from cogplan.language.readers.preferences import read_preference
from cogplan.language.records.discourse import Preferred


def read(text, scene, **given):
    return read_command(text, scene, goals_of=goals_of(scene), **given)


def stages(reading):
    return [[str(intent) for intent in stage] for stage in reading.intents]


@pytest.mark.parametrize("said, name, thing", [
    ("the bowl is our fruit bowl", "the fruit bowl", "bowl"),
    ("We call the bowl the fruit bowl.", "the fruit bowl", "bowl"),
    ("call the coffee table the reading table", "the reading table", "coffee_table"),
    ("the sofa is called the comfy spot", "the comfy spot", "sofa"),
    ("in our house we call the drawer the junk drawer", "the junk drawer", "drawer"),
])
def test_a_naming_is_noted_with_an_answer_that_says_so(kitchen, said, name, thing):
    reading = read(said, kitchen)
    assert reading.told == (NamedPlace(name, thing, said.rstrip(".")),) and reading.intents == ()
    assert reading.answer.text == f"noted: '{name}' is the {thing.replace('_', ' ')}"


@pytest.mark.parametrize("said", ["I prefer the blue cup", "my favourite cup is the blue one",
                                  "I like my coffee in the blue cup", "the blue cup is my favorite",
                                  "I like the blue cup best", "I'd rather have the blue cup"])
def test_a_preference_is_noted_as_the_one_of_its_kind(kitchen, said):
    reading = read(said, kitchen)
    assert [(p.about, p.thing) for p in reading.told] == [("cup", "blue_cup")]
    assert reading.answer.text == "noted: your preferred cup is the blue cup"


@pytest.mark.parametrize("command", ["put the apple in the bowl", "the apple is in the fridge", "call me later",
                                     "bring me the cup I prefer to drink from", "is the bowl our fruit bowl?",
                                     "I prefer you put the apple in the fridge", "the apple is our dessert, put it away"])
def test_instructions_and_questions_are_no_naming_or_preference(kitchen, command):
    state = kitchen.initial_state
    assert read_naming(command, kitchen, state) is None
    assert read_preference(command, kitchen, state) is None


def test_a_name_grounds_to_its_thing_and_the_reading_says_it_was_the_households(kitchen):
    named = read("the coffee table is our reading table", kitchen).told
    assert stages(read("put the red book on the reading table", kitchen)) == [["place red_book on table"]]
    reading = read("put the red book on the reading table", kitchen, places=named)
    assert stages(reading) == [["place red_book on coffee_table"]]
    household = next(found.output for found in reading.readers if found.reader == "household")
    assert household["named by the household"] == ["'the reading table' is the coffee table"]
    assert "named by the household 'the reading table' is the coffee table" in reading.describe()


@pytest.mark.parametrize("said, error, words", [
    ("call the bowl the red cup", InvalidGoal, "'the red cup' is already what red_cup is called"),
    ("call the apple the mug", InvalidGoal, "red_cup, blue_cup"),
    ("we call the bowl the table", InvalidGoal, "table, coffee_table"),
    ("the vase is our fruit bowl", UnknownObject, "no 'vase'"),
    ("the cup is our tea cup", AmbiguousReference, "Which cup to call 'the tea cup': red_cup or blue_cup?"),
    ("I prefer the dragon", UnknownObject, "no 'dragon'"),
])
def test_a_name_that_would_shadow_or_names_nothing_here_is_refused_not_guessed(kitchen, said, error, words):
    with pytest.raises(error) as refused:
        read(said, kitchen)
    assert words in refused.value.message


@pytest.mark.parametrize("command", ["bring me a cup", "bring me the cup", "put the cup in the sink"])
def test_a_preference_settles_which_cup_and_says_why(kitchen, command):
    preferred = (Preferred("cup", "blue_cup", "I prefer the blue cup"),)
    reading = read(command, kitchen, preferred=preferred)
    assert "blue_cup" in stages(reading)[0][0] and "red_cup" not in stages(reading)[0][0]
    assert reading.chosen == ("the blue cup: your preferred cup",)


def test_without_a_preference_of_that_kind_the_cup_is_asked_as_before(kitchen):
    with pytest.raises(AmbiguousReference, match="Which cup"):
        read("bring me the cup", kitchen, preferred=(Preferred("book", "red_book"),))
    said = read("bring me the red cup", kitchen, preferred=(Preferred("cup", "blue_cup"),))
    assert stages(said) == [["bring red_cup"]] and said.chosen == ()
    assert read("bring me the book", kitchen, preferred=(Preferred("book", "red_book"),)).chosen == \
        ("the red book: your preferred book",)
