"""`cogplan bench ros2`: the `cogplan` node against `cogplan serve`, each in a process of its own on loopback.

Three parts, each against a warm process: (a) one command's round trip to the node (published on
/cogplan/command until its result arrives) and the same command through `cogplan serve`'s HTTP
API, taken in turns, medians and their ratio; (b) clients at once, each sending commands one
after another to the node, every answer checked; (c) the seed command on PyBullet, with remote
performers (`cogplan perform` in another process) and with the node's local skills, taken in turns
after a reset each, wall times and their ratio. Every node is in a namespace of this run's own.
"""

from __future__ import annotations

import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from contextlib import ExitStack
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from cogplan.bench.serve import ONE_SHOT, ROUND, percentiles
from cogplan.client import Client
from cogplan.errors import BackendUnavailable

ROUND_TRIP_TARGET = 1.5  # the node's round trip at most this many times the HTTP API's
REMOTE_TARGET = 1.3  # the seed command with remote performers at most this many times its local wall time
START_S = 240.0  # a loaded 2-core machine takes tens of seconds to load spaCy and the planner
STOP_S = 20.0
RESULTS_ONLY = ("result",)  # what a client of the round trip reads, as the HTTP client reads only its answer
Say = Callable[[str], None]


@dataclass
class Started:
    """A cogplan process that printed its JSON line once up."""

    process: subprocess.Popen
    ready: dict
    log: Path


def start(args: list[str], folder: Path, timeout: float = START_S) -> Started:
    """`cogplan ARGS --json` in a session of its own, once it has printed that it is up."""
    log = folder / f"{args[0]}-{len(list(folder.glob('*.log')))}.log"
    program = Path(sys.executable).parent / "cogplan"
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(folder / "runs"), "COGPLAN_MEMORY": "off"}  # no habits told before
    with log.open("w") as err:
        process = subprocess.Popen([str(program), *args, "--json"], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                   stderr=err, text=True, env=env, start_new_session=True)
    line: list[str] = []
    reader = threading.Thread(target=lambda: line.append(process.stdout.readline()), daemon=True)
    reader.start()
    reader.join(timeout)
    if not line or not line[0].strip():
        stop(Started(process, {}, log), signal.SIGKILL)
        raise RuntimeError(f"cogplan {' '.join(args)} was not up within {timeout:g} s: {log.read_text()[-500:]}")
    return Started(process, json.loads(line[0]), log)


def stop(started: Started, sig: int = signal.SIGTERM) -> None:
    if started.process.poll() is None:
        started.process.send_signal(sig)
    try:
        started.process.wait(STOP_S)
    except subprocess.TimeoutExpired:
        os.killpg(started.process.pid, signal.SIGKILL)
        started.process.wait()
    started.process.stdout.close()


def correct(result: dict) -> str | None:
    """What is wrong with a command's result (not a success, or its last goals not holding), or None."""
    goals = result.get("goals") or [[]]
    if not result.get("success"):
        return (result.get("error") or {}).get("message", "it failed")
    if not set(goals[-1]) <= set(result.get("final_state", [])):
        return "its goals do not hold in its final state"
    return None


def median_ms(seconds: list[float]) -> float | None:
    return round(statistics.median(seconds) * 1000, 1) if seconds else None


def ratio(over: float | None, under: float | None) -> float | None:
    return round(over / under, 2) if over and under else None


def summarize_round_trips(ros_s: list[float], http_s: list[float], wrong: list[str]) -> dict:
    """Part (a): both medians in ms, the node's over the HTTP API's, and whether that meets the target."""
    ros, http = median_ms(ros_s), median_ms(http_s)
    times = ratio(ros, http)
    return {"command_round": list(ROUND), "runs": min(len(ros_s), len(http_s)), "ros2_ms": ros, "http_ms": http,
            "ros2_range_ms": [median_ms([min(ros_s)]), median_ms([max(ros_s)])] if ros_s else None,
            "http_range_ms": [median_ms([min(http_s)]), median_ms([max(http_s)])] if http_s else None,
            "ratio": times, "target": ROUND_TRIP_TARGET, "met": times is not None and times <= ROUND_TRIP_TARGET,
            "wrong": wrong[:10]}


