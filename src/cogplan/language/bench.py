"""Timing parse and grounding per command, after the spaCy model has loaded."""

from __future__ import annotations

import statistics
import time
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.world import Scene

DEFAULT_COMMANDS = (
    "Pick up the red cup and place it on the table",
    "open the fridge, take the apple and close the fridge",
    "Could you please put both cups in the sink?",
    "Go to the living room and find the blue book",
    "bring me the red book from the coffee table",
    "Put the red cup on the table and the blue cup on the counter",
    "wipe down the kitchen counter",
    "pick up the cup",
)


def benchmark_parsing(scene: Scene, commands: Sequence[str] = DEFAULT_COMMANDS, repeats: int = 20) -> dict:
    """Median and 90th-percentile milliseconds per command over `repeats` passes of `commands`."""
    from cogplan.language.model import language_model
    from cogplan.language.parse import parse_command

    commands = list(commands) or list(DEFAULT_COMMANDS)
    language_model()
    for command in commands:  # warm the per-scene matchers and caches
        _parse_quietly(parse_command, command, scene)
    times_ms = []
    for _ in range(max(1, repeats)):
        for command in commands:
            start = time.perf_counter()
            _parse_quietly(parse_command, command, scene)
            times_ms.append((time.perf_counter() - start) * 1000)
    times_ms.sort()
    return {
        "commands": len(commands),
        "repeats": max(1, repeats),
        "median_ms": round(statistics.median(times_ms), 3),
        "p90_ms": round(times_ms[min(len(times_ms) - 1, int(0.9 * len(times_ms)))], 3),
        "max_ms": round(times_ms[-1], 3),
    }


def _parse_quietly(parse, command: str, scene: Scene) -> None:
    try:
        parse(command, scene)
    except CogplanError:
        pass  # refusals are part of the work being timed
