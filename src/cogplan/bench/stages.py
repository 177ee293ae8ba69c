"""Benchmarks of each stage, measured side by side in one run and reported as medians with the machine."""

from __future__ import annotations

import statistics
import time
from pathlib import Path
from typing import Callable

from cogplan.bench.machine import machine_description
from cogplan.examples import SEED_COMMANDS
from cogplan.world import Scene

Progress = Callable[[str], None]


def run_benchmarks(what: str, scene: Scene, repeats: int = 5, progress: Progress = lambda message: None) -> dict:
    """Results of the chosen benchmarks: 'language', 'planning', 'pybullet' or 'all'."""
    chosen = ("language", "planning", "pybullet") if what == "all" else (what,)
    results: dict = {"machine": machine_description(), "repeats": repeats}
    for name in chosen:
        progress(f"benchmarking {name} ...")
        results[name] = _BENCHMARKS[name](scene, repeats)
    return results


def bench_language(scene: Scene, repeats: int) -> dict:
    from cogplan.bench.parsing import benchmark_parsing

    return benchmark_parsing(scene, repeats=max(repeats, 5))


def bench_planning(scene: Scene, repeats: int) -> dict:
    """Median planning time of every example command's stages, per planner, interleaved run by run."""
    from cogplan.session import plan_command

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


PYBULLET_COMMANDS = (
    "Pick up the red cup and place it on the table",
    "Clean the kitchen counter",
    "grab the apple",
    "put the spoon in the sink",
    "bring me the red book",
)


def bench_pybullet(scene: Scene, repeats: int, commands=PYBULLET_COMMANDS) -> dict:
    """Each command end to end on the PyBullet backend with seeds 0..repeats-1, interleaved seed by seed.

    Reported per command and over all runs: simulated time over the wall time spent stepping the
    physics (physics ratio), over the whole run's wall time (end to end), and how many runs succeeded.
    A failed run's ratios count too: its physics ran all the same.
    """
    from cogplan.session import RunConfig, run_once, understand

    understand(commands[0], scene)  # warm-up: the language model loaded
    runs: dict[str, list[dict]] = {command: [] for command in commands}
    for seed in range(repeats):
        for command in commands:
            config = RunConfig(backend="pybullet", planner="pyperplan", seed=seed, keep_records=False)
            outcome = run_once(command, config, scene, front_end="bench")
            sim = outcome.figures.get("sim_time_s", 0.0)
            physics = outcome.figures.get("physics_wall_time_s", 0.0)
            runs[command].append({"success": outcome.report.success, "sim": sim, "wall": outcome.wall_time_s,
                                  "physics": sim / physics if physics else 0.0, "end_to_end": sim / outcome.wall_time_s})

    def summary(done: list[dict]) -> dict:
        return {
            "runs": len(done),
            "succeeded": sum(run["success"] for run in done),
            "median_sim_s": round(statistics.median(run["sim"] for run in done), 1),
            "median_wall_s": round(statistics.median(run["wall"] for run in done), 2),
            "sim_to_real_ratio_physics": round(statistics.median(run["physics"] for run in done), 1),
            "sim_to_real_ratio_end_to_end": round(statistics.median(run["end_to_end"] for run in done), 1),
        }

    return {
        "what": f"cogplan run COMMAND --backend pybullet (DIRECT), {len(commands)} commands, seeds 0..{repeats - 1}; "
                "ratios are simulated time over wall time, medians of the runs",
        **summary([run for done in runs.values() for run in done]),
        "commands": {command: summary(done) for command, done in runs.items()},
    }


SCALE_COMMAND = "put the red cup on the table"
SCALE_SIZES = (20, 50, 100, 200, 500, 1000)
SCALE_LIMIT_S = 30.0


def bench_scale(scene: Scene, repeats: int, sizes=SCALE_SIZES, limit_s: float = SCALE_LIMIT_S, seed: int = 0,
                progress: Progress = lambda message: None) -> dict:
    """Planning time of SCALE_COMMAND's goal against scene size, with and without relevance pruning.

    Each size is a generated scene (world/generate.py); the command is understood once, then its goal
    stages are planned from the scene's start, pruned and unpruned in turn, `repeats` times each. The
    unpruned time is None from the first size where it passes `limit_s`. `scene` is not used: the
    scenes are generated.
    """
    import tempfile

    from cogplan.errors import PlanningTimeout
    from cogplan.planning import domain_shape, plan_for_goals, relevant_objects
    from cogplan.world import load_scene
    from cogplan.session import understand
    from cogplan.world.generate import write_generated_scene

    points = []
    unpruned_too = True
    with tempfile.TemporaryDirectory(prefix="cogplan-scale-") as folder:
        for size in sizes:
            world = load_scene(write_generated_scene(size, seed, Path(folder) / f"scale-{size}.toml"))
            stages = understand(SCALE_COMMAND, world).goals.cumulative()
            progress(f"scale: {size} objects ...")

            def plan(prune: bool, limit: float) -> float:
                started = time.perf_counter()
                for goals in stages:
                    plan_for_goals(world, world.initial_state, goals, timeout=limit, prune=prune)
                return time.perf_counter() - started

            if not points:
                plan(True, limit_s)  # warm-up: the domain read, the engines loaded
            pruned, unpruned = [], []
            for _ in range(repeats):
                pruned.append(plan(True, limit_s))
                if unpruned_too:
                    try:
                        unpruned.append(plan(False, limit_s))
                    except PlanningTimeout:
                        unpruned_too = False
                    else:
                        unpruned_too = unpruned[-1] <= limit_s
            kept = max(len(relevant_objects(domain_shape(world), world, world.initial_state, g)) for g in stages)
            points.append({
                "objects": len(world.objects),
                "pruned_s": round(statistics.median(pruned), 3),
                "unpruned_s": round(statistics.median(unpruned), 3) if unpruned_too and unpruned else None,
                "kept_objects": kept,
            })
    return {"what": f"plan {SCALE_COMMAND!r} on generated scenes (seed {seed}), median of {repeats} (s); "
                    f"unpruned null past {limit_s:g} s",
            "command": SCALE_COMMAND, "planner": "pyperplan", "time_limit_s": limit_s, "points": points}