def summarize_load(clients: int, commands: int, latencies: list[float], wrong: list[str], elapsed: float) -> dict:
    """Part (b): how many of clients × commands were answered, and answered right."""
    sent = clients * commands
    answered = len(latencies)
    return {"clients": clients, "commands_each": commands, "sent": sent, "answered": answered,
            "correct": answered - len(wrong), "lost": sent - answered, "wrong": wrong[:10],
            "elapsed_s": round(elapsed, 2), "latency_ms": percentiles(sorted(latencies)),
            "met": answered == sent and not wrong}


def summarize_remote(remote_s: list[float], local_s: list[float], wrong: list[str]) -> dict:
    """Part (c): the seed command's wall times with remote performers and local skills, and their ratio."""
    remote = round(statistics.median(remote_s), 2) if remote_s else None
    local = round(statistics.median(local_s), 2) if local_s else None
    times = ratio(remote, local)
    return {"command": ONE_SHOT, "runs": min(len(remote_s), len(local_s)), "remote_s": remote, "local_s": local,
            "remote_all_s": [round(t, 2) for t in remote_s], "local_all_s": [round(t, 2) for t in local_s],
            "ratio": times, "target": REMOTE_TARGET, "met": times is not None and times <= REMOTE_TARGET and not wrong,
            "wrong": wrong[:10]}


def timed(call: Callable[[], dict]) -> tuple[float, dict]:
    started = time.perf_counter()
    result = call()
    return time.perf_counter() - started, result


def round_trips(node, http: Client, session: str, runs: int, say: Say) -> dict:
    """Part (a): the round's commands in turn on both, one warm-up round first; who goes first alternates."""
    path = f"/api/sessions/{session}/commands"
    ros_s, http_s, wrong = [], [], []
    for number in range(len(ROUND) + runs):
        command = ROUND[number % len(ROUND)]
        sends = [("ros2", lambda: node.run(command, id=f"trip-{number}")),
                 ("http", lambda: http.post(path, {"command": command}))]
        for name, send in sends if number % 2 == 0 else sends[::-1]:
            took, result = timed(send)
            if (problem := correct(result)) is not None:
                wrong.append(f"{name} {command!r}: {problem}")
            if number >= len(ROUND):  # the first round warms both up
                (ros_s if name == "ros2" else http_s).append(took)
    say(f"round trip: ros2 {median_ms(ros_s)} ms, http {median_ms(http_s)} ms (medians of {runs})")
    return summarize_round_trips(ros_s, http_s, wrong)


