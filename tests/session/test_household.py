"""A session's household memory: habits told in one session used in the next, forgetting as a person says it,
named places and preferences kept, export and import, and a session without memory that touches no file."""

from __future__ import annotations

import json

import pytest

from cogplan.errors import AmbiguousReference, MemoryUnusable, UsageError
from cogplan.session import RunConfig, Session
from cogplan.session.household import HouseholdMemory


def remembering(path, kitchen) -> Session:
    return Session(RunConfig(backend="symbolic", keep_records=False, memory=str(path)), kitchen)


def test_a_habit_told_in_one_session_is_used_by_the_next(kitchen, tmp_path):
    path = tmp_path / "memory.sqlite3"
    with remembering(path, kitchen) as first:
        noted = first.run("we keep the cups on the sofa")
        assert noted.to_json()["answer"]["text"] == "noted: cups go on sofa"
    with remembering(path, kitchen) as second:
        assert [habit.text for habit in second.habits] == ["cups go on sofa"]
        put = second.run("put the red cup away")
        assert put.understanding.goals.as_strings() == [["(on red_cup sofa)"]] and put.report.success
        second.run("cups go in the sink")  # a later statement about the same things replaces the earlier one
    assert [habit.text for habit in HouseholdMemory(path, kitchen).habits()] == ["cups go in sink"]


def test_a_habit_another_session_tells_is_seen_at_once(kitchen, tmp_path):
    path = tmp_path / "memory.sqlite3"
    with remembering(path, kitchen) as one, remembering(path, kitchen) as other:
        one.run("books go on the sofa")
        assert other.plan("put the red book away").understanding.goals.as_strings() == [["(on red_book sofa)"]]


