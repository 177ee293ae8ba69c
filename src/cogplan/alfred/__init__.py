"""ALFRED's household tasks in cogplan: scenes written from tasks, their goals, and batch evaluation.

An ALFRED task (one line of a JSON-lines file) names a room, its receptacles and items by
ALFRED type, the crowd's descriptions and the task's goal. Names carry over unchanged: the
object ``counter_top_1`` of a task is the scene object ``counter_top_1``; its ALFRED type
``CounterTop`` becomes a household type and words through ``domains/household/alfred.toml``.
The goal is read only to score results (goals.py), never to understand a description.

A front end for batch work: it runs each description through the session (`cogplan.session`) and may
import the world and the layers below it; nothing but the CLI and the benchmarks imports it.
"""

from cogplan.alfred.goals import TASK_TYPES, achieved, achieved_strict
from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text, write_scenes
from cogplan.alfred.tasks import read_tasks, task_slug

__all__ = [
    "TASK_TYPES",
    "achieved",
    "achieved_strict",
    "load_catalog",
    "read_tasks",
    "scene_tables",
    "scene_text",
    "task_slug",
    "write_scenes",
]
