"""The CLI through the installed console script: JSON contract, exit statuses, errors without tracebacks."""

import json
import shutil

import pytest

from paths import BENCHMARKS, PROJECT_ROOT

SEED = "Pick up the red cup and place it on the table"


def test_help_lists_every_command(cogplan):
    status, out, _ = cogplan("--help")
    assert status == 0
    for verb in ("plan", "run", "tree", "solve", "scene", "parse", "eval-language", "bench"):
        assert verb in out


def test_run_seed_command_symbolic_json(cogplan):
    status, out, _ = cogplan("run", SEED, "--backend", "symbolic", "--json")
    assert status == 0
    assert set(out) >= {"command", "goals", "plan", "success", "final_state", "replans", "error"}
    assert out["success"] is True and out["error"] is None
    assert out["goals"] == [["(holding red_cup)"], ["(on red_cup table)"]]
    assert out["plan"] == ["(navigate kitchen counter)", "(pick red_cup counter)", "(navigate counter table)", "(place red_cup table)"]
    assert out["tidied"] == [] and out["notes"] == []
    assert "(on red_cup table)" in out["final_state"] and out["final_state"] == sorted(out["final_state"])


def test_failures_within_retries_succeed_without_replanning(cogplan):
    status, out, _ = cogplan("run", SEED, "--backend", "symbolic", "--fail", "pick=2", "--json")
    assert status == 0 and out["success"] and out["replans"] == 0


def test_failures_past_retries_recover_by_replanning(cogplan):
    status, out, _ = cogplan("run", SEED, "--backend", "symbolic", "--fail", "pick=3", "--json")
    assert status == 0 and out["success"] and out["replans"] >= 1
    assert "(on red_cup table)" in out["final_state"]


def test_failures_past_every_replan_exit_non_zero(cogplan):
    status, out, err = cogplan("run", SEED, "--backend", "symbolic", "--fail", "pick=50", "--json")
    assert status != 0 and out["error"]["kind"] == "execution_failed"
    assert "(on red_cup counter)" in out["final_state"]
    assert "failed" in err


@pytest.mark.parametrize("command, kind", [
    ("pick up the purple elephant", "unknown_object"),
    ("go to the garage", "unknown_object"),
    ("asdf qwerty", "unparseable"),
    ("pick up the cup", "ambiguous_reference"),
    ("", "unparseable"),  # not a habit noted, nor a question answered
    ("  \t ", "unparseable"),
])
def test_bad_commands_get_their_error_kind(cogplan, command, kind):
    status, out, err = cogplan("run", command, "--backend", "symbolic", "--json")
    assert status != 0
    assert out["error"]["kind"] == kind and out["success"] is False
    assert err.strip(), "the error is also written to stderr in plain words"
    if kind == "ambiguous_reference":
        assert set(out["error"]["candidates"]) == {"red_cup", "blue_cup"}


def test_every_run_is_recorded_even_when_it_fails(cogplan):
    cogplan("run", "pick up the purple elephant", "--backend", "symbolic")
    cogplan("run", SEED, "--backend", "symbolic", "--quiet")
    records = sorted(p.read_text() for p in cogplan.runs.glob("*.json"))
    assert len(records) == 2
    assert any("purple elephant" in r and "unknown_object" in r for r in records)


def test_run_text_shows_the_tree_and_an_account(cogplan):
    status, out, _ = cogplan("run", SEED, "--backend", "symbolic")
    assert status == 0
    assert "[✓]" in out and "Done:" in out and "Carried out: (navigate kitchen counter), (pick red_cup counter)" in out


def test_plan_shows_goal_plan_and_tree_and_writes_pddl(cogplan, tmp_path):
    status, out, _ = cogplan("plan", SEED, "--pddl", str(tmp_path / "pddl"))
    assert status == 0
    assert "stage 2: (on red_cup table)" in out and "2. (pick red_cup counter)" in out and "retry ×3" in out
    status, solved, _ = cogplan("solve", str(tmp_path / "pddl" / "domain.pddl"), str(tmp_path / "pddl" / "problem.pddl"), "--json")
    assert status == 0 and solved["plan"] == ["(navigate kitchen counter)", "(pick red_cup counter)"]


