"""A household's habits: statements read as habits, used by "put it away", "where it goes" and the like, kept by
a shell session, shown by :habits and run --json; and a corpus of habit cases in ALFRED training rooms."""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path

import pytest

from cogplan.alfred.goals import achieved
from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.alfred.tasks import iter_tasks
from cogplan.cli.shell import interact
from cogplan.errors import UnknownObject
from cogplan.language.readers.habits import forget, read_statements
from cogplan.session import RunConfig, Session, run_once, understand
from cogplan.session.choosing import nearest_chooser
from cogplan.world import load_scene
from paths import PROJECT_ROOT

CASES = PROJECT_ROOT / "tests" / "data" / "habits.jsonl"
TRAIN = Path(os.environ.get("COGPLAN_ALFRED_TRAIN", PROJECT_ROOT.parent / "shared" / "alfred" / "train.jsonl.gz"))
TASK_TYPES = ("pick_and_place_simple", "pick_two_obj_and_place", "pick_and_place_with_movable_recep",
              "pick_clean_then_place_in_recep", "pick_heat_then_place_in_recep", "pick_cool_then_place_in_recep",
              "look_at_obj_in_light")


def goals(text, scene, **given):
    return understand(text, scene, **given).goals.as_strings()


# --- statements ----------------------------------------------------------------------------------


@pytest.mark.parametrize("statement, what, where, relation, condition", [
    ("we keep the cups in the drawer", "cups", "drawer", "in", ""),
    ("Books go on the bookshelf.", "books", "bookshelf", "on", ""),
    ("the ball lives on the sofa", "ball", "sofa", "on", ""),
    ("In our kitchen, washed spoons go in the drawer", "spoons", "drawer", "in", "washed"),
    ("we usually put cups in the microwave after heating them", "cups", "microwave", "in", "heated"),
    ("the place for books is on the coffee table", "books", "coffee_table", "on", ""),
    ("fruit belongs in the fridge", "fruit", "fridge", "in", ""),
])
def test_a_statement_becomes_a_habit(kitchen, statement, what, where, relation, condition):
    said = read_statements(statement, kitchen, kitchen.initial_state)
    assert said.rest == ""
    (habit,) = said.stated
    assert (habit.what, habit.where, habit.relation, habit.condition) == (what, where, relation, condition)


def test_fruit_is_a_class_the_room_can_tell(kitchen):
    (habit,) = read_statements("fruit lives in the bowl", kitchen, kitchen.initial_state).stated
    assert habit.nouns == ("apple",) and habit.where == "bowl"
    assert goals("fruit lives in the bowl. Put the apple where it belongs.", kitchen) == [["(in apple bowl)"]]


@pytest.mark.parametrize("statement", ["we keep the unicorns in the drawer", "we keep the cups in the wardrobe",
                                       "the cup lives on the moon"])
def test_a_habit_naming_nothing_here_is_unknown_object(kitchen, statement):
    with pytest.raises(UnknownObject) as raised:
        understand(statement, kitchen)
    assert raised.value.kind == "unknown_object" and "here" in raised.value.message


@pytest.mark.parametrize("text", ["put the red cup in the sink", "slice the apple so it can go in the fridge",
                                  "take the cup and put it back", "go to the table"])
def test_instructions_are_not_statements(kitchen, text):
    assert read_statements(text, kitchen, kitchen.initial_state).stated == ()


# --- using them ------------------------------------------------------------------------------------


@pytest.mark.parametrize("command, expected", [
    ("We keep the cups in the drawer. Put the red cup away.", [["(in red_cup drawer)"]]),
    ("In our kitchen, washed spoons go in the drawer; rinse the spoon and put it where it goes.",
     [["(clean spoon)"], ["(in spoon drawer)"]]),
    ("After heating the blue cup, make sure it is placed where we usually keep cups. Cups go in the drawer.",
     [["(hot blue_cup)"], ["(in blue_cup drawer)"]]),
    ("The ball lives on the sofa. Put the ball in its usual spot.", [["(on ball sofa)"]]),
    ("books go on the coffee table; put the red book where we keep books", [["(on red_book coffee_table)"]]),
    ("Once the apple is chilled, leave it where we usually keep fruit; fruit lives in the bowl on the counter.",
     [["(cold apple)"], ["(in apple bowl)"]]),
])
def test_a_statement_with_an_instruction_after_it_is_a_command(kitchen, command, expected):
    understanding = understand(command, kitchen)
    assert understanding.goals.as_strings() == expected and understanding.answer is None
    assert understanding.noted and understanding.habits == understanding.noted


def test_the_command_wins_over_the_habit(kitchen):
    assert goals("We keep the cups in the drawer. Put the red cup on the table.", kitchen) == [["(on red_cup table)"]]
    assert goals("Cups go in the drawer. Put the red cup away in the sink.", kitchen) == [["(in red_cup sink)"]]
    assert goals("The ball lives on the sofa. Put the ball back on the table.", kitchen) == [["(on ball table)"]]


