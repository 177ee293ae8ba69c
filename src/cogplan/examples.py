"""The example commands cogplan is shown with, and the rendered tree dumps of them kept in trees/."""

from __future__ import annotations

import re
import sys
from pathlib import Path

SEED_COMMANDS = (
    "Pick up the red cup and place it on the table",
    "Clean the kitchen counter",
    "Go to the living room and find the blue book",
    "pick up the ball",
    "go to the kitchen",
)
# Commands whose trees show the household's appliances, vessels, tools and delivery.
HOUSEHOLD_COMMANDS = (
    "heat the tomato in the microwave and put it on the table",
    "wash the red cup and put it on the counter",
    "slice the tomato",
    "turn on the lamp",
    "put the apple in the bowl and put the bowl on the table",
    "bring me the apple and the ball",
    "put a cup in the sink",
    "heat the tomato in the microwave and put the red cup in the sink",  # the microwave heats while the robot goes on
)


def dump_name(command: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", command.lower()).strip("-")


DUMP_SCENE, DUMP_PLANNER = "kitchen", "pyperplan"


def example_trees(scene_name: str = DUMP_SCENE, planner: str = DUMP_PLANNER) -> dict:
    """Command → its freshly planned and compiled tree, for every example command."""
    from cogplan.session import plan_command
    from cogplan.world import load_scene

    scene = load_scene(scene_name)
    return {command: plan_command(command, scene, planner, timeout=60).tree()
            for command in SEED_COMMANDS + HOUSEHOLD_COMMANDS}


def render_example_trees(scene_name: str = DUMP_SCENE, planner: str = DUMP_PLANNER) -> dict[str, str]:
    """File name → content of every dump: a unicode text, a DOT file and BehaviorTree.CPP XML per example command."""
    from cogplan.trees import render_tree

    files = {}
    for command, tree in example_trees(scene_name, planner).items():
        header = f"# cogplan tree \"{command}\" (scene {scene_name}, planner {planner})\n"
        files[f"{dump_name(command)}.txt"] = header + str(render_tree(tree, "unicode")).rstrip("\n") + "\n"
        files[f"{dump_name(command)}.dot"] = str(render_tree(tree, "dot")).rstrip("\n") + "\n"
        files[f"{dump_name(command)}.xml"] = str(render_tree(tree, "btcpp")).rstrip("\n") + "\n"
    return files


def write_example_trees(directory: Path) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for name, content in render_example_trees().items():
        path = directory / name
        path.write_text(content)
        written.append(path)
    return written


if __name__ == "__main__":
    for path in write_example_trees(Path(sys.argv[1] if len(sys.argv) > 1 else "trees")):
        print(path)
