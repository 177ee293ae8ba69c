"""`cogplan bench faults`: household commands run over seeded episodes with faults injected, and how often they succeed.

Episode k runs command k mod len(commands) of `BENCH_COMMANDS` with seed `seed + k`, so the faults
it arms (and the world's start) are the same on every machine and in every worker. Its faults are
drawn as `cogplan run --inject … --seed S` draws them: each kind given a chance is armed with
that chance by a RNG seeded from the episode's seed; an armed kind is staged at its first moment
(backends/pybullet/faults.py), if the run comes to one. A kind is *in reach* of a command when the
command's plan, found from the scene's start, holds that kind's moment (`kinds_in_reach`); the
per-fault table counts a kind's armed episodes only where it is in reach (or was staged after
all, on a replanned path), so a kind that cannot arise in a command is not counted against it.
`recovery=False` runs with one attempt per step, no recovery branches and no replanning, to show
what the tree's recovery is worth.

Each episode is data: `episode_specs` makes the specs, `run_episode(spec)` runs one anywhere (this
process, a worker, a cluster) and returns a dict of JSON values, and `summarize` sums them up.
"""

from __future__ import annotations

import functools
import statistics
import time
from collections import Counter
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

SEED_COMMAND = "Pick up the red cup and place it on the table"

# One command for each skill of the household domain on the kitchen scene, the skills each
# plan uses beside navigate (tests/bench/test_faults.py checks that every declared skill is used).
BENCH_COMMANDS = (
    SEED_COMMAND,  # pick, place
    "take the apple out of the fridge and put it on the counter",  # open, take-out, close
    "put the apple in the bowl and put the bowl on the table",  # put-in-vessel, pick of a vessel
    "put the tomato in the bowl and then put the tomato on the table",  # take-from-vessel
    "wash the red cup and put it on the counter",  # put-in, rinse
    "clean the kitchen counter",  # clean with the sponge
    "heat the tomato in the microwave and put it on the table",  # heat
    "cool the tomato",  # cool, in the fridge
    "slice the tomato",  # slice with the knife
    "turn on the lamp and then turn it off",  # switch-on, switch-off
    "go to the living room and find the blue book",  # find
    "bring me the apple and the ball",  # hand-over
)

GRASPS = ("pick", "take-out", "take-from-vessel")  # skills after which the hand holds an item
RELEASES = ("place", "put-in", "put-in-vessel", "hand-over")


def kinds_in_reach(skills: Sequence[str]) -> tuple[str, ...]:
    """The fault kinds whose moment (faults.py's table) a plan's skills, in order, hold."""
    kinds = set()
    holding = False
    for index, skill in enumerate(skills):
        if skill in GRASPS:
            holding = True
        elif skill in RELEASES:
            holding = False
        if skill == "navigate":
            kinds.add("nav-blocked")
            if holding:
                kinds.add("grasp-slip")
        if skill == "pick":
            kinds.update(("grasp-miss", "object-moved", "knocked-to-floor"))
        if skill == "find":
            kinds.add("perception-miss")
        if skill == "open" and index + 1 < len(skills) and skills[index + 1] != "close":
            kinds.add("door-closed")
    return tuple(sorted(kinds))


def command_reach(command: str, scene, planner: str, timeout: float) -> tuple[str, ...]:
    """The fault kinds in reach of a command: its plan on the symbolic model from the scene's start."""
    from cogplan.session import plan_command

    plan = plan_command(command, scene, planner, timeout)
    return kinds_in_reach([scene.domain.skill_for(action.name) for action in plan.actions])


def episode_specs(
    scene: str | Mapping, chances: Mapping[str, float], episodes: int, seed: int = 0, recovery: bool = True,
    planner: str = "pyperplan", timeout: float = 60.0, commands: Sequence[str] = BENCH_COMMANDS, robots: int = 1,
) -> list[dict]:
    """What `run_episode` is given for each episode; `scene` is a scene's name or path, or
    {"name": …, "tables": …} with a scene file's tables."""
    return [{"episode": k, "command": commands[k % len(commands)], "scene": scene, "seed": seed + k, "robots": robots,
             "chances": dict(chances), "recovery": recovery, "planner": planner, "timeout": timeout}
            for k in range(episodes)]