def test_a_later_statement_replaces_an_earlier_one(kitchen):
    understanding = understand("cups go in the drawer. cups go on the table. put the red cup away.", kitchen)
    assert [h.where for h in understanding.habits] == ["table"]
    assert understanding.goals.as_strings() == [["(on red_cup table)"]]


def test_without_a_habit_put_it_back_and_away_keep_their_meaning(kitchen):
    assert goals("pick up the red cup and put it back", kitchen) == [["(holding red_cup)"], ["(on red_cup counter)"]]
    with_habit = understand("books go on the sofa. pick up the red cup and put it back", kitchen)
    assert with_habit.goals.as_strings() == [["(holding red_cup)"], ["(on red_cup counter)"]]  # no habit for cups


def test_where_we_keep_a_thing_without_a_habit_says_how_to_tell_one(kitchen):
    with pytest.raises(UnknownObject) as raised:
        understand("put the red cup where we keep cups", kitchen)
    assert "no habit says where to keep cups" in raised.value.message


def test_forget_drops_the_habits_about_a_thing_or_all(kitchen):
    habits = understand("cups go in the drawer. books go on the sofa.", kitchen).habits
    assert [h.what for h in forget(habits, "the cups")] == ["books"]
    assert [h.what for h in forget(habits, "cup")] == ["books"]
    assert forget(habits) == ()


# --- in a session, in the shell and on the command line ------------------------------------------------------


@pytest.fixture
def session(kitchen):
    """A shell session on the kitchen, on the symbolic backend."""
    session = Session(RunConfig(backend="symbolic"), kitchen)
    yield session
    session.close()


def test_a_session_remembers_habits_and_a_statement_does_nothing(session):
    found = session.state
    noted = session.run("the ball lives on the sofa")
    payload = noted.to_json()
    assert noted.report.success and noted.report.executed == [] and session.state == found and payload["plan"] == []
    assert payload["answer"]["text"] == "noted: ball goes on sofa"
    assert payload["habits"] == [{"what": "ball", "where": "sofa", "relation": "on", "condition": "",
                                  "nouns": ["ball"], "said": "the ball lives on the sofa", "text": "ball goes on sofa"}]
    assert session.run("put the ball on the table").report.success
    back = session.run("put the ball back where it lives")
    assert back.report.success and "(on ball sofa)" in {str(a) for a in session.state}
    assert [h["where"] for h in back.to_json()["habits"]] == ["sofa"]
    session.run("cups go in the drawer")
    assert session.run("put the red cup in the sink").report.success
    assert session.run("put it back").understanding.goals.as_strings() == [["(in red_cup drawer)"]]


def test_habits_and_forget_in_the_shell(session, capsys):
    told = ["we keep the cups on the sofa", "books go on the coffee table", ":habits", ":forget cups", ":habits"]
    interact(session, sys.stdout, lines=told)
    assert capsys.readouterr().out.splitlines() == [
        "noted: cups go on sofa", "noted: books go on coffee_table", "cups go on sofa", "books go on coffee_table",
        "forgotten; books go on coffee_table", "books go on coffee_table"]
    interact(session, sys.stdout, json_mode=True, lines=["put the blue cup away", ":forget", ":habits"])
    replies = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert replies[0]["goals"] == [["(in blue_cup drawer)"]]  # the cups' habit is forgotten: put away as ever
    assert [h["what"] for h in replies[0]["habits"]] == ["books"]
    assert replies[1] == {"meta": ":forget", "habits": []} and replies[2] == {"meta": ":habits", "habits": []}


def test_run_json_gives_the_habits_in_force(kitchen, capfd, tmp_path, monkeypatch):
    from cogplan.cli import main

    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path))
    status = main(["run", "We keep the cups in the drawer. Put the red cup away.", "--backend", "symbolic", "--json"])
    result = json.loads(capfd.readouterr().out)
    assert status == 0 and result["success"] and "(in red_cup drawer)" in result["final_state"]
    assert [(h["what"], h["where"], h["relation"]) for h in result["habits"]] == [("cups", "drawer", "in")]
    status = main(["run", "the ball lives on the sofa", "--backend", "symbolic", "--json"])
    result = json.loads(capfd.readouterr().out)
    assert status == 0 and result["plan"] == [] and result["answer"]["text"] == "noted: ball goes on sofa"
    assert result["habits"][0]["where"] == "sofa"


