"""The goal table agrees with ../shared/alfred/score.py, on made-up final states and on a results file eval wrote."""

import ast
import json
import re
import subprocess
import sys

import pytest

from alfred.helpers import SCORE, TRAIN, small_task, write_tasks

from cogplan.alfred.evaluate import EvalRun, score_result, summarize
from cogplan.alfred.goals import TASK_TYPES, achieved, achieved_strict
from cogplan.alfred.tasks import read_tasks

ROW = re.compile(r"^\s+(\w+)\s+(\d+)/(\d+)\s+([\d.]+)%\s+strict\s+([\d.]+)%$")


def score_py(tasks_file, results_file) -> tuple[dict, dict]:
    """score.py's rows (task type -> achieved, total, strict %) and its misses by kind."""
    done = subprocess.run([sys.executable, str(SCORE), str(tasks_file), str(results_file)],
                          capture_output=True, text=True, timeout=60, check=True)
    rows, misses = {}, None
    for line in done.stdout.splitlines():
        if match := ROW.match(line):
            rows[match[1]] = (int(match[2]), int(match[3]), float(match[5]))
        elif "misses by kind:" in line:
            misses = ast.literal_eval(line.split("misses by kind:")[1].split("|")[0].strip())
    return rows, misses


def ours(summary) -> dict:
    return {tt: (r["achieved"], r["descriptions"], round(100 * r["strict"] / r["descriptions"], 1))
            for tt, r in summary["per_type"].items()}


def one_task_per_type() -> list[dict]:
    found = {}
    for task in read_tasks(TRAIN, limit=400):
        key = (task["goal"]["task_type"], task["goal"]["sliced"])
        found.setdefault(key, task)
    assert {tt for tt, _ in found} == set(TASK_TYPES)
    return list(found.values())


def made_up_state(task, complete=True, leave_open=False) -> list[str]:
    """A final state meeting the task's goal, or missing its last atom; optionally a door left open."""
    goal = task["goal"]
    kinds = {}
    for x in task["items"] + task["receptacles"]:
        kinds.setdefault(x["type"], []).append(x["name"])
    objects = kinds[goal["object"]]
    first = objects[0]
    where = kinds.get(goal["receptacle"], [""])[0]
    prop = {"pick_clean_then_place_in_recep": "clean", "pick_heat_then_place_in_recep": "hot",
            "pick_cool_then_place_in_recep": "cold"}.get(goal["task_type"])
    atoms = {
        "pick_and_place_simple": [f"(on {first} {where})"],
        "pick_two_obj_and_place": [f"(in {o} {where})" for o in objects[:2]],
        "pick_and_place_with_movable_recep": [f"(on {kinds.get(goal['movable'], [''])[0]} {where})",
                                              f"(in {first} {kinds.get(goal['movable'], [''])[0]})"],
        "look_at_obj_in_light": [f"(switched-on {kinds.get(goal['toggle'], [''])[0]})", f"(holding {first})"],
    }.get(goal["task_type"], [f"(in {first} {where})", f"({prop} {first})"])
    if goal["sliced"]:
        atoms[:0] = [f"(sliced {o})" for o in objects[:2]]
    atoms = ["(hand-empty)", *atoms] if complete else ["(hand-empty)", *atoms[:-1]]
    openable = [r["name"] for r in task["receptacles"] if r.get("openable")]
    if leave_open and openable:
        atoms.append(f"(open {openable[0]})")
    return atoms


def test_made_up_final_states_are_judged_as_score_py_judges_them(tmp_path):
    tasks = one_task_per_type()
    results = []
    for task in tasks:
        for number, (complete, leave_open) in enumerate([(True, False), (True, True), (False, False), (False, True)]):
            state = made_up_state(task, complete, leave_open)
            assert achieved(task, state) == complete
            assert achieved_strict(task, state) == (complete and not any(a.startswith("(open ") for a in state))
            results.append(score_result(task, {"description": f"case {number}", "final_state": state,
                                               "error": None if complete else {"kind": "unsolvable", "message": ""},
                                               "success": complete}))
    results.append(score_result(tasks[0], {"description": "nothing ran", "final_state": [], "error": None}))
    tasks_file = write_tasks(tmp_path / "tasks.jsonl", tasks)
    results_file = tmp_path / "results.jsonl"
    results_file.write_text("".join(json.dumps(r) + "\n" for r in results))
    summary = summarize(EvalRun(results, 0.0, 1, len(tasks)))
    rows, misses = score_py(tasks_file, results_file)
    assert rows == ours(summary) and misses == summary["misses"]


def test_verdicts_agree_with_score_py_on_a_results_file_eval_wrote(cogplan, tmp_path):
    tasks = [small_task(descriptions=["Put an apple on the table.", "Open the fridge and put the mug in it."]),
             *read_tasks(TRAIN, limit=1)]
    tasks_file = write_tasks(tmp_path / "tasks.jsonl", tasks)
    results_file = tmp_path / "results.jsonl"
    status, summary, _ = cogplan("alfred", "eval", tasks_file, "--workers", "2", "--output", str(results_file), "--json",
                                 timeout=300)
    assert status == 0 and summary["workers"] == 2 and summary["tasks"] == 2
    lines = [json.loads(line) for line in results_file.read_text().splitlines()]
    assert len(lines) == summary["descriptions"] == sum(len(set(t["descriptions"])) for t in tasks)
    assert all({"id", "description", "success", "goals", "plan", "final_state", "error", "task_type"} <= set(r)
               for r in lines)
    rows, misses = score_py(tasks_file, results_file)
    assert rows == ours(summary) and misses == summary["misses"]
    assert summary["per_type"]["pick_and_place_simple"]["strict"] == 1, "the mug left in the open fridge is not strict"