def run_episode(spec: Mapping) -> dict:
    """Run one episode on the PyBullet backend: what happened, as JSON values (the same wherever it runs)."""
    from cogplan.errors import CogplanError
    from cogplan.session import RunConfig, Session

    started = time.monotonic()
    result = {"episode": spec["episode"], "command": spec["command"], "seed": spec["seed"], "success": False,
              "retries": 0, "replans": 0, "armed": [], "faults": [], "reason": None, "message": None,
              "incidents": []}
    recovery = spec["recovery"]
    retries, max_replans = (3, 3) if recovery else (1, 0)
    config = RunConfig(backend="pybullet", planner=spec["planner"], timeout=spec["timeout"], retries=retries,
                       max_replans=max_replans, recovery=recovery, seed=spec["seed"],
                       faults=tuple(f"{kind}={chance}" for kind, chance in spec["chances"].items()), keep_records=False,
                       robots=spec.get("robots", 1))
    try:
        session = Session(config, _scene(spec["scene"]), front_end="bench")
    except CogplanError as error:
        result.update(reason=error.kind, message=error.message)
    else:
        try:
            outcome = session.run(spec["command"])
            faults = session.backend.faults if session.started else None
            armed = sorted(faults.armed) if faults is not None else []
            staged = list(faults.staged) if faults is not None else []
        finally:
            session.close()
        report, error = outcome.report, outcome.error
        if not outcome.understood:
            result.update(reason=error.kind, message=error.message)
        else:
            result.update(success=bool(report.success), retries=report.retries, replans=report.replans, armed=armed,
                          faults=staged, incidents=list(report.incidents),
                          reason=None if report.success else (error.kind if error else "unknown"),
                          message=None if report.success or error is None else error.message)
    result["wall_s"] = round(time.monotonic() - started, 3)
    return result


def lost_episode(spec: Mapping, message: str) -> dict:
    """The result of an episode no worker could finish."""
    return {"episode": spec["episode"], "command": spec["command"], "seed": spec["seed"], "success": False,
            "retries": 0, "replans": 0, "armed": [], "faults": [], "reason": "worker_lost", "message": message,
            "incidents": [], "wall_s": 0.0}


@functools.lru_cache(maxsize=8)
def _scene_named(name: str):
    from cogplan.world import load_scene

    return load_scene(name)


def _scene(scene: str | Mapping):
    if isinstance(scene, str):
        return _scene_named(scene)
    from cogplan.world.scene import scene_from_tables

    return scene_from_tables(Path(f"{scene['name']}.toml"), scene["tables"])


def bench_faults(
    scene,
    chances: Mapping[str, float],
    episodes: int,
    seed: int = 0,
    recovery: bool = True,
    planner: str = "pyperplan",
    timeout: float = 60.0,
    workers: int = 1,
    commands: Sequence[str] = BENCH_COMMANDS,
    on_episode: Callable[[dict, int, int], None] | None = None,
    cluster: str | None = None,
    tables: Mapping | None = None,
    room: Mapping | None = None,
    robots: int = 1,
) -> dict:
    """Run the episodes over `workers` processes, or as Ray tasks on `cluster` (cogplan.cluster's address;
    `workers` is then a local Ray's CPUs); the summary `cogplan bench faults --json` prints. A scene with no
    file (a generated home, an ALFRED room) is given by its `tables`, which travel with each episode; `room`
    (bench/rooms.py's description of the scene and its commands) is put in the summary as it is.

    Ctrl-C stops the run: the summary then holds the episodes that came back, with `interrupted`.
    """
    from cogplan.pool import run_specs

    started = time.monotonic()
    used = list(dict.fromkeys(commands[k % len(commands)] for k in range(min(episodes, len(commands)))))
    reach = {command: command_reach(command, scene, planner, timeout) for command in used}
    if tables is not None:
        specs = episode_specs({"name": scene.name, "tables": dict(tables)}, chances, episodes, seed, recovery, planner,
                              timeout, commands, robots)
    if cluster is None:
        if tables is None:
            specs = episode_specs(str(scene.path), chances, episodes, seed, recovery, planner, timeout, commands, robots)
        runs = run_specs(run_episode, specs, workers, lost_episode)
    else:  # the scene travels with each episode: the cluster's nodes share no files with this one
        import tomllib

        from cogplan.cluster import run_on_cluster

        if tables is None:
            carried = {"name": scene.name, "tables": tomllib.loads(scene.path.read_text(encoding="utf-8"))}
            specs = episode_specs(carried, chances, episodes, seed, recovery, planner, timeout, commands, robots)
        runs = run_on_cluster(run_episode, specs, cluster, num_cpus=workers, lost=lost_episode)
    results: list[dict] = []
    interrupted = False
    try:
        for _, result in runs:
            results.append(result)
            if on_episode is not None:
                on_episode(result, len(results), episodes)
    except KeyboardInterrupt:
        interrupted = True
    summary = summarize(results, reach)
    return {"scene": scene.name, "robots": robots, "room": dict(room) if room is not None else None, "commands": used, "episodes": len(results), "asked": episodes, "seed": seed, "inject": dict(chances),
            "recovery": recovery, "planner": planner, "workers": workers, "cluster": cluster, "interrupted": interrupted,
            "wall_time_s": round(time.monotonic() - started, 1), **summary}