def test_plan_says_what_it_leaves_as_found(cogplan):
    status, out, _ = cogplan("plan", "put the apple on the table", "--json")
    assert status == 0 and out["tidy"] == ["(not (open fridge))"]
    assert out["plan"][-1] == "(close fridge)"
    status, out, _ = cogplan("run", "put the apple on the table", "--backend", "symbolic", "--json")
    assert status == 0 and out["tidied"] == ["(not (open fridge))"] and "(open fridge)" not in out["final_state"]


def test_plan_gives_its_partial_order(cogplan):
    """One robot: every step needs the one before it (it stands where the last one left it), stages in turn."""
    status, out, _ = cogplan("plan", SEED, "--json")
    assert status == 0 and out["order"] == [[0, 1], [1, 2], [2, 3]]
    status, text, _ = cogplan("plan", SEED)
    assert status == 0 and "Order: each step needs the one before it." in text
    status, out, _ = cogplan("plan", "take the blue sky off the table", "--json")
    assert status != 0 and out["order"] == [] and out["plan"] == []


def test_solve_benchmark_with_fast_downward(cogplan):
    status, out, _ = cogplan("solve", str(BENCHMARKS / "logistics/domain.pddl"), str(BENCHMARKS / "logistics/p05.pddl"),
                             "--planner", "fast-downward", "--json")
    assert status == 0 and out["validation"] == "VALID" and out["length"] == 8


def test_solve_timeout_is_an_error_kind_not_a_hang(cogplan):
    status, out, _ = cogplan("solve", str(BENCHMARKS / "depot/domain.pddl"), str(BENCHMARKS / "depot/p06.pddl"),
                             "--planner", "pyperplan", "--timeout", "2", "--json", timeout=30)
    assert status != 0 and out["error"]["kind"] == "timeout"


def test_solve_missing_file_and_unknown_planner_are_usage_errors(cogplan):
    status, out, err = cogplan("solve", "nope.pddl", "nope.pddl", "--json")
    assert status == 2 and out["error"]["kind"] == "usage" and "does not exist" in err
    status, out, _ = cogplan("solve", str(BENCHMARKS / "blocks/domain.pddl"), str(BENCHMARKS / "blocks/p01.pddl"),
                             "--planner", "nosuch", "--json")
    assert status == 2 and "fast-downward" in out["error"]["candidates"]


def test_bad_arguments_are_usage_errors(cogplan):
    status, out, err = cogplan("run", SEED, "--backend", "gazebo", "--json")
    assert status == 2 and out["error"]["kind"] == "usage"
    status, _, err = cogplan("frobnicate")
    assert status == 2 and "invalid choice" in err


def test_tree_formats(cogplan, tmp_path):
    status, out, _ = cogplan("tree", "pick up the ball", "--format", "ascii")
    assert status == 0 and "(pick ball sofa)" in out
    status, _, _ = cogplan("tree", "pick up the ball", "--format", "dot", "-o", str(tmp_path / "t.dot"))
    assert status == 0 and (tmp_path / "t.dot").read_text().startswith("digraph")
    status, _, err = cogplan("tree", "pick up the ball", "--format", "svg", "-o", str(tmp_path / "t.svg"))
    if shutil.which("dot"):
        assert status == 0 and b"<svg" in (tmp_path / "t.svg").read_bytes()
    else:
        assert status != 0 and "Graphviz" in err


def test_scene_json_lists_objects_and_facts(cogplan):
    status, out, _ = cogplan("scene", "--json")
    assert status == 0 and out["objects"]["red_cup"]["type"] == "vessel" and out["objects"]["apple"]["type"] == "item"
    assert "(on red_cup counter)" in out["facts"]
    status, _, err = cogplan("scene", "--scene", "garage")
    assert status == 2 and "kitchen" in err


