"""Evaluating on a Ray cluster (a local one on loopback, 2 CPUs, shared by the module): the same records
as worker processes, a killed Ray worker's task run again and written once, and the message without Ray."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from alfred.helpers import TRAIN

from cogplan.alfred.evaluate import EvalOptions, evaluate
from cogplan.alfred.tasks import read_tasks
from cogplan.cli import main
from cogplan.cluster import ray_session

pytestmark = pytest.mark.slow
TASKS = 10  # the first ten training tasks: 30 distinct descriptions
TIMING = {"wall_time_s", "physics_wall_time_s"}
# One engine for every run compared: --planner auto takes an optimal plan only when the optimal search
# finishes within seconds, which a loaded machine can change from one run to the next.
PLANNER = "fast-downward"


@pytest.fixture(scope="module")
def ray_cluster():
    with ray_session("local", num_cpus=2) as ray:
        yield ray


@pytest.fixture(scope="module")
def by_workers(tmp_path_factory) -> list[str]:
    """The records of the first TASKS training tasks, from two local worker processes."""
    output = tmp_path_factory.mktemp("workers") / "results.jsonl"
    assert main(["alfred", "eval", str(TRAIN), "--limit", str(TASKS), "--workers", "2", "--output", str(output),
                 "--planner", PLANNER, "--json"]) == 0
    return _records(output)


def _records(path: Path) -> list[str]:
    """Each result line without its timings, in one order."""
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    return sorted(json.dumps({k: v for k, v in line.items() if k not in TIMING}, sort_keys=True) for line in lines)


def test_the_cluster_gives_the_records_worker_processes_give(ray_cluster, by_workers, tmp_path, capfd):
    output = tmp_path / "results.jsonl"
    assert main(["alfred", "eval", str(TRAIN), "--limit", str(TASKS), "--cluster", "local", "--output", str(output),
                 "--planner", PLANNER, "--json"]) == 0
    summary = json.loads(capfd.readouterr().out.splitlines()[-1])
    assert summary["cluster"] == "local" and summary["workers"] == 2 and summary["descriptions"] == 30
    assert "internal" not in summary["errors"]
    assert all(node["NodeManagerAddress"] == "127.0.0.1" for node in ray_cluster.nodes()), "loopback only"
    assert _records(output) == by_workers


def _busy_ray_workers() -> list[int]:
    """The pids of the Ray workers running an evaluation task now (Ray titles them by their task)."""
    busy = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and (entry / "cmdline").read_bytes().startswith(b"ray::run_cluster_task"):
                busy.append(int(entry.name))
        except OSError:
            continue  # the process ended while we looked
    return busy


def test_a_task_whose_ray_worker_is_killed_runs_again_and_is_written_once(ray_cluster, by_workers, tmp_path):
    tasks = read_tasks(TRAIN, TASKS)
    output = tmp_path / "results.jsonl"
    killed = []

    def kill_a_busy_worker(result, done, total):
        deadline = time.monotonic() + 10
        while not killed and time.monotonic() < deadline:
            busy = _busy_ray_workers()
            if busy:
                os.kill(busy[0], signal.SIGKILL)
                killed.append((busy[0], done))
            else:
                time.sleep(0.05)

    run = evaluate(tasks, EvalOptions(planner=PLANNER), cluster="local", output=output, on_result=kill_a_busy_worker)
    assert killed and killed[0][1] < 30, "a worker was killed while tasks remained"
    lines = [json.loads(line) for line in output.read_text().splitlines()]
    assert sorted((r["id"], r["description"]) for r in lines) == sorted(
        {(t["id"], text) for t in tasks for text in t["descriptions"]}), "every description exactly once"
    assert len(lines) == len(run.results) == 30
    assert not any((r["error"] or {}).get("kind") == "internal" for r in lines), "no task was lost"
    assert _records(output) == by_workers, "the task run again gives what it would have"


def test_without_ray_the_message_says_how_to_install_it(small_file):
    script = ("import sys; sys.modules['ray'] = None; from cogplan.cli import main; "
              f"sys.exit(main(['alfred', 'eval', {small_file!r}]))")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "COGPLAN_CLUSTER": "local"})
    assert done.returncode == 2
    assert "pip install 'cogplan[cluster]'" in done.stderr and "Traceback" not in done.stderr
