"""A run stopped part-way (Ctrl-C, a cancel) or failed still tells every step carried out and what became of it."""

import io
import json

import pytest

from cogplan.events import EventKind

from cogplan.cli.shell import interact
from cogplan.session import RunConfig, RunInterrupted, Session, run_once
from cogplan.world import parse_atom

COMMAND = "put the red cup on the table"  # one stage: (navigate …), (pick …), (navigate …), (place …)


def _interrupt_after_steps(count: int):
    """An on_event that raises KeyboardInterrupt once `count` steps have ended, as Ctrl-C (or a cancel) does."""
    ended = []

    def on_event(event) -> None:
        if event.kind == EventKind.STEP:
            ended.append(event.message)
            if len(ended) == count:
                raise KeyboardInterrupt

    return on_event


def _assert_stopped_after_two_steps(steps, plans):
    assert [(s["action"], s["status"]) for s in steps[:2]] == [
        ("(navigate kitchen counter)", "succeeded"), ("(pick red_cup counter)", "succeeded")]
    assert steps[2:] == [] or [(s["action"], s["status"]) for s in steps[2:]] == [("(navigate counter table)", "cancelled")]
    assert plans and plans[0][:2] == ["(navigate kitchen counter)", "(pick red_cup counter)"]


def test_ctrl_c_in_run_keeps_the_steps_done_and_the_one_stopped(kitchen):
    with pytest.raises(KeyboardInterrupt) as stopped:  # the run still stops, as Ctrl-C stops it
        run_once(COMMAND, RunConfig(backend="symbolic", planner="pyperplan", retries=3, max_replans=2), kitchen,
                 on_event=_interrupt_after_steps(2))
    assert isinstance(stopped.value, RunInterrupted)
    outcome = stopped.value.result
    report = outcome.report
    assert report.error.kind == "interrupted" and not report.success
    assert report.executed == ["(navigate kitchen counter)", "(pick red_cup counter)"]
    assert report.final_state.holds(parse_atom("(holding red_cup)"))  # what was done stays done
    payload = outcome.to_json()
    _assert_stopped_after_two_steps(payload["steps"], payload["plans"])
    assert payload["plan"] == report.executed  # `plan` still means the steps that succeeded
    account = outcome.account()
    assert "Carried out: (navigate kitchen counter), (pick red_cup counter)." in account
    assert "1. (navigate kitchen counter): done" in account and "2. (pick red_cup counter): done" in account
    assert "(place red_cup table)" in account.split("Planned and not begun:")[1]  # what was left
    assert "Reason: interrupted" in account and "No step succeeded" not in account


def test_a_run_out_of_replans_lists_what_was_done_and_what_failed(cogplan):
    args = ["run", COMMAND, "--backend", "symbolic", "--fail", "pick=100", "--max-replans", "1"]
    status, result, _ = cogplan(*args, "--json")
    assert status == 10 and result["error"]["kind"] == "execution_failed"
    assert result["plan"] == ["(navigate kitchen counter)"]
    assert [(s["action"], s["status"], s["plan"]) for s in result["steps"]] == [
        ("(navigate kitchen counter)", "succeeded", 0), ("(pick red_cup counter)", "failed", 0),
        ("(pick red_cup counter)", "failed", 1)]
    assert len(result["plans"]) == 2
    record = json.loads(next(cogplan.runs.glob("*.json")).read_text())
    assert record["steps"] == result["steps"] and record["plans"] == result["plans"]
    status, account, _ = cogplan(*args, "--quiet")
    assert status == 10
    assert "1. (navigate kitchen counter): done" in account and "3. (pick red_cup counter): failed" in account
    assert "Planned and not begun: (navigate counter table), (place red_cup table)." in account


@pytest.mark.pybullet
def test_a_session_on_the_physics_stopped_mid_plan_accounts_for_and_records_its_steps(kitchen, tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path / "runs"))
    session = Session(RunConfig(backend="pybullet", planner="pyperplan", seed=1), kitchen)
    out = io.StringIO()
    try:
        interact(session, out, json_mode=False, on_event=_interrupt_after_steps(2), lines=[COMMAND])
        state = session.state
        report = session.last.report
        accounts = [session.last.account()]
    finally:
        session.close()
    # The physics holds what the two steps did, and the robot stopped short of the table.
    assert state.holds(parse_atom("(holding red_cup)")) and not state.holds(parse_atom("(robot-at table)"))
    assert report.error.kind == "interrupted"
    _assert_stopped_after_two_steps(report.steps, report.plans)
    assert "2. (pick red_cup counter): done" in accounts[0] and "No step succeeded" not in accounts[0]
    record = json.loads(next((tmp_path / "runs").glob("*.json")).read_text())
    assert record["plan"] == ["(navigate kitchen counter)", "(pick red_cup counter)"]
    assert record["plans"] == report.plans and record["steps"] == report.steps
    assert record["error"]["kind"] == "interrupted" and "(holding red_cup)" in record["final_state"]


def test_a_cancel_in_the_shell_json_keeps_the_steps(kitchen):
    session = Session(RunConfig(backend="symbolic", planner="pyperplan"), kitchen)
    out = io.StringIO()
    try:
        interact(session, out, json_mode=True, on_event=_interrupt_after_steps(2), lines=[COMMAND, COMMAND])
    finally:
        session.close()
    stopped, again = [json.loads(line) for line in out.getvalue().splitlines()]
    assert stopped["error"]["kind"] == "interrupted" and stopped["plans"]
    _assert_stopped_after_two_steps(stopped["steps"], stopped["plans"])
    assert again["success"] and "(on red_cup table)" in again["final_state"]  # the session went on from there
