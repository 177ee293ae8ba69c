"""`cogplan bench memory`: what the household memory costs a command: a committed write and a read, in a file apart."""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path
from typing import Callable

from cogplan.memory import Entry, Household, HouseholdStore

KEPT = 20  # habits a household keeps while the writes go on: a busy home's worth


def bench_memory(writes: int = 200, progress: Callable[[str], None] = lambda message: None) -> dict:
    """Milliseconds of each of `writes` habit writes (one committed transaction each) and of the read after each,
    in a temporary memory file: never the user's, so nothing told before changes the figures."""
    home = Household("bench", "bench")
    write_s: list[float] = []
    read_s: list[float] = []
    with tempfile.TemporaryDirectory(prefix="cogplan-memory-") as folder:
        store = HouseholdStore(Path(folder) / "memory.sqlite3")
        store.households()  # the file made and in WAL mode before the clock starts
        progress(f"memory: {writes} writes, each followed by a read")
        for n in range(writes):
            started = time.perf_counter()
            store.change(home, "habit", lambda now, n=n: [*now[-(KEPT - 1):],
                                                           Entry("habit", f"thing{n}", {"where": "sofa", "n": n})])
            write_s.append(time.perf_counter() - started)
            started = time.perf_counter()
            store.entries(home, "habit")
            read_s.append(time.perf_counter() - started)
    return {"what": f"{writes} habit writes into a household keeping {KEPT} (connect, BEGIN IMMEDIATE, revise, commit "
                    "with synchronous=FULL), each followed by a read of its habits, in a temporary file",
            "write_ms": _figures(write_s), "read_ms": _figures(read_s)}


def describe_memory(result: dict) -> str:
    machine = result["machine"]
    lines = [f"Machine: {machine['cpu']}, {machine['cores']} cores, {machine['memory_gib']} GiB, "
             f"Python {machine['python']}", result["what"]]
    for name in ("write_ms", "read_ms"):
        figures = result[name]
        lines.append(f"  {name[:-3]:5}  median {figures['p50']:6.2f} ms  p95 {figures['p95']:6.2f} ms")
    return "\n".join(lines)


def _figures(seconds: list[float]) -> dict:
    cuts = statistics.quantiles(seconds, n=20, method="inclusive") if len(seconds) > 1 else [seconds[0]] * 19
    return {"p50": round(statistics.median(seconds) * 1000, 2), "p95": round(cuts[18] * 1000, 2)}
