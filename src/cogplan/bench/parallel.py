"""`cogplan bench parallel`: commands with independent parts run overlapped and one step at a time.

Each command runs twice in a world of its own (the same seed): its plan's steps overlapped where
they may (the default), and with `--sequential`. The figures are each command's success both ways
and its makespan ratio, parallel over sequential, in simulated seconds from the first action's
start to the last one's end; and the median ratio, by group: the kitchen with its one robot (an
appliance's work overlapping the robot's) and with two, a generated home with two, and the
warehouse's hub with three robots standing in for forklifts, all on PyBullet.
"""

from __future__ import annotations

import statistics
from typing import Callable

from cogplan.errors import UsageError
from cogplan.session import RunConfig, run_once

# The kitchen with its one robot: an appliance's work (heating, chilling) beside an errand that needs none of it
# (each errand one the kitchen's start leaves to do).
KITCHEN_COMMANDS = (
    "heat the tomato in the microwave and put the red cup in the sink",
    "heat the tomato and put the blue cup on the counter",
    "heat the tomato and bring me the ball",
    "heat the tomato and put the pen on the table",
    "heat the tomato and turn on the lamp",
    "heat the tomato and put the sponge on the table",
    "chill the apple and put the red cup on the table",
    "chill the apple and put the blue book on the sofa",
    "chill the apple and put the spoon on the table",
    "chill the apple and put the bowl on the table",
    "chill the apple and put the red book on the table",
    "chill the apple and bring me the blue cup",
)


# Two robots in the kitchen, both starting in it: two errands that share no item.
KITCHEN_PAIRS = (
    "put the red cup on the table and the blue book on the sofa",
    "put the blue cup on the counter and the red book on the bookshelf",
    "put the bowl on the table and the ball on the coffee table",
    "bring me the apple and put the pen on the sofa",
    "put the tomato on the table and the red book on the sofa",
    "heat the tomato and put the blue book on the coffee table",
    "chill the apple and put the ball on the table",
    "put the red cup in the sink and the pen on the bookshelf",
    "put the spoon on the table and the blue book on the coffee table",
    "put the blue cup in the sink and the ball on the bookshelf",
    "put the red book on the table and the bowl on the sofa",
    "turn on the lamp and put the red cup on the table",
)
HOME = (40, 3)  # cogplan scene --generate 40 --seed 3: the kitchen, the living room and a bedroom
HOME_PAIRS = (
    "put the orange carrot on the table and the red book on the sofa",
    "put the brown glove on the sofa and the red cup on the table",
    "put the white vase on the coffee table and the pen on the counter",
    "put the blue book on the table and the orange carrot on the counter",
    "put the ball on the table and the brown glove on the coffee table",
    "put the bowl on the table and the red book on the bookshelf",
)
# The hub's three robots, each starting at a rack with two crates; the shortest command first.
HUB_COMMANDS = (
    "take the blue crate, the yellow crate and the black crate to dock 2",
    "take the red crate to dock 1, the green crate to dock 2 and the white crate to dock 1",
    "take the red crate, the blue crate and the green crate to dock 1 and the yellow crate, the white crate and "
    "the black crate to dock 2",
    "wrap the green crate and take the red crate and the white crate to dock 1",
    "take the red crate to rack b, the yellow crate to rack c and the black crate to rack a",
    "take every crate to dock 2",
)
GROUPS = ("kitchen-1", "kitchen-2", "home-2", "hub-3")


def bench_parallel(groups: tuple[str, ...] = GROUPS, seed: int = 1,
                   progress: Callable[[str], None] = lambda message: None, limit: int | None = None) -> dict:
    """Each group's commands (its first `limit`, if given) overlapped and one step at a time; successes,
    makespans and their ratios."""
    import tempfile

    results = []
    with tempfile.TemporaryDirectory(prefix="cogplan-parallel-") as folder:
        for group in groups:
            scene, robots, commands, backend = group_world(group, folder, limit)
            results.append(_bench_group(group, scene, robots, commands, backend, seed, progress))
    return {"seed": seed, "groups": results}