def summarize(results: Iterable[dict], reach: Mapping[str, Sequence[str]]) -> dict:
    """Overall figures, a row per command and a row per fault kind, from episode results in any order."""
    results = sorted(results, key=lambda r: r["episode"])
    count = len(results)
    per_command: dict[str, dict] = {}
    for command in reach:
        rows = [r for r in results if r["command"] == command]
        per_command[command] = {
            "episodes": len(rows), "succeeded": sum(r["success"] for r in rows),
            "success_rate": round(sum(r["success"] for r in rows) / len(rows), 3) if rows else None,
            "retries": sum(r["retries"] for r in rows), "replans": sum(r["replans"] for r in rows),
            "failures": dict(Counter(r["reason"] for r in rows if not r["success"])),
            "in_reach": list(reach[command]),
        }
    per_fault: dict[str, dict] = {}
    for kind in sorted({kind for r in results for kind in (*r["armed"], *r["faults"])}):
        armed = [r for r in results if kind in r["faults"] or (kind in r["armed"] and kind in reach.get(r["command"], ()))]
        staged = [r for r in results if kind in r["faults"]]
        per_fault[kind] = {"armed": len(armed), "staged": len(staged), "succeeded": sum(r["success"] for r in staged)}
    calm = [r for r in results if not r["faults"]]

    def mean(key: str) -> float:
        return round(statistics.fmean(r[key] for r in results), 3) if results else 0.0

    return {
        "success_rate": round(sum(r["success"] for r in results) / count, 3) if count else None,
        "succeeded": sum(r["success"] for r in results),
        "mean_retries": mean("retries"), "mean_replans": mean("replans"), "mean_wall_s": mean("wall_s"),
        "faults_staged": dict(Counter(kind for r in results for kind in r["faults"])),
        "failures": dict(Counter(r["reason"] for r in results if not r["success"])),
        "per_command": per_command, "per_fault": per_fault,
        "without_faults": {"episodes": len(calm), "succeeded": sum(r["success"] for r in calm)},
        "episodes_detail": results,
    }


def describe_fault_bench(summary: dict) -> str:
    rate = "n/a" if summary["success_rate"] is None else f"{summary['success_rate']:.2f}"
    lines = [f"{summary['episodes']} episode(s) of {len(summary['commands'])} command(s) in {summary['scene']}"
             f"{' with ' + str(summary['robots']) + ' robots' if summary.get('robots', 1) > 1 else ''} from seed {summary['seed']}"
             f"{' (interrupted)' if summary['interrupted'] else ''}, faults {summary['inject'] or 'none'}, "
             f"recovery {'on' if summary['recovery'] else 'off'}, {summary['workers']} worker(s)",
             f"  success rate {rate}, mean retries {summary['mean_retries']:.2f}, mean replans "
             f"{summary['mean_replans']:.2f}, mean episode {summary['mean_wall_s']:.1f} s, "
             f"{summary['wall_time_s']:.0f} s in all",
             f"  faults staged: {summary['faults_staged'] or 'none'}"]
    if summary["failures"]:
        lines.append("  failures: " + ", ".join(f"{k} ×{v}" for k, v in summary["failures"].items()))
    lines.append("")
    lines.append(f"  {'command':58s} {'eps':>4s} {'ok':>4s} {'rate':>5s} {'retr':>5s} {'repl':>5s}  failures")
    for command, row in summary["per_command"].items():
        rate = "  -  " if row["success_rate"] is None else f"{row['success_rate']:5.2f}"
        failures = ", ".join(f"{k} ×{v}" for k, v in row["failures"].items()) or "-"
        lines.append(f"  {command[:58]:58s} {row['episodes']:4d} {row['succeeded']:4d} {rate} "
                     f"{row['retries']:5d} {row['replans']:5d}  {failures}")
    lines.append("")
    lines.append(f"  {'fault':18s} {'armed':>6s} {'staged':>6s} {'succeeded':>9s}")
    for kind, row in summary["per_fault"].items():
        lines.append(f"  {kind:18s} {row['armed']:6d} {row['staged']:6d} {row['succeeded']:9d}")
    calm = summary["without_faults"]
    lines.append(f"  {'(none staged)':18s} {'':6s} {calm['episodes']:6d} {calm['succeeded']:9d}")
    return "\n".join(lines)
