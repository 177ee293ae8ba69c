"""`cogplan bench startup`: how long a one-shot command takes, against a process that only loads spaCy's model.

Three processes, each started afresh and timed from outside, interleaved round by round so that a
busy machine slows all three alike: the floor (Python loading the first installed English spaCy
model and parsing the seed command, nothing of cogplan), `cogplan run` of the seed command on the
symbolic backend, and `cogplan plan` of it. The figures are the medians and the ratio of each
command's median to the floor's.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from typing import Callable

from cogplan.language.spacy_model import MODEL_PACKAGES

SEED_COMMAND = "Pick up the red cup and place it on the table"
FLOOR = """
import importlib
for package in {packages!r}:
    try:
        model = importlib.import_module(package)
    except ImportError:
        continue
    model.load()({command!r})
    break
"""


def startup_commands(command: str = SEED_COMMAND) -> dict[str, list[str]]:
    """The processes timed, by name: the floor, then the one-shot commands."""
    cogplan = [sys.executable, "-m", "cogplan"]
    return {
        "floor": [sys.executable, "-c", FLOOR.format(packages=MODEL_PACKAGES, command=command)],
        "run": [*cogplan, "run", command, "--backend", "symbolic", "--quiet"],
        "plan": [*cogplan, "plan", command],
    }


def bench_startup(repeats: int = 5, command: str = SEED_COMMAND,
                  progress: Callable[[str], None] = lambda message: None) -> dict:
    """Wall seconds of each process, `repeats` rounds interleaved; medians and the ratios to the floor."""
    commands = startup_commands(command)
    times: dict[str, list[float]] = {name: [] for name in commands}
    with tempfile.TemporaryDirectory(prefix="cogplan-startup-") as runs:
        env = {**os.environ, "COGPLAN_RUNS_DIR": runs, "COGPLAN_MEMORY": "off"}  # figures that do not drift
        for round_ in range(repeats):
            progress(f"startup: round {round_ + 1} of {repeats}")
            for name, argv in commands.items():
                started = time.perf_counter()
                done = subprocess.run(argv, capture_output=True, text=True, env=env, stdin=subprocess.DEVNULL)
                times[name].append(time.perf_counter() - started)
                if done.returncode != 0:
                    raise RuntimeError(f"{name} failed ({done.returncode}): {done.stderr.strip()[-500:]}")
    medians = {name: round(statistics.median(samples), 3) for name, samples in times.items()}
    return {
        "what": f"wall seconds of a fresh process, median of {repeats} interleaved rounds: the floor loads spaCy's "
                f"model and parses {command!r}; run and plan are cogplan's one-shot commands of it (symbolic)",
        "command": command,
        "median_s": medians,
        "samples_s": {name: [round(t, 3) for t in samples] for name, samples in times.items()},
        "ratio_to_floor": {name: round(medians[name] / medians["floor"], 2) for name in ("run", "plan")},
    }


def describe_startup(result: dict) -> str:
    machine = result["machine"]
    lines = [f"Machine: {machine['cpu']}, {machine['cores']} cores, {machine['memory_gib']} GiB, "
             f"Python {machine['python']}", result["what"]]
    for name, median in result["median_s"].items():
        ratio = result["ratio_to_floor"].get(name)
        lines.append(f"  {name:6} {median:6.2f} s" + (f"  ({ratio:.2f}x the floor)" if ratio else ""))
    return "\n".join(lines)
