"""Reading ALFRED task files (JSON lines, optionally gzipped); a bad file is a UsageError naming the line."""

from __future__ import annotations

import gzip
import json
import zlib
from pathlib import Path
from typing import Iterator

from cogplan.errors import UsageError

# What every task line must hold, and the type of each.
_REQUIRED = {"id": str, "room": str, "receptacles": list, "items": list, "descriptions": list}


def task_slug(task_id: str) -> str:
    """The file stem of a task's scene: its id with '/' replaced by '__'."""
    return task_id.replace("/", "__")


def read_tasks(path: str | Path, limit: int | None = None) -> list[dict]:
    """The first `limit` tasks of a file (all without a limit), each checked for the fields a scene needs."""
    return list(iter_tasks(path, limit))


def iter_tasks(path: str | Path, limit: int | None = None) -> Iterator[dict]:
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"task file {path} does not exist")
    opener = gzip.open if path.name.endswith(".gz") else open
    count = 0
    try:
        with opener(path, "rt", encoding="utf-8") as lines:
            for number, line in enumerate(lines, start=1):
                if limit is not None and count >= limit:
                    return
                if not line.strip():
                    continue
                yield _checked(json_line(line, path, number), path, number)
                count += 1
    except (OSError, EOFError, zlib.error, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read task file {path}: {exc}") from exc


def json_line(line: str, path: Path, number: int):
    try:
        return json.loads(line)
    except json.JSONDecodeError as exc:
        raise UsageError(f"{path} line {number} is not JSON: {exc.msg} (column {exc.colno})") from None


def _checked(task, path: Path, number: int) -> dict:
    where = f"{path} line {number}"
    if not isinstance(task, dict):
        raise UsageError(f"{where} is not a JSON object")
    for key, kind in _REQUIRED.items():
        if not isinstance(task.get(key), kind):
            raise UsageError(f"{where}: a task needs {key!r} ({kind.__name__}), not {task.get(key)!r}")
    for entry in (*task["receptacles"], *task["items"]):
        if not isinstance(entry, dict) or not isinstance(entry.get("name"), str) or not isinstance(entry.get("type"), str):
            raise UsageError(f"{where}: every receptacle and item needs a 'name' and a 'type', not {entry!r}")
    names = {entry["name"] for entry in task["receptacles"]}
    for item in task["items"]:
        if item.get("at") not in names:
            raise UsageError(f"{where}: item {item['name']!r} is at {item.get('at')!r}, which is no receptacle of the task")
    if not all(isinstance(text, str) for text in task["descriptions"]):
        raise UsageError(f"{where}: 'descriptions' must be strings")
    goal = task.get("goal")
    if goal is not None and not (isinstance(goal, dict) and isinstance(goal.get("task_type"), str)):
        raise UsageError(f"{where}: 'goal' must be an object with a 'task_type'")
    return task
