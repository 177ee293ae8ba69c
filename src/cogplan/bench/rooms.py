"""The room `cogplan bench faults` runs in, and the commands that apply there (an ALFRED task's room among them).

Without a room option the bench runs the every-skill list (`BENCH_COMMANDS`) on the kitchen, as it
always has. With one:

- `--scene FILE|NAME`: that scene, and those of the every-skill list's commands that are understood
  and planned there from its start (on the symbolic model);
- `--generate N` (with `--seed S`, which also seeds the home): the home `cogplan scene --generate N
  --seed S` writes, and the every-skill commands that still plan there: a generated home keeps the
  kitchen's objects under their own names, so the kitchen's commands mean the same in it;
- `--alfred-task ID` (with `--tasks FILE`): the room `cogplan alfred import` writes for that ALFRED
  task, and the task's own distinct descriptions that are understood and planned there.

A room where no command applies is a usage error, named with the reasons of the commands left out.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

from cogplan.errors import CogplanError, UsageError

DEFAULT_TASKS = "../shared/alfred/train.jsonl.gz"


@dataclass(frozen=True)
class BenchRoom:
    """A scene for the bench, what it is (`kind`, `source`), its tables when it has no file, and its commands."""

    scene: Any
    kind: str  # "kitchen", "scene", "generated" or "alfred"
    source: str
    commands: tuple[str, ...]
    tables: Mapping[str, Any] | None = None
    left_out: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"name": self.scene.name, "kind": self.kind, "source": self.source, "commands": list(self.commands),
                "left_out": dict(self.left_out)}


def applicable(commands: Sequence[str], scene, planner: str = "pyperplan",
               timeout: float = 60.0) -> tuple[tuple[str, ...], dict[str, str]]:
    """The commands understood and planned in `scene` from its start, and why each other one is not."""
    from cogplan.session import plan_command

    kept: list[str] = []
    left: dict[str, str] = {}
    for command in dict.fromkeys(commands):
        try:
            plan_command(command, scene, planner, timeout)
        except CogplanError as error:
            left[command] = f"{error.kind}: {error.message}"
        else:
            kept.append(command)
    return tuple(kept), left


def find_task(tasks_file: str, wanted: str) -> dict:
    """The ALFRED task whose id (or scene file stem) is `wanted`."""
    from cogplan.alfred.tasks import iter_tasks, task_slug

    for task in iter_tasks(tasks_file):
        if wanted in (task["id"], task_slug(task["id"])):
            return task
    raise UsageError(f"no ALFRED task {wanted!r} in {tasks_file}")


def tables_scene(tables: Mapping[str, Any]):
    from pathlib import Path

    from cogplan.world.scene import scene_from_tables

    return scene_from_tables(Path(f"{tables['name']}.toml"), tables)


def bench_room(scene: str | None = None, generate: int | None = None, seed: int = 0, alfred_task: str | None = None,
               tasks_file: str | None = None, planner: str = "pyperplan", timeout: float = 60.0) -> BenchRoom:
    """The room and commands for the options given (see the module docstring); at most one room option."""
    from cogplan.bench.faults import BENCH_COMMANDS
    from cogplan.world import load_scene

    if alfred_task is not None:
        from cogplan.alfred.evaluate import distinct
        from cogplan.alfred.scenes import scene_tables

        tasks_file = tasks_file or DEFAULT_TASKS
        task = find_task(tasks_file, alfred_task)
        tables = scene_tables(task)
        room = tables_scene(tables)
        commands, left = applicable(distinct(task["descriptions"]), room, planner, timeout)
        made = BenchRoom(room, "alfred", f"{task['id']} in {tasks_file}", commands, tables, left)
        what = f"ALFRED task {task['id']}'s descriptions"
    elif generate is not None:
        from cogplan.world.generate import generate_scene_tables

        try:
            tables = generate_scene_tables(generate, seed)
        except ValueError as exc:
            raise UsageError(f"--generate {generate}: {exc}") from None
        room = tables_scene(tables)
        commands, left = applicable(BENCH_COMMANDS, room, planner, timeout)
        made = BenchRoom(room, "generated", f"cogplan scene --generate {generate} --seed {seed}", commands, tables, left)
        what = "the every-skill commands"
    elif scene is not None:
        room = load_scene(scene)
        commands, left = applicable(BENCH_COMMANDS, room, planner, timeout)
        made = BenchRoom(room, "scene", str(room.path), commands, None, left)
        what = "the every-skill commands"
    else:
        room = load_scene("kitchen")
        return BenchRoom(room, "kitchen", str(room.path), BENCH_COMMANDS)
    if not made.commands:
        reasons = "; ".join(f"{command!r}: {why}" for command, why in list(made.left_out.items())[:3])
        raise UsageError(f"none of {what} applies in {room.name} ({reasons})")
    return made
