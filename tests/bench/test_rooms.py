"""`cogplan bench faults` in other rooms: an ALFRED task's room with its own descriptions, a generated home with
the every-skill commands that still plan there, and the usage errors of the room options."""

from __future__ import annotations

import pytest

from alfred.helpers import small_task, write_tasks
from cogplan.bench.faults import BENCH_COMMANDS, SEED_COMMAND
from cogplan.bench.rooms import bench_room
from cogplan.cli import main
from cogplan.errors import EXIT_STATUS, UsageError

TASK = small_task(descriptions=["Put an apple on the table.", "Put an apple on the table.",
                                "Put the guitar on the table.", "Put the mug on the counter."])


@pytest.fixture
def tasks_file(tmp_path):
    return write_tasks(tmp_path / "tasks.jsonl", [TASK, small_task(id="train/none-Apple/trial_T2",
                                                                   descriptions=["Put the guitar on the table."])])


def test_an_alfred_room_runs_its_own_tasks_distinct_descriptions_that_plan_there(tasks_file):
    room = bench_room(alfred_task=TASK["id"], tasks_file=tasks_file)
    assert room.kind == "alfred"
    assert room.commands == ("Put an apple on the table.", "Put the mug on the counter.")
    assert list(room.left_out) == ["Put the guitar on the table."]
    assert set(room.scene.objects) >= {"apple_1", "fridge_1", "dining_table_1"}  # the task's own room
    assert room.tables["name"] == room.scene.name
    by_slug = bench_room(alfred_task=TASK["id"].replace("/", "__"), tasks_file=tasks_file)
    assert by_slug.commands == room.commands


def test_a_generated_home_runs_the_every_skill_commands_that_still_plan_there():
    big = bench_room(generate=60, seed=1)
    assert big.kind == "generated" and big.scene.name == "generated-60-seed1"
    assert big.commands == BENCH_COMMANDS
    small = bench_room(generate=7)  # the kitchen's core only: no apple, no fridge, no lamp
    assert SEED_COMMAND in small.commands
    assert "take the apple out of the fridge and put it on the counter" not in small.commands
    assert set(small.commands) | set(small.left_out) == set(BENCH_COMMANDS)
    assert small.to_json()["commands"] == list(small.commands)


def test_no_room_option_is_the_every_skill_list_on_the_kitchen():
    room = bench_room()
    assert (room.kind, room.scene.name, room.commands) == ("kitchen", "kitchen", BENCH_COMMANDS)


def test_a_room_where_no_command_applies_is_a_usage_error(tasks_file):
    with pytest.raises(UsageError, match="none of ALFRED task train/none-Apple/trial_T2's descriptions applies"):
        bench_room(alfred_task="train/none-Apple/trial_T2", tasks_file=tasks_file)


@pytest.mark.parametrize("argv, said", [
    (["--scene", "kitchen", "--generate", "60"], "not allowed with argument"),
    (["--generate", "60", "--alfred-task", "x"], "not allowed with argument"),
    (["--tasks", "t.jsonl"], "--tasks is only for --alfred-task"),
    (["--generate", "0"], "--generate"),
    (["--generate", "3"], "at least 7 objects"),
    (["--alfred-task", "train/no-such-task"], "no ALFRED task 'train/no-such-task'"),
    (["--alfred-task", "train/none-Apple/trial_T2"], "none of ALFRED task"),
])
def test_room_options_that_do_not_apply_are_refused(argv, said, tasks_file, capsys):
    if "--alfred-task" in argv and "--generate" not in argv:
        argv = [*argv, "--tasks", tasks_file]
    assert main(["bench", "faults", *argv, "--episodes", "1"]) == EXIT_STATUS["usage"]
    err = capsys.readouterr().err
    assert said in err and "Traceback" not in err


def test_the_summary_names_the_room_and_its_commands(tasks_file, cogplan):
    status, summary, _ = cogplan("bench", "faults", "--alfred-task", TASK["id"], "--tasks", tasks_file,
                                 "--episodes", "2", "--workers", "1", "--json", timeout=300)
    assert status == 0, summary
    assert summary["scene"] == TASK["id"].replace("/", "__")
    assert summary["room"]["kind"] == "alfred" and summary["room"]["source"].startswith(TASK["id"])
    assert summary["commands"] == ["Put an apple on the table.", "Put the mug on the counter."]
    assert [e["command"] for e in summary["episodes_detail"]] == summary["commands"]
    assert summary["succeeded"] == 2  # no faults asked: both run through on the physics
