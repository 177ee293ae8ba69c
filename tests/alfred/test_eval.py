"""Evaluating descriptions on the symbolic backend: result lines with every field, tasks without goals, ambiguity."""

import json

from alfred.helpers import small_task

from cogplan.alfred.evaluate import EvalOptions, evaluate, make_jobs, summarize
from cogplan.alfred.scenes import scene_tables, scene_text
from cogplan.session.choosing import nearest_chooser
from cogplan.session import plan_command
from cogplan.world import load_scene

FIELDS = {"id", "description", "success", "goals", "plan", "final_state", "error", "task_type", "achieved",
          "achieved_strict", "chosen"}


def test_each_distinct_description_gives_a_scored_line_written_as_it_comes(tmp_path):
    output = tmp_path / "results.jsonl"
    run = evaluate([small_task()], EvalOptions(timeout=20), workers=1, output=output)
    lines = [json.loads(line) for line in output.read_text().splitlines()]
    assert lines == run.results and len(lines) == 1, "a repeated description is run once"
    (result,) = lines
    assert FIELDS <= set(result)
    assert result["success"] and result["error"] is None and result["achieved"] and result["achieved_strict"]
    assert result["plan"][-1] == "(place apple_2 dining_table_1)", "any apple: the one on the counter is nearer"
    assert "(on apple_2 dining_table_1)" in result["final_state"]
    summary = summarize(run)
    assert summary["per_type"]["pick_and_place_simple"] == {
        "descriptions": 1, "achieved": 1, "strict": 1, "lenient_share": 1.0, "strict_share": 1.0}
    assert summary["errors"] == {} and summary["workers"] == 1 and summary["note"] is None


def test_understanding_sees_neither_goal_nor_id():
    (job,) = make_jobs([small_task()])
    assert "goal" not in job["task"] and "id" not in job["task"]
    assert job["descriptions"] == ["Put an apple on the table."]


def test_a_task_without_a_goal_runs_and_is_reported_unscored():
    task = small_task(id="test/opaque-0001", descriptions=["Put the mug in the sink.", "Juggle the fridge."])
    del task["goal"]
    run = evaluate([task], workers=1)
    summary = summarize(run)
    assert [r["id"] for r in run.results] == ["test/opaque-0001"] * 2
    assert all("task_type" not in r and "achieved" not in r for r in run.results)
    assert run.results[0]["success"] and "(in mug_1 sink_basin_1)" in run.results[0]["final_state"]
    assert run.results[1]["error"]["kind"] == "unparseable" and run.results[1]["final_state"] == []
    assert summary["scored"] == 0 and summary["unscored"] == 2 and summary["lenient"] is None
    assert "could not be scored" in summary["note"] and summary["errors"] == {"unparseable": 1}


def test_nearest_picks_the_candidate_with_the_cheaper_plan(tmp_path):
    path = tmp_path / "kitchen.toml"
    path.write_text(scene_text(scene_tables(small_task())))
    scene = load_scene(path)
    chooser = nearest_chooser("pick up the apple", scene, "pyperplan", 20)
    plan = plan_command("pick up the apple", scene, "pyperplan", 20, choose=chooser)
    # apple_1 comes first by name but is in the closed fridge: opening it costs a step more.
    assert [c.chosen for c in chooser.choices] == ["apple_2"]
    assert dict(chooser.choices[0].costs) == {"apple_1": 3.0, "apple_2": 2.0}
    assert [str(a) for a in plan.actions][-1] == "(pick apple_2 counter_top_1)"


def test_nearest_plans_once_for_candidates_in_the_same_situation(tmp_path, monkeypatch):
    task = small_task()
    task["items"][0]["at"] = "counter_top_1"  # both apples on the counter: neither is nearer
    path = tmp_path / "kitchen.toml"
    path.write_text(scene_text(scene_tables(task)))
    chooser = nearest_chooser("pick up the apple", load_scene(path), "pyperplan", 20)
    planned = []
    monkeypatch.setattr(type(chooser), "_cost", lambda self, answers, timeout: planned.append(answers) or 2.0)
    assert chooser("Which apple?", ["apple_2", "apple_1"]) == "apple_1"
    assert planned == [["apple_1"]] and dict(chooser.choices[0].costs) == {"apple_1": 2.0, "apple_2": 2.0}


def test_eval_asks_nobody_and_counts_how_often_nearest_chose():
    task = small_task(descriptions=["Pick up the apple."])
    asked = evaluate([task], EvalOptions(choose="ask"), workers=1).results[0]
    assert asked["error"]["kind"] == "ambiguous_reference" and set(asked["error"]["candidates"]) == {"apple_1", "apple_2"}
    run = evaluate([task], EvalOptions(choose="nearest"), workers=1)
    assert run.results[0]["chosen"][0]["chosen"] == "apple_2" and summarize(run)["nearest_choices"] == 1


def _fail_second_task(monkeypatch, failure) -> dict:
    """Each result by its trial's last characters, when the second of four tasks ends in `failure`."""
    import cogplan.alfred.evaluate as evaluation

    real_run_task = evaluation.run_task

    def fails_on_the_second_task(job, options):
        if job["index"] == 1:
            failure()
        return real_run_task(job, options)

    monkeypatch.setattr(evaluation, "run_task", fails_on_the_second_task)  # the workers are forked from here
    tasks = [small_task(id=f"train/pick_and_place_simple-Apple-None-CounterTop-1/trial_T{n}") for n in range(4)]
    run = evaluate(tasks, EvalOptions(timeout=20), workers=2)
    by_id = {result["id"][-3:]: result for result in run.results}
    assert sorted(by_id) == ["_T0", "_T1", "_T2", "_T3"]
    assert all(by_id[name]["success"] for name in ("_T0", "_T2", "_T3"))
    return by_id


def test_a_worker_that_dies_loses_only_its_own_task(monkeypatch):
    import os

    lost = _fail_second_task(monkeypatch, lambda: os._exit(7))["_T1"]  # as if killed: no exception, no result
    assert lost["error"]["kind"] == "internal" and "exit status 7" in lost["error"]["message"]


def test_what_escapes_a_task_is_named_in_its_error(monkeypatch):
    def escape():
        raise SystemExit("a stray exit")

    lost = _fail_second_task(monkeypatch, escape)["_T1"]
    assert lost["error"]["kind"] == "internal" and "SystemExit: a stray exit" in lost["error"]["message"]