def group_world(group: str, folder: str, limit: int | None = None) -> tuple[str, int, tuple[str, ...], str]:
    """A group's scene (written into `folder` when generated), robots, commands (its first `limit`, if
    given) and backend."""
    if group not in GROUPS:
        raise UsageError(f"no benchmark group {group!r}; the groups are {', '.join(GROUPS)}")
    scene, robots, commands, backend = _group_world(group, folder)
    return scene, robots, commands[:limit] if limit is not None else commands, backend


def _group_world(group: str, folder: str) -> tuple[str, int, tuple[str, ...], str]:
    if group == "kitchen-1":
        return "kitchen", 1, KITCHEN_COMMANDS, "pybullet"
    if group == "kitchen-2":
        return "kitchen", 2, KITCHEN_PAIRS, "pybullet"
    if group == "home-2":
        from pathlib import Path

        from cogplan.world.generate import write_generated_scene

        path = write_generated_scene(*HOME, Path(folder) / "home.toml")
        return str(path), 2, HOME_PAIRS, "pybullet"
    return "hub", 3, HUB_COMMANDS, "pybullet"


def _bench_group(group, scene, robots, commands, backend, seed, progress) -> dict:
    rows = []
    for number, command in enumerate(commands, start=1):
        row: dict = {"command": command}
        for mode, sequential in (("parallel", False), ("sequential", True)):
            progress(f"parallel: {group} {number}/{len(commands)} {mode}: {command}")
            result = _run(command, scene, robots, backend, seed, sequential)
            row[mode] = {"success": result.success, "makespan_s": result.report.makespan_s,
                         "error": result.error.message if result.error is not None else None}
        both = row["parallel"]["makespan_s"], row["sequential"]["makespan_s"]
        row["ratio"] = round(both[0] / both[1], 3) if all(both) else None
        rows.append(row)
    ratios = [row["ratio"] for row in rows if row["ratio"] is not None]
    return {
        "group": group, "scene": scene if not scene.endswith(".toml") else f"cogplan scene --generate {HOME[0]} "
        f"--seed {HOME[1]}", "robots": robots, "backend": backend, "commands": rows,
        "succeeded": {mode: sum(row[mode]["success"] for row in rows) for mode in ("parallel", "sequential")},
        "median_ratio": round(statistics.median(ratios), 3) if ratios else None,
    }


def _run(command: str, scene: str, robots: int, backend: str, seed: int, sequential: bool):
    config = RunConfig(scene=scene, backend=backend, seed=seed, sequential=sequential, keep_records=False,
                       robots=robots)
    return run_once(command, config, front_end="bench")


def describe_parallel(result: dict) -> str:
    return "\n\n".join(describe_group(group) for group in result["groups"]) + (
        f"\nMachine: {result['machine']}" if "machine" in result else "")


def describe_group(result: dict) -> str:
    lines = [f"{result['group']}: {result['scene']}, {result['robots']} robot(s), {result['backend']}, "
             "overlapped against one step at a time:"]
    for row in result["commands"]:
        par, seq = row["parallel"], row["sequential"]
        lines.append(f"  {row['ratio'] if row['ratio'] is not None else '-':>6}  "
                     f"{par['makespan_s'] or 0:6.1f} s vs {seq['makespan_s'] or 0:6.1f} s  "
                     f"{'ok' if par['success'] else 'FAILED'}/{'ok' if seq['success'] else 'FAILED'}  {row['command']}")
    done = result["succeeded"]
    lines.append(f"Succeeded: {done['parallel']}/{len(result['commands'])} overlapped, "
                 f"{done['sequential']}/{len(result['commands'])} one step at a time; "
                 f"median makespan ratio {result['median_ratio']}")
    return "\n".join(lines)
