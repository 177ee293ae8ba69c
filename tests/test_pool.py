"""Worker processes: every spec's result once, a dead worker replaced and its spec tried again once."""

from __future__ import annotations

import os
from pathlib import Path

from cogplan.pool import run_specs


def square(spec: dict) -> dict:
    return {"n": spec["n"] * spec["n"], "pid": os.getpid()}


def die_the_first_time(spec: dict) -> dict:
    """Dies (as a crash in native code would) unless its marker file is there; leaves the marker first."""
    marker = Path(spec["marker"])
    if spec.get("always") or not marker.exists():
        marker.touch()
        os._exit(3)
    return {"n": spec["n"]}


def lost(spec: dict, message: str) -> dict:
    return {"n": spec["n"], "lost": message}


def test_two_workers_give_every_result_once_from_processes_of_their_own():
    specs = [{"n": n} for n in range(6)]
    results = dict(run_specs(square, specs, 2, lost))
    assert {i: r["n"] for i, r in results.items()} == {n: n * n for n in range(6)}
    assert os.getpid() not in {r["pid"] for r in results.values()}
    assert [r["pid"] for _, r in run_specs(square, specs, 1, lost)] == [os.getpid()] * 6


def test_a_worker_that_dies_is_replaced_and_its_spec_tried_once_more(tmp_path):
    specs = [{"n": 0, "marker": str(tmp_path / "a")}, {"n": 1, "marker": str(tmp_path / "b"), "always": True},
             {"n": 2, "marker": str(tmp_path / "c")}]
    (tmp_path / "c").touch()  # spec 2 runs at the first try
    results = dict(run_specs(die_the_first_time, specs, 2, lost))
    assert results[0] == {"n": 0}  # died once, then ran
    assert results[2] == {"n": 2}
    assert results[1]["n"] == 1 and "stopped twice" in results[1]["lost"] and "exit status 3" in results[1]["lost"]


def start_a_planner(spec: dict) -> dict:
    """Starts a long child process, as a planner runs in one, says its pid in a file, and waits for it."""
    import subprocess

    if spec["n"] == 0:
        return {"n": 0}
    child = subprocess.Popen(["sleep", "300"])
    Path(spec["pid_file"]).write_text(str(child.pid))
    child.wait()
    return {"n": spec["n"]}


def _gone(pid: int, within_s: float = 10.0) -> bool:
    """Whether process `pid` ends (or is left a zombie, its parent gone) within `within_s`."""
    import time

    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except (FileNotFoundError, ProcessLookupError):
            return True
        if state == "Z":
            return True
        time.sleep(0.1)
    return False


def _wait_for(path: Path, within_s: float = 30.0) -> int:
    import time

    deadline = time.monotonic() + within_s
    while not (path.exists() and path.read_text()):
        assert time.monotonic() < deadline, "the worker never started its child process"
        time.sleep(0.05)
    return int(path.read_text())


def test_a_worker_dismissed_takes_the_processes_it_started_with_it(tmp_path):
    pid_file = tmp_path / "planner.pid"
    results = run_specs(start_a_planner, [{"n": 0}, {"n": 1, "pid_file": str(pid_file)}], 2, lost)
    assert next(results)[1] == {"n": 0}
    planner = _wait_for(pid_file)
    results.close()  # the caller stops reading: the pool is dismissed
    assert _gone(planner), "the worker's planner process still runs"


def test_workers_whose_parent_is_killed_end_their_planners(tmp_path):
    """The parent killed outright (SIGKILL, no clean-up of its own): each worker sees it gone and ends
    its group."""
    import signal
    import subprocess
    import sys

    pid_file = tmp_path / "planner.pid"
    script = tmp_path / "parent.py"
    script.write_text(
        "import sys, time\n"
        "sys.path.insert(0, sys.argv[2])\n"
        "from test_pool import lost, start_a_planner\n"
        "from cogplan.pool import run_specs\n"
        "for _ in run_specs(start_a_planner, [{'n': 1, 'pid_file': sys.argv[1]}, {'n': 2, 'pid_file': sys.argv[1] + '2'}], 2, lost):\n"
        "    pass\n")
    parent = subprocess.Popen([sys.executable, str(script), str(pid_file), str(Path(__file__).parent)])
    try:
        planners = [_wait_for(pid_file), _wait_for(Path(str(pid_file) + "2"))]
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=10)
        assert all(_gone(pid) for pid in planners), "a planner outlived its worker's parent"
    finally:
        parent.kill()
