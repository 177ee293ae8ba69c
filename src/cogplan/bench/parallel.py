"""`cogplan bench parallel`: commands with independent parts run on PyBullet overlapped and one step at a time.

Each command runs twice in a world of its own (the same seed): its plan's steps overlapped where
they may (the default), and with `--sequential`. The figures are each command's success both ways
and its makespan ratio, parallel over sequential, in simulated seconds from the first action's
start to the last one's end; and the median ratio.
"""

from __future__ import annotations

import statistics
from typing import Callable

from cogplan.session import RunConfig, run_once

# The kitchen with its one robot: an appliance's work (heating, chilling) beside an errand that needs none of it.
KITCHEN_COMMANDS = (
    "heat the tomato in the microwave and put the red cup in the sink",
    "heat the tomato and put the blue cup on the table",
    "heat the tomato and bring me the ball",
    "heat the tomato and put the pen on the table",
    "heat the tomato and turn on the lamp",
    "heat the tomato and put the sponge in the sink",
    "chill the apple and put the red cup on the table",
    "chill the apple and put the blue book on the sofa",
    "chill the apple and put the spoon in the drawer",
    "chill the apple and put the bowl on the table",
    "chill the apple and put the red book on the coffee table",
    "chill the apple and bring me the blue cup",
)


def bench_parallel(commands: tuple[str, ...] = KITCHEN_COMMANDS, scene: str = "kitchen", seed: int = 1,
                   progress: Callable[[str], None] = lambda message: None) -> dict:
    """Each command overlapped and one step at a time; successes, makespans and their ratio."""
    rows = []
    for number, command in enumerate(commands, start=1):
        row: dict = {"command": command}
        for mode, sequential in (("parallel", False), ("sequential", True)):
            progress(f"parallel: {number}/{len(commands)} {mode}: {command}")
            config = RunConfig(scene=scene, backend="pybullet", seed=seed, sequential=sequential, keep_records=False)
            result = run_once(command, config, front_end="bench")
            row[mode] = {"success": result.success, "makespan_s": result.report.makespan_s,
                         "error": result.error.message if result.error is not None else None}
        both = row["parallel"]["makespan_s"], row["sequential"]["makespan_s"]
        row["ratio"] = round(both[0] / both[1], 3) if all(both) else None
        rows.append(row)
    ratios = [row["ratio"] for row in rows if row["ratio"] is not None]
    return {
        "scene": scene, "robots": 1, "seed": seed, "commands": rows,
        "succeeded": {mode: sum(row[mode]["success"] for row in rows) for mode in ("parallel", "sequential")},
        "median_ratio": round(statistics.median(ratios), 3) if ratios else None,
    }


def describe_parallel(result: dict) -> str:
    lines = [f"Parallel against one step at a time, {result['scene']}, {result['robots']} robot, seed {result['seed']}:"]
    for row in result["commands"]:
        par, seq = row["parallel"], row["sequential"]
        lines.append(f"  {row['ratio'] if row['ratio'] is not None else '-':>6}  "
                     f"{par['makespan_s'] or 0:6.1f} s vs {seq['makespan_s'] or 0:6.1f} s  "
                     f"{'ok' if par['success'] else 'FAILED'}/{'ok' if seq['success'] else 'FAILED'}  {row['command']}")
    done = result["succeeded"]
    lines.append(f"Succeeded: {done['parallel']}/{len(result['commands'])} overlapped, "
                 f"{done['sequential']}/{len(result['commands'])} one step at a time; "
                 f"median makespan ratio {result['median_ratio']}")
    if "machine" in result:
        lines.append(f"Machine: {result['machine']}")
    return "\n".join(lines)