def test_without_memory_a_session_keeps_habits_for_its_length_and_writes_no_file(kitchen, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    with Session(RunConfig(backend="symbolic", keep_records=False), kitchen) as session:
        session.run("books go on the sofa")
        assert [habit.text for habit in session.habits] == ["books go on sofa"]
        assert session.memory is None
    with Session(RunConfig(backend="symbolic", keep_records=False), kitchen) as fresh:
        assert fresh.habits == ()
    assert not (tmp_path / "state").exists()


def test_forgetting_a_thing_as_said_forgets_the_habits_that_would_send_it_somewhere(kitchen, tmp_path):
    with remembering(tmp_path / "memory.sqlite3", kitchen) as session:
        for told in ("we keep the cups on the sofa", "books go on the coffee table", "the ball lives in the sink"):
            session.run(told)
        dropped = session.forget("red cup")
        assert [entry.key for entry in dropped] == ["cup"]
        assert [habit.what for habit in session.habits] == ["books", "ball"]
        assert [entry.key for entry in session.forget("the books")] == ["book"]
        assert session.forget("unicorns") == () and [habit.what for habit in session.habits] == ["ball"]
        assert session.forget("!!!") == () and session.forget("the") == ()  # no thing named: nothing goes
        session.forget()
        assert session.habits == ()


def test_named_places_and_preferences_are_kept_and_forgotten_by_their_names(kitchen, tmp_path):
    memory = HouseholdMemory(tmp_path / "memory.sqlite3", kitchen)
    memory.name_place("the fruit bowl", "bowl", said="the bowl is our fruit bowl")
    memory.state_preference("coffee", "black, in the blue cup")
    memory.tell(Session(RunConfig(backend="symbolic", keep_records=False), kitchen).understand(
        "bowls go on the table").noted)
    again = HouseholdMemory(tmp_path / "memory.sqlite3", kitchen)
    listing = again.listing()
    assert [(p["name"], p["thing"], p["text"]) for p in listing["places"]] == \
        [("the fruit bowl", "bowl", "bowl is called 'the fruit bowl'")]
    assert [(p["about"], p["preference"]) for p in listing["preferences"]] == [("coffee", "black, in the blue cup")]
    assert [entry.kind for entry in again.forget("The Fruit Bowl")] == ["place"]  # the name alone, not the bowls' habit
    assert [habit.what for habit in again.habits()] == ["bowls"]
    assert [entry.kind for entry in again.forget("coffee")] == ["preference"]
    with pytest.raises(UsageError, match="no 'vase'"):
        again.name_place("the flower pot", "vase")


def test_export_and_import_give_back_the_same_memory(kitchen, tmp_path):
    memory = HouseholdMemory(tmp_path / "memory.sqlite3", kitchen)
    with remembering(tmp_path / "memory.sqlite3", kitchen) as session:
        session.run("we keep the cups on the sofa")
        session.run("washed spoons go in the drawer")
    memory.name_place("the fruit bowl", "bowl")
    memory.state_preference("tea", "green")
    before = memory.listing()
    exported = memory.export(tmp_path / "memory.json")
    memory.forget()
    assert memory.listing()["habits"] == [] == memory.listing()["places"]
    imported = memory.import_from(exported)
    assert imported.counts == {"habit": 2, "place": 1, "preference": 1}
    assert memory.listing() == before
    elsewhere = HouseholdMemory(tmp_path / "other.sqlite3", kitchen)
    elsewhere.import_from(exported)
    assert elsewhere.listing()["habits"] == before["habits"]


def test_an_import_naming_what_the_room_lacks_is_refused_whole(kitchen, tmp_path):
    memory = HouseholdMemory(tmp_path / "memory.sqlite3", kitchen)
    memory.name_place("the fruit bowl", "bowl")
    data = json.loads(memory.export(tmp_path / "memory.json").read_text())
    data["habit"] = [{"key": "cup", "value": {"what": "cups", "nouns": ["cup"], "where": "wardrobe", "relation": "in"}}]
    (tmp_path / "memory.json").write_text(json.dumps(data))
    memory.forget()
    with pytest.raises(UsageError, match="names what scene kitchen does not have"):
        memory.import_from(tmp_path / "memory.json")
    assert memory.listing()["places"] == []


def test_a_session_on_a_memory_that_is_no_database_fails_at_once(kitchen, tmp_path):
    path = tmp_path / "memory.sqlite3"
    path.write_text("a text file\n" * 200)
    with pytest.raises(MemoryUnusable, match="is not a database"):
        remembering(path, kitchen)
    assert path.read_text() == "a text file\n" * 200


def test_a_name_told_in_one_session_is_used_by_the_next_and_forgotten_as_said(kitchen, tmp_path):
    path = tmp_path / "memory.sqlite3"
    with remembering(path, kitchen) as first:
        noted = first.run("the coffee table is our reading table")
        assert noted.to_json()["answer"]["text"] == "noted: 'the reading table' is the coffee table"
        assert noted.report.executed == [] and first.state == kitchen.initial_state
    with remembering(path, kitchen) as second:
        put = second.run("put the blue book on the reading table")
        assert put.understanding.goals.as_strings() == [["(on blue_book coffee_table)"]] and put.report.success
        assert [entry.kind for entry in second.forget("the reading table")] == ["place"]
        assert second.plan("put the blue book on the reading table").understanding.goals.as_strings() == \
            [["(on blue_book table)"]]


def test_a_preference_resolves_which_cup_and_the_account_says_so(kitchen, tmp_path):
    from cogplan.session.presentation import describe_run

    path = tmp_path / "memory.sqlite3"
    with remembering(path, kitchen) as first:
        first.run("my favourite cup is the blue one")
    with remembering(path, kitchen) as second:
        brought = second.run("bring me the cup")
        assert brought.report.success and "(delivered blue_cup)" in {str(atom) for atom in second.state}
        assert "Chosen: the blue cup: your preferred cup." in describe_run(brought)
        assert brought.to_json()["chosen"] == ["the blue cup: your preferred cup"]
        assert [entry.kind for entry in second.forget("my preferred cup")] == ["preference"]
        second.reset()  # nothing mentioned: "the cup" is not the cup just brought
        with pytest.raises(AmbiguousReference, match="Which cup"):
            second.plan("bring me the cup")
    assert HouseholdMemory(path, kitchen).listing()["preferences"] == []


def test_forgetting_a_thing_forgets_its_name_and_the_preference_for_it(kitchen, tmp_path):
    with remembering(tmp_path / "memory.sqlite3", kitchen) as session:
        session.run("call the bowl the fruit bowl")
        session.run("I prefer the blue cup")
        assert [entry.kind for entry in session.forget("blue cup")] == ["preference"]
        assert [entry.kind for entry in session.forget("bowl")] == ["place"]
        assert session.memory.told() == ()


def test_without_memory_names_and_preferences_last_the_session_and_write_no_file(kitchen, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    with Session(RunConfig(backend="symbolic", keep_records=False), kitchen) as session:
        session.run("the coffee table is our reading table")
        session.run("I prefer the blue cup")
        assert session.plan("put the cup on the reading table").understanding.goals.as_strings() == \
            [["(on blue_cup coffee_table)"]]
        assert {type(item).__name__ for item in session.forget("cup")} == {"Preferred"}
        assert {type(item).__name__ for item in session.forget()} == {"NamedPlace"}
        session.reset()
        with pytest.raises(AmbiguousReference):
            session.plan("bring me the cup")
    assert not list(tmp_path.rglob("*.sqlite3*"))
    with Session(RunConfig(backend="symbolic", keep_records=False), kitchen) as later:
        assert later.plan("put the red book on the reading table").understanding.goals.as_strings() == \
            [["(on red_book table)"]]