def plot_scale(result: dict, path: str | Path, machine: dict | None = None) -> Path:
    """A PNG of planning time against scene size, pruned and unpruned, on log axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, NullFormatter

    points = result["points"]
    figure, axes = plt.subplots(figsize=(7.5, 5.0), dpi=120)
    objects = [p["objects"] for p in points]
    axes.plot(objects, [p["pruned_s"] for p in points], "o-", color="#1f77b4", linewidth=2, label="with relevance pruning (objects kept)")
    timed = [p for p in points if p["unpruned_s"] is not None]
    axes.plot([p["objects"] for p in timed], [p["unpruned_s"] for p in timed], "s--", color="#d62728", linewidth=2,
              label="without pruning")
    beyond = [p["objects"] for p in points if p["unpruned_s"] is None]
    if beyond:
        axes.plot(beyond, [result["time_limit_s"]] * len(beyond), "x", color="#d62728", markersize=10, mew=2,
                  label=f"without pruning: over {result['time_limit_s']:g} s")
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_ylim(bottom=min(p["pruned_s"] for p in points) * 0.7)  # room for the labels under the lowest points
    axes.set_xticks(objects)
    axes.set_xticklabels([str(n) for n in objects])
    axes.xaxis.set_minor_formatter(NullFormatter())
    axes.yaxis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    # Of the minor ticks only 2 and 5 of each decade are labelled, so the labels do not run together.
    axes.yaxis.set_minor_formatter(FuncFormatter(lambda value, _: f"{value:g}" if f"{value:.0e}"[0] in "25" else ""))
    for point in points:
        if "kept_objects" in point:
            axes.annotate(f"{point['kept_objects']} kept", (point["objects"], point["pruned_s"]), textcoords="offset points",
                          xytext=(0, -14), ha="center", fontsize=7, color="#1f77b4")
    axes.set_xlabel("objects in the scene (generated household scenes)")
    axes.set_ylabel("planning time, median (s)")
    axes.set_title(f"cogplan: planning \"{result['command']}\" ({result['planner']})")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, fontsize=8, frameon=False)
    if machine:
        figure.text(0.99, 0.01, f"{machine['cpu']}, {machine['cores']} cores", ha="right", va="bottom", fontsize=7, color="grey")
    figure.tight_layout()
    path = Path(path)
    figure.savefig(path)
    plt.close(figure)
    return path


def bench_shell(scene: Scene, repeats: int) -> dict:
    """In one `cogplan shell` session on the symbolic backend, after warm-up: understand, plan and compile each
    example command from the session's state (median ms per command); nothing is executed."""
    from cogplan.session import RunConfig, Session

    session = Session(RunConfig(backend="symbolic", keep_records=False), scene, front_end="bench")
    try:
        session.warm_up()
        for command in SEED_COMMANDS:  # warm-up: the parser's and planner's caches
            session.plan(command).tree()
        times: dict[str, list[float]] = {command: [] for command in SEED_COMMANDS}
        for _ in range(repeats):
            for command in SEED_COMMANDS:
                started = time.perf_counter()
                session.plan(command).tree()
                times[command].append(time.perf_counter() - started)
    finally:
        session.close()
    medians = {command: round(statistics.median(samples) * 1000, 1) for command, samples in times.items()}
    return {"what": "understand + plan + compile each example command in one session, symbolic (median ms)",
            "median_ms": medians, "median_of_medians_ms": round(statistics.median(medians.values()), 1)}


_BENCHMARKS = {"language": bench_language, "planning": bench_planning, "pybullet": bench_pybullet, "scale": bench_scale,
               "shell": bench_shell}


def describe_results(results: dict) -> str:
    machine = results["machine"]
    lines = [f"Machine: {machine['cpu']}, {machine['cores']} cores, {machine['memory_gib']} GiB, Python {machine['python']}"]
    for name in ("language", "planning", "pybullet", "shell"):
        if name in results:
            lines.append(f"{name}:")
            for key, value in results[name].items():
                if key != "commands":
                    lines.append(f"  {key}: {value}")
            for command, row in results[name].get("commands", {}).items():
                lines.append(f"  {command!r}: {row['succeeded']}/{row['runs']} succeeded, physics "
                             f"{row['sim_to_real_ratio_physics']}x, end to end {row['sim_to_real_ratio_end_to_end']}x, "
                             f"{row['median_sim_s']} s simulated")
    if "points" in results:
        lines.append(f"scale: {results['what']}")
        lines.append(f"  {'objects':>8} {'pruned s':>9} {'unpruned s':>11} {'kept':>5}")
        for point in results["points"]:
            unpruned = "-" if point["unpruned_s"] is None else f"{point['unpruned_s']:.3f}"
            lines.append(f"  {point['objects']:>8} {point['pruned_s']:>9.3f} {unpruned:>11} {point['kept_objects']:>5}")
    if "plot" in results:
        lines.append(f"plot: {results['plot']}")
    return "\n".join(lines)
