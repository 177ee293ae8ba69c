"""Benchmarks of each stage, measured side by side in one run and reported as medians with the machine."""

from __future__ import annotations

import os
import platform
import statistics
import time
from typing import Callable

from cogplan.examples import SEED_COMMANDS
from cogplan.world import Scene

Progress = Callable[[str], None]


def machine_description() -> dict:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as handle:
            names = [line.split(":", 1)[1].strip() for line in handle if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    memory_gib = None
    try:
        memory_gib = round(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30, 1)
    except (ValueError, OSError):
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "memory_gib": memory_gib, "python": platform.python_version(),
            "system": platform.platform()}


def run_benchmarks(what: str, scene: Scene, repeats: int = 5, progress: Progress = lambda message: None) -> dict:
    """Results of the chosen benchmarks: 'language', 'planning', 'pybullet' or 'all'."""
    chosen = ("language", "planning", "pybullet") if what == "all" else (what,)
    results: dict = {"machine": machine_description(), "repeats": repeats}
    for name in chosen:
        progress(f"benchmarking {name} ...")
        results[name] = _BENCHMARKS[name](scene, repeats)
    return results


def bench_language(scene: Scene, repeats: int) -> dict:
    from cogplan.language import benchmark_parsing

    return benchmark_parsing(scene, repeats=max(repeats, 5))


def bench_planning(scene: Scene, repeats: int) -> dict:
    """Median planning time of every example command's stages, per planner, interleaved run by run."""
    from cogplan.pipeline import plan_command

    planners = ("pyperplan", "fast-downward")
    times: dict[str, list[float]] = {planner: [] for planner in planners}
    for _ in range(repeats):
        for planner in planners:
            started = time.perf_counter()
            for command in SEED_COMMANDS:
                plan_command(command, scene, planner, timeout=60)
            times[planner].append((time.perf_counter() - started) / len(SEED_COMMANDS))
    medians = {planner: round(statistics.median(samples) * 1000, 1) for planner, samples in times.items()}
    return {
        "what": "parse + plan + validate one example command (median ms per command)",
        "median_ms": medians,
        "ratio_fast_downward_to_pyperplan": round(medians["fast-downward"] / medians["pyperplan"], 2),
    }


def bench_pybullet(scene: Scene, repeats: int) -> dict:
    """The first example command end to end on the PyBullet backend: wall time, simulated time, their ratio."""
    from cogplan.pipeline import run_command

    walls, physics_walls, sims = [], [], []
    for seed in range(repeats):
        outcome = run_command(SEED_COMMANDS[0], scene, "pybullet", "pyperplan", 60, 3, 3, backend_options={"seed": seed})
        if not outcome.report.success:
            return {"error": f"run with seed {seed} failed: {outcome.report.error}"}
        walls.append(outcome.wall_time_s)
        physics_walls.append(outcome.extras.get("physics_wall_time_s", 0.0))
        sims.append(outcome.extras.get("sim_time_s", 0.0))
    wall, physics_wall, sim = (statistics.median(v) for v in (walls, physics_walls, sims))
    return {
        "what": f"cogplan run {SEED_COMMANDS[0]!r} --backend pybullet (DIRECT), seeds 0..{repeats - 1}",
        "median_wall_s": round(wall, 2),
        "max_wall_s": round(max(walls), 2),
        "median_sim_s": round(sim, 2),
        "median_physics_wall_s": round(physics_wall, 2),
        "sim_to_real_ratio_physics": round(sim / physics_wall, 1) if physics_wall else None,
        "sim_to_real_ratio_end_to_end": round(sim / wall, 1) if wall else None,
    }


_BENCHMARKS = {"language": bench_language, "planning": bench_planning, "pybullet": bench_pybullet}


def describe_results(results: dict) -> str:
    machine = results["machine"]
    lines = [f"Machine: {machine['cpu']}, {machine['cores']} cores, {machine['memory_gib']} GiB, Python {machine['python']}"]
    for name in ("language", "planning", "pybullet"):
        if name in results:
            lines.append(f"{name}:")
            for key, value in results[name].items():
                lines.append(f"  {key}: {value}")
    return "\n".join(lines)
