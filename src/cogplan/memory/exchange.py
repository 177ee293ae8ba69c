"""The memory as a JSON file a person can keep, read and carry over: `cogplan memory export FILE` and `import FILE`.

The file names its format and version, the household it was taken from, and the entries of each
kind as the store keeps them: {"format": "cogplan-memory", "version": 1, "household": {...},
"habit": [...], "place": [...], "preference": [...]}. Reading it checks its shape and says what
is wrong and where; whether its entries fit a scene is for the one importing it to say.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

from cogplan.errors import UsageError
from cogplan.memory.households import Household
from cogplan.memory.store import KINDS, Entry

FORMAT = "cogplan-memory"
VERSION = 1


@dataclass(frozen=True)
class MemoryFile:
    """What an exported file holds: the household it came from and its entries, kind by kind."""

    household: Household
    entries: tuple[Entry, ...]

    def of(self, kind: str) -> tuple[Entry, ...]:
        return tuple(entry for entry in self.entries if entry.kind == kind)

    def to_json(self) -> dict:
        return {"format": FORMAT, "version": VERSION,
                "household": {"key": self.household.key, "scene": self.household.scene},
                **{kind: [{"key": e.key, "told_at": e.told_at, "value": dict(e.value)} for e in self.of(kind)]
                   for kind in KINDS}}


def write_memory_file(memory: MemoryFile, path: str | Path) -> Path:
    """Write `memory` to `path` whole (a temporary file renamed over it), so a reader never sees half of it."""
    target = Path(path)
    partial = target.with_name(target.name + ".partial")
    try:
        partial.write_text(json.dumps(memory.to_json(), indent=2) + "\n", encoding="utf-8")
        partial.replace(target)
    except OSError as exc:
        raise UsageError(f"cannot write the memory to {target}: {exc.strerror or exc}") from None
    return target


def read_memory_file(path: str | Path) -> MemoryFile:
    """The memory a file exported; a UsageError saying what is wrong with a file that is not one."""
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read the memory file {source}: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise UsageError(f"{source} is not a memory file: not JSON ({exc.msg} at line {exc.lineno})") from None
    return memory_from_json(data, str(source))


def memory_from_json(data: Any, where: str = "the memory file") -> MemoryFile:
    """A `MemoryFile` from its JSON, checked part by part."""
    if not isinstance(data, Mapping) or data.get("format") != FORMAT:
        raise UsageError(f"{where} is not a memory file: it should be a JSON object with \"format\": \"{FORMAT}\" "
                         "(what `cogplan memory export` writes)")
    if data.get("version") != VERSION:
        raise UsageError(f"{where} is a memory file of version {data.get('version')!r}; this cogplan reads {VERSION}")
    household = data.get("household")
    if not isinstance(household, Mapping) or not all(isinstance(household.get(k), str) for k in ("key", "scene")):
        raise UsageError(f"{where}: \"household\" should be an object with a \"key\" and a \"scene\"")
    unknown = sorted(set(data) - {"format", "version", "household", *KINDS})
    if unknown:
        raise UsageError(f"{where}: unknown part(s) {', '.join(unknown)}; a memory file holds {', '.join(KINDS)}")
    entries: list[Entry] = []
    for kind in KINDS:
        entries += _entries(data.get(kind, []), kind, where)
    return MemoryFile(Household(household["key"], household["scene"]), tuple(entries))


def _entries(items: Any, kind: str, where: str) -> list[Entry]:
    if not isinstance(items, Sequence) or isinstance(items, str):
        raise UsageError(f"{where}: \"{kind}\" should be a list")
    found = []
    for number, item in enumerate(items, 1):
        if not (isinstance(item, Mapping) and isinstance(item.get("key"), str) and item["key"]
                and isinstance(item.get("value"), Mapping)):
            raise UsageError(f"{where}: {kind} {number} should be an object with a \"key\" and a \"value\" object")
        told_at = item.get("told_at", 0.0)
        if not isinstance(told_at, (int, float)) or isinstance(told_at, bool):
            raise UsageError(f"{where}: {kind} {number}: \"told_at\" should be a number of seconds")
        found.append(Entry(kind, item["key"], dict(item["value"]), float(told_at)))
    return found