def test_a_served_session_keeps_habits_for_the_remote_shell(tmp_path):
    import subprocess

    from paths import COGPLAN
    from serving import launched

    with launched(tmp_path, "--backend", "symbolic") as served:
        lines = ["cups go on the sofa", ":habits", "put the blue cup away", ":forget cups", ":habits"]
        shell = subprocess.run([str(COGPLAN), "shell", "--json", "--server", served.url], input="\n".join(lines) + "\n",
                               capture_output=True, text=True, timeout=120)
    replies = [json.loads(line) for line in shell.stdout.splitlines()]
    assert shell.returncode == 0 and replies[0]["answer"]["text"] == "noted: cups go on sofa"
    assert [(h["what"], h["where"]) for h in replies[1]["habits"]] == [("cups", "sofa")]
    assert replies[2]["goals"] == [["(on blue_cup sofa)"]] and replies[2]["success"]
    assert replies[3] == {"meta": ":forget", "habits": []} and replies[4] == {"meta": ":habits", "habits": []}


# --- the corpus: habit cases in ALFRED training rooms --------------------------------------------------------


def _cases() -> list[dict]:
    return [json.loads(line) for line in CASES.read_text().splitlines() if line.strip()]


def _tasks(ids: set[str]) -> dict[str, dict]:
    assert TRAIN.is_file(), f"the ALFRED training split is not at {TRAIN}: set COGPLAN_ALFRED_TRAIN"
    return {task["id"]: task for task in iter_tasks(TRAIN) if task["id"] in ids}


def run_case(case: dict, task: dict, folder: Path) -> bool:
    """Whether the case's lines, said in the task's room on the symbolic backend, reach the task's goal.

    A question of which one is answered as `cogplan alfred eval` answers it, by the cheapest plan of
    everything said; lines after the first are said in one shell session."""
    path = folder / f"case{abs(hash(case['id'] + case['lines'][0])) % 10**8}.toml"
    path.write_text(scene_text(scene_tables(task, load_catalog(), name=path.stem)))
    scene = load_scene(path)
    chooser = nearest_chooser(" ".join(case["lines"]), scene, "auto", 20.0)
    if len(case["lines"]) == 1:
        outcome = run_once(case["lines"][0], RunConfig(backend="symbolic", timeout=20.0, keep_records=False), scene,
                           choose=chooser)
        final = outcome.report.final_state
    else:
        session = Session(RunConfig(backend="symbolic", timeout=20.0, keep_records=False), scene, choose=chooser)
        try:
            for line in case["lines"]:
                session.run(line)
            final = session.state
        finally:
            session.close()
    return final is not None and achieved(task, final.sorted_strings())


def test_the_corpus_has_ten_cases_a_task_type_half_of_them_in_a_session():
    cases = _cases()
    for task_type in TASK_TYPES:
        of_type = [case for case in cases if case["task_type"] == task_type]
        assert len(of_type) >= 10, task_type
        assert sum(len(case["lines"]) > 1 for case in of_type) * 2 >= len(of_type), task_type
        assert sum(len(case["lines"]) == 1 for case in of_type) * 2 >= len(of_type), task_type


@pytest.mark.slow
def test_nine_in_ten_habit_cases_reach_their_goal():
    cases = _cases()
    tasks = _tasks({case["id"] for case in cases})
    missed = []
    with tempfile.TemporaryDirectory(prefix="cogplan-habits-") as folder:
        for case in cases:
            try:
                if not run_case(case, tasks[case["id"]], Path(folder)):
                    missed.append(case["lines"])
            except Exception as error:  # a case refused counts as missed, with why
                missed.append([*case["lines"], f"{type(error).__name__}: {error}"])
    share = 1 - len(missed) / len(cases)
    assert share >= 0.9, f"{share:.2%} reached their goal; missed:\n" + "\n".join(map(str, missed))


# --- a second corpus: habit-and-request commands in five other styles, in other training rooms --------------

STYLES = PROJECT_ROOT / "tests" / "data" / "habit_styles.jsonl"


def _style_cases() -> list[dict]:
    return [json.loads(line) for line in STYLES.read_text().splitlines() if line.strip()]


def test_the_styles_corpus_has_150_cases_in_five_styles_and_thirty_rooms():
    cases = _style_cases()
    assert len(cases) >= 150 and len({case["style"] for case in cases}) >= 5
    assert len({case["id"] for case in cases}) >= 30 and not {case["id"] for case in cases} & {c["id"] for c in _cases()}


@pytest.mark.slow
def test_nine_in_ten_habit_cases_of_other_styles_reach_their_goal():
    cases = _style_cases()
    tasks = _tasks({case["id"] for case in cases})
    missed = []
    with tempfile.TemporaryDirectory(prefix="cogplan-habit-styles-") as folder:
        for case in cases:
            try:
                if not run_case(case, tasks[case["id"]], Path(folder)):
                    missed.append((case["style"], case["lines"]))
            except Exception as error:  # a case refused counts as missed, with why
                missed.append((case["style"], [*case["lines"], f"{type(error).__name__}: {error}"]))
    share = 1 - len(missed) / len(cases)
    assert share >= 0.9, f"{share:.2%} reached their goal; missed:\n" + "\n".join(map(str, missed))