def load(make_client: Callable[[], object], clients: int, commands: int, say: Say) -> dict:
    """Part (b): `clients` clients, each its own rclpy context, sending `commands` commands one after another."""
    made = [make_client() for _ in range(clients)]
    for client in made:
        client.connect()
    latencies: list[float] = []
    wrong: list[str] = []

    def send_all(index: int, client) -> None:
        for number in range(commands):
            command = ROUND[number % len(ROUND)]
            try:
                took, result = timed(lambda: client.run(command, id=f"load-{index}-{number}", timeout=120))
            except TimeoutError as exc:
                wrong.append(f"client {index} {command!r}: {exc}")
                continue
            latencies.append(took)
            if (problem := correct(result)) is not None:
                wrong.append(f"client {index} {command!r}: {problem}")

    started = time.monotonic()
    threads = [threading.Thread(target=send_all, args=(index, client), daemon=True) for index, client in enumerate(made)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    elapsed = time.monotonic() - started
    for client in made:
        client.close()
    summary = summarize_load(clients, commands, latencies, wrong, elapsed)
    say(f"load: {summary['correct']}/{summary['sent']} answered right in {summary['elapsed_s']} s")
    return summary


def remote_against_local(remote, local, runs: int, say: Say) -> dict:
    """Part (c): the seed command after a reset, on each node in turn (who goes first alternates)."""
    remote_s, local_s, wrong = [], [], []
    for number in range(runs + 1):  # the first run warms both up
        sends = [("remote", remote, remote_s), ("local", local, local_s)]
        for name, node, into in sends if number % 2 == 0 else sends[::-1]:
            answer = node.call("reset", timeout=120)
            if not answer.success:
                wrong.append(f"{name} reset: {answer.message}")
            took, result = timed(lambda: node.run(ONE_SHOT, id=f"seed-{name}-{number}", timeout=300))
            if (problem := correct(result)) is not None:
                wrong.append(f"{name} run {number}: {problem}")
            if number > 0:
                into.append(took)
        if number > 0:
            say(f"seed command run {number} of {runs}: remote {remote_s[-1]:.2f} s, local {local_s[-1]:.2f} s")
    return summarize_remote(remote_s, local_s, wrong)


def bench_ros2(runs: int = 20, clients: int = 4, commands: int = 25, seed_runs: int = 5,
               say: Say = lambda message: None) -> dict:
    """All three parts, each process started for it and stopped after; this process's rclpy on localhost."""
    from cogplan.ros2.environment import domain_id, prepare, ros2_installed

    if not ros2_installed():
        raise BackendUnavailable("cogplan bench ros2 needs ROS 2: pip install 'cogplan[ros2]'")
    prepare()
    from cogplan.ros2.client import NodeClient

    domain, tag = domain_id(), f"bench{os.getpid()}"
    with tempfile.TemporaryDirectory(prefix="cogplan-bench-ros2-") as temp, ExitStack() as cleanup:
        folder = Path(temp)

        def started(*args: str) -> Started:
            process = start(list(args), folder)
            cleanup.callback(stop, process)
            return process

        def client(namespace: str) -> NodeClient:
            made = NodeClient(domain, namespace, topics=RESULTS_ONLY)
            cleanup.callback(made.close)
            return made

        say(f"starting a cogplan ros2 node and a cogplan serve (symbolic), on ROS_DOMAIN_ID={domain}")
        with ExitStack() as symbolic:
            node_process = start(["ros2", "--backend", "symbolic", "--namespace", f"{tag}_sym"], folder)
            symbolic.callback(stop, node_process)
            server = start(["serve", "--port", "0"], folder)
            symbolic.callback(stop, server)
            node = NodeClient(domain, f"/{tag}_sym", topics=RESULTS_ONLY)
            symbolic.callback(node.close)
            node.connect(60)
            http = Client(server.ready["url"])
            session = http.post("/api/sessions", {"backend": "symbolic"})["id"]
            say(f"(a) {runs} round trips each, in turns")
            trips = round_trips(node, http, session, runs, say)
            say(f"(b) {clients} clients × {commands} commands to the node")
            answered = load(lambda: NodeClient(domain, f"/{tag}_sym", topics=RESULTS_ONLY), clients, commands, say)
        say("(c) the seed command on PyBullet: a node with remote performers and one with local skills")
        started("perform", "--backend", "pybullet", "--namespace", f"{tag}_remote")
        started("ros2", "--performers", "remote", "--namespace", f"{tag}_remote")
        started("ros2", "--backend", "pybullet", "--namespace", f"{tag}_local")
        remote, local = client(f"/{tag}_remote"), client(f"/{tag}_local")  # results only, as in (a)
        remote.connect(60)
        local.connect(60)
        performers = remote_against_local(remote, local, seed_runs, say)
    return {"domain": domain, "round_trip": trips, "load": answered, "remote_performers": performers,
            "met": trips["met"] and answered["met"] and performers["met"]}


def describe_ros2_bench(summary: dict) -> str:
    trips, answered, remote = summary["round_trip"], summary["load"], summary["remote_performers"]
    latency = answered["latency_ms"]

    def verdict(part: dict) -> str:
        return "met" if part["met"] else "NOT met"

    lines = [
        "cogplan bench ros2 (each side a warm process on loopback)",
        f"  (a) round trip, median of {trips['runs']} in turns: ros2 {trips['ros2_ms']} ms, HTTP API {trips['http_ms']} "
        f"ms: {trips['ratio']}× (target ≤ {trips['target']}×, {verdict(trips)})",
        f"  (b) {answered['clients']} clients × {answered['commands_each']} commands: {answered['answered']}/"
        f"{answered['sent']} answered, {answered['correct']} right, in {answered['elapsed_s']} s; latency p50 "
        f"{latency['p50']} ms, p95 {latency['p95']} ms ({verdict(answered)})",
        f"  (c) {remote['command']!r} on PyBullet, median of {remote['runs']}: remote performers {remote['remote_s']} s, "
        f"local skills {remote['local_s']} s: {remote['ratio']}× (target ≤ {remote['target']}×, {verdict(remote)})",
    ]
    lines += [f"  wrong: {problem}" for part in (trips, answered, remote) for problem in part["wrong"]]
    return "\n".join(lines)
