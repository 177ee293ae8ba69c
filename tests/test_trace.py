"""Run traces: JSON Lines that survive a kill, a Ctrl-C that exits 130 with the trace closed, a timeline and a plot."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cogplan.trace import TraceWriter, describe_trace, plot_trace, read_trace

COGPLAN = str(Path(sys.executable).with_name("cogplan"))
RUN = ["run", "Pick up the red cup and place it on the table", "--quiet", "--seed", "1"]


def _start_run(tmp_path, trace: Path) -> subprocess.Popen:
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path / "runs")}
    return subprocess.Popen([COGPLAN, *RUN, "--trace", str(trace)], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _wait_for(trace: Path, kind: str, process: subprocess.Popen, limit_s: float = 60.0) -> None:
    """Until the trace has an event of `kind` (the run is then under way on the robot)."""
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        if trace.exists() and f'"kind": "{kind}"' in trace.read_text():
            return
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    raise AssertionError(f"no {kind} event within {limit_s} s")


def test_a_run_killed_midway_leaves_whole_json_lines(tmp_path):
    trace = tmp_path / "killed.jsonl"
    process = _start_run(tmp_path, trace)
    try:
        _wait_for(trace, "action_start", process)  # the first step begun; the whole run takes well over 0.1 s
        time.sleep(0.05)
    finally:
        process.send_signal(signal.SIGKILL)
        process.communicate()
    lines = trace.read_text().splitlines()
    events = [json.loads(line) for line in lines]  # every line is valid JSON
    assert events[0]["kind"] == "run_start" and any(e["kind"] == "action_start" for e in events)
    assert not any(e["kind"] == "run_end" for e in events)


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a child process")
def test_ctrl_c_stops_the_run_closes_the_trace_and_exits_130(tmp_path):
    trace = tmp_path / "interrupted.jsonl"
    process = _start_run(tmp_path, trace)
    _wait_for(trace, "action_start", process)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    events = [json.loads(line) for line in trace.read_text().splitlines()]
    assert events[-1]["kind"] == "interrupted"
    ended = [e for e in events if e["kind"] == "action_end"]
    assert ended and ended[-1]["status"] == "cancelled"  # the running skill was stopped by the tree
    record = json.loads(next((tmp_path / "runs").glob("*.json")).read_text())  # the run is recorded as far as it went
    assert record["error"]["kind"] == "interrupted" and record["plans"]
    assert record["steps"][-1] == {"action": ended[-1]["action"], "status": "cancelled", "stage": 0, "plan": 0}


def test_a_torn_last_line_is_skipped_when_reading(tmp_path):
    path = tmp_path / "t.jsonl"
    writer = TraceWriter(path)
    writer.write("run_start", command="go to the sofa")
    writer.write("fault", t=1.5, fault="nav-blocked", message="a box appeared")
    writer.close()
    with path.open("a") as f:
        f.write('{"kind": "action_st')
    events = read_trace(path)
    assert [e["kind"] for e in events] == ["run_start", "fault"]
    assert "nav-blocked" not in describe_trace(events) and "a box appeared" in describe_trace(events)


def test_the_plot_marks_steps_faults_and_replans(tmp_path):
    events = [
        {"kind": "run_start", "wall": 0, "command": "pick up the red cup"},
        {"kind": "action_start", "t": 0.5, "action": "(navigate kitchen counter)"},
        {"kind": "action_end", "t": 4.0, "action": "(navigate kitchen counter)", "status": "succeeded"},
        {"kind": "fault", "t": 4.0, "fault": "object-moved", "message": "moved"},
        {"kind": "action_start", "t": 4.0, "action": "(pick red_cup counter)"},
        {"kind": "action_end", "t": 4.1, "action": "(pick red_cup counter)", "status": "failed"},
        {"kind": "replan", "t": 5.0, "message": "replanning"},
        {"kind": "action_start", "t": 5.1, "action": "(navigate counter sofa)"},
    ]
    path = plot_trace(events, tmp_path / "trace.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 5000
