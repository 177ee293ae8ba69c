"""`cogplan bench serve`: a server under load on loopback (clients, each its own session, every answer
checked) and a one-shot command's process wall time sent to a server against run in its own process."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from cogplan.client import Client

# A round of commands that leaves the kitchen as it found it, so a client can go round it any number of
# times; each is answered correctly when it succeeds and its last stage's goals hold in the final state.
ROUND = (
    "put the red cup on the table",
    "pick up the ball",
    "put it on the coffee table",
    "put the red cup on the counter",
    "put the ball on the sofa",
)
ONE_SHOT = "Pick up the red cup and place it on the table"


@dataclass
class ClientRun:
    """One client's commands: each one's latency, and what was wrong with any answer."""

    latencies: list[float] = field(default_factory=list)
    wrong: list[str] = field(default_factory=list)


def load_test(url: str, clients: int = 4, commands: int = 25, backend: str = "symbolic",
              token: str | None = None, progress: Callable[[str], None] | None = None) -> dict:
    """`clients` threads, each in its own session, each sending `commands` commands one after another."""
    runs = [ClientRun() for _ in range(clients)]
    started = time.monotonic()
    threads = [threading.Thread(target=_client, args=(Client(url, token), backend, commands, run), daemon=True)
               for run in runs]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    elapsed = time.monotonic() - started
    latencies = sorted(latency for run in runs for latency in run.latencies)
    answered = len(latencies)
    wrong = [problem for run in runs for problem in run.wrong]
    summary = {
        "clients": clients, "commands_each": commands, "backend": backend, "sent": clients * commands,
        "answered": answered, "correct": answered - len(wrong), "lost": clients * commands - answered,
        "wrong": wrong[:10], "elapsed_s": round(elapsed, 2),
        "throughput_per_s": round(answered / elapsed, 2) if elapsed else None,
        "latency_ms": percentiles(latencies),
    }
    if progress is not None:
        progress(f"{answered}/{clients * commands} answered in {elapsed:.1f} s")
    return summary


def _client(client: Client, backend: str, commands: int, run: ClientRun) -> None:
    try:
        session = client.post("/api/sessions", {"backend": backend})
    except Exception as exc:  # the benchmark reports it: every command of this client counts as lost
        run.wrong.append(f"no session: {exc}")
        return
    path = f"/api/sessions/{session['id']}/commands"
    for number in range(commands):
        command = ROUND[number % len(ROUND)]
        sent = time.monotonic()
        try:
            result = client.post(path, {"command": command})
        except Exception as exc:
            run.wrong.append(f"{command!r}: {exc}")
            continue
        run.latencies.append(time.monotonic() - sent)
        goals = result.get("goals") or [[]]
        held = set(result.get("final_state", []))
        if not result.get("success") or not set(goals[-1]) <= held:
            run.wrong.append(f"{command!r}: {(result.get('error') or {}).get('message', 'goals do not hold')}")
    client.delete(f"/api/sessions/{session['id']}")


def percentiles(values: list[float]) -> dict:
    if not values:
        return {"p50": None, "p95": None, "max": None}
    cuts = statistics.quantiles(values, n=20, method="inclusive") if len(values) > 1 else [values[0]] * 19
    return {"p50": round(statistics.median(values) * 1000, 1), "p95": round(cuts[18] * 1000, 1),
            "max": round(max(values) * 1000, 1)}


def one_shot_times(url: str, repeats: int = 10, local_repeats: int = 3, token: str | None = None) -> dict:
    """The process wall time of `cogplan run ONE_SHOT --backend symbolic`, sent to the server at `url`
    (`repeats` times) and run in its own process (`local_repeats` times), taken side by side."""
    program = [str(Path(sys.executable).parent / "cogplan"), "run", ONE_SHOT, "--backend", "symbolic", "--json"]
    # the token goes in the environment: a command line is visible to every user of the machine (ps)
    env = {**os.environ, "COGPLAN_MEMORY": "off", **({"COGPLAN_TOKEN": token} if token else {})}

    def timed(extra: list[str]) -> float:
        started = time.monotonic()
        done = subprocess.run(program + extra, capture_output=True, text=True, env=env)
        elapsed = time.monotonic() - started
        if done.returncode != 0:
            raise RuntimeError(f"cogplan run {' '.join(extra)} failed: {done.stderr.strip()[-300:]}")
        return elapsed

    remote = ["--server", url]
    served = [timed(remote) for _ in range(repeats)]
    local = [timed([]) for _ in range(local_repeats)]
    return {"command": ONE_SHOT, "served_s": _median(served), "served_runs": len(served),
            "own_process_s": _median(local), "own_process_runs": len(local),
            "ratio": round(statistics.median(local) / statistics.median(served), 1)}


def _median(values: list[float]) -> float:
    return round(statistics.median(values), 3)


def bench_serve(url: str | None = None, clients: int = 4, commands: int = 25, backend: str = "symbolic",
                token: str | None = None, progress: Callable[[str], None] | None = None) -> dict:
    """The load test and the one-shot times against the server at `url`, or against one started here on a
    free loopback port for the benchmark."""
    server = thread = None
    if url is None:
        from cogplan.server.run import ServeConfig, Server

        server = Server(ServeConfig(port=0, max_sessions=max(16, clients + 2)))
        if progress is not None:
            progress(f"starting a server at {server.url}")
        server.warm_up()
        thread = server.start_in_background()
        url = server.url
    try:
        if progress is not None:
            progress(f"{clients} clients × {commands} commands on the {backend} backend")
        load = load_test(url, clients, commands, backend, token, progress)
        if progress is not None:
            progress("one-shot `cogplan run` processes, sent to the server and on their own")
        shots = one_shot_times(url, token=token)
    finally:
        if server is not None:
            server.stop()
            thread.join(timeout=30)
    return {"url": url, "load": load, "one_shot": shots}


def describe_serve_bench(summary: dict) -> str:
    load, shots = summary["load"], summary["one_shot"]
    latency = load["latency_ms"]
    lines = [
        f"cogplan bench serve against {summary['url']}",
        f"  load: {load['clients']} clients × {load['commands_each']} commands ({load['backend']}): "
        f"{load['answered']}/{load['sent']} answered, {load['correct']} correct, {load['lost']} lost, "
        f"in {load['elapsed_s']} s ({load['throughput_per_s']}/s)",
        f"  latency: p50 {latency['p50']} ms, p95 {latency['p95']} ms, max {latency['max']} ms",
        f"  one-shot `cogplan run` process: {shots['served_s']} s sent to the server (median of {shots['served_runs']}), "
        f"{shots['own_process_s']} s on its own (median of {shots['own_process_runs']}): {shots['ratio']}× faster",
    ]
    lines += [f"  wrong: {problem}" for problem in load["wrong"]]
    return "\n".join(lines)
