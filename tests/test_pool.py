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