def test_ambiguity_is_asked_about_at_a_terminal(tmp_path):
    """With stdin a TTY and no --json, "the cup" becomes a question, and the answer is used."""
    import os
    import pty
    import subprocess

    from paths import COGPLAN

    leader, follower = pty.openpty()
    os.write(leader, b"2\n")
    done = subprocess.run([str(COGPLAN), "run", "pick up the cup", "--backend", "symbolic", "--quiet"],
                          stdin=follower, capture_output=True, text=True, timeout=120,
                          env={**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path)})
    os.close(leader)
    os.close(follower)
    assert done.returncode == 0, done.stderr
    assert "Which cup" in done.stderr and "1) " in done.stderr and "2) " in done.stderr
    chosen = "blue_cup" if "2) blue_cup" in done.stderr else "red_cup"
    assert f"(holding {chosen})" in done.stdout


@pytest.mark.parametrize("option, value", [("--timeout", "-1"), ("--timeout", "soon"), ("--retries", "0"), ("--max-replans", "-2")])
def test_bad_numbers_are_usage_errors_and_the_run_is_still_recorded(cogplan, option, value):
    status, out, err = cogplan("run", "pick up the ball", "--backend", "symbolic", option, value, "--json")
    assert status == 2 and out["error"]["kind"] == "usage" and option in err
    records = [p.read_text() for p in cogplan.runs.glob("*.json")]
    assert len(records) == 1 and "pick up the ball" in records[0]


def test_parse_explains_grounding_and_goals(cogplan):
    status, out, _ = cogplan("parse", "put the red mug on the kitchen table", "--json")
    assert status == 0 and out["goals"] == [["(on red_cup table)"]]
    text = json.dumps(out)
    assert "red_cup" in text and "mug" in text


def test_eval_language_reports_accuracy_per_construct(cogplan):
    status, out, _ = cogplan("eval-language", str(PROJECT_ROOT / "tests" / "data" / "commands.jsonl"), "--json")
    assert status == 0
    report = out[0]
    assert report["total"] >= 150 and report["accuracy"] >= 0.95
    assert {"pronoun", "plural", "relation", "politeness"} <= set(report["constructs"])


def test_bench_language_reports_medians_and_the_machine(cogplan):
    status, out, _ = cogplan("bench", "language", "--repeats", "1", "--json")
    assert status == 0
    assert out["machine"]["cores"] >= 1 and out["language"]["median_ms"] > 0


def test_a_reader_leaving_early_gets_no_traceback():
    """`cogplan scene | head -1`: the pipe closes before cogplan is done writing."""
    import subprocess

    from paths import COGPLAN

    done = subprocess.Popen([str(COGPLAN), "scene"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    done.stdout.read(10)
    done.stdout.close()
    err = done.stderr.read().decode()
    done.wait(timeout=60)
    assert "Traceback" not in err and "BrokenPipeError" not in err
    assert done.returncode in (0, 141)


def test_a_run_whose_tidying_cannot_be_done_succeeds_and_says_what_was_left(cogplan):
    command = "put the apple on the table"
    status, out, _ = cogplan("run", command, "--backend", "symbolic", "--fail", "close=100", "--json")
    assert status == 0 and out["success"] and out["error"] is None
    assert "(on apple table)" in out["final_state"] and "(open fridge)" in out["final_state"]
    [left] = out["tidy_left"]
    assert left["goals"] == ["(not (open fridge))"] and "failed after" in left["why"]
    assert any("tidying was given up" in text for text in out["incidents"])
    status, text, _ = cogplan("run", command, "--backend", "symbolic", "--fail", "close=100")
    assert status == 0 and "Done: 'put the apple on the table'" in text
    assert "Tidying left undone: (not (open fridge)), because tidy up failed after" in text
