"""`cogplan bench faults`: the seed command run over seeded episodes with faults injected, and how often it succeeds.

Episode k runs with seed `seed + k`, so the faults each one arms (and the world's start) are the
same on every machine; `recovery=False` runs them with one attempt per step, no recovery branches
and no replanning, to show what the tree's recovery is worth.
"""

from __future__ import annotations

import statistics
import time
from collections import Counter
from typing import Callable, Mapping

SEED_COMMAND = "Pick up the red cup and place it on the table"


def bench_faults(
    scene,
    chances: Mapping[str, float],
    episodes: int,
    seed: int = 0,
    recovery: bool = True,
    planner: str = "pyperplan",
    timeout: float = 60.0,
    command: str = SEED_COMMAND,
    on_episode: Callable[[dict, int, int], None] | None = None,
) -> dict:
    """Run the episodes on the PyBullet backend; the summary `cogplan bench faults --json` prints."""
    from cogplan.backends import create_backend
    from cogplan.pipeline import execute_understanding, understand

    understanding = understand(command, scene)
    retries, max_replans = (3, 3) if recovery else (1, 0)
    results = []
    for k in range(episodes):
        started = time.monotonic()
        backend = create_backend("pybullet", scene, seed=seed + k, faults=dict(chances))
        try:
            report = execute_understanding(understanding, scene, backend, planner, timeout, retries, max_replans,
                                           scene.initial_state, recover=recovery)
            staged = list(backend.faults.staged) if backend.faults is not None else []
        finally:
            backend.close()
        result = {
            "seed": seed + k, "success": report.success, "retries": report.retries, "replans": report.replans,
            "faults": staged, "wall_s": round(time.monotonic() - started, 3),
            "reason": None if report.success else (report.error.kind if report.error else "unknown"),
        }
        results.append(result)
        if on_episode is not None:
            on_episode(result, k + 1, episodes)
    failures = Counter(r["reason"] for r in results if not r["success"])
    return {
        "command": command, "episodes": episodes, "seed": seed, "inject": dict(chances), "recovery": recovery,
        "success_rate": round(sum(r["success"] for r in results) / max(episodes, 1), 3),
        "mean_retries": round(statistics.fmean(r["retries"] for r in results), 3) if results else 0.0,
        "mean_replans": round(statistics.fmean(r["replans"] for r in results), 3) if results else 0.0,
        "mean_wall_s": round(statistics.fmean(r["wall_s"] for r in results), 3) if results else 0.0,
        "faults_staged": dict(Counter(f for r in results for f in r["faults"])),
        "failures": dict(failures), "episodes_detail": results,
    }


def describe_fault_bench(summary: dict) -> str:
    lines = [f"{summary['command']!r}: {summary['episodes']} episode(s) from seed {summary['seed']}, "
             f"faults {summary['inject'] or 'none'}, recovery {'on' if summary['recovery'] else 'off'}",
             f"  success rate {summary['success_rate']:.2f}, mean retries {summary['mean_retries']:.2f}, "
             f"mean replans {summary['mean_replans']:.2f}, mean wall {summary['mean_wall_s']:.1f} s",
             f"  faults staged: {summary['faults_staged'] or 'none'}"]
    if summary["failures"]:
        lines.append("  failures: " + ", ".join(f"{k} ×{v}" for k, v in summary["failures"].items()))
    return "\n".join(lines)
