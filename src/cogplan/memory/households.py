"""Which household a scene is, and which memory file: `--memory PATH`, `$COGPLAN_MEMORY`, else the state directory's.

A household is keyed by its scene's identity, not by the scene's content: the habits name the
scene's objects ("drawer_1"), so they belong to that home, and they should outlive an edit of its
file (a cup moved, a chair added). An installed scene is its name ("kitchen"), wherever cogplan is
installed; a scene file is its name and a hash of its resolved path, so that two files both called
"home" are two homes; a scene with no file (sent to the server as TOML) is its name and a hash of
its objects' names, the things its habits can name.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from cogplan.records import state_directory
from cogplan.world import Scene

MEMORY_FILE = "memory.sqlite3"
OFF = "off"  # $COGPLAN_MEMORY=off: no memory unless a command asks for one with --memory


@dataclass(frozen=True)
class Household:
    """One home's memory: `key` identifies it in the store, `scene` is what a person calls it."""

    key: str
    scene: str


def household_of(scene: Scene) -> Household:
    """The household whose memory `scene` reads and writes (see the module's docstring for why so)."""
    from cogplan.world.scene import domain_folders

    path = Path(scene.path)
    installed = {folder.resolve() / "scenes" for folder in domain_folders().values()}
    if path.is_file() and path.resolve().parent in installed and path.stem == scene.name:
        return Household(scene.name, scene.name)
    if path.is_file():
        return Household(f"{scene.name}@{_digest(str(path.resolve()))}", scene.name)
    return Household(f"{scene.name}#{_digest(' '.join(sorted(scene.objects)))}", scene.name)


def default_memory_path() -> Path | None:
    """$COGPLAN_MEMORY (a file, or `off` for none), else memory.sqlite3 in the state directory."""
    configured = os.environ.get("COGPLAN_MEMORY", "").strip()
    if configured.lower() == OFF:
        return None
    return Path(configured).expanduser() if configured else state_directory() / MEMORY_FILE


def memory_path(given: str | None, off: bool) -> str | None:
    """The memory a command uses: none with `off` (`--no-memory`), else `given` (`--memory`), else the default."""
    if off:
        return None
    if given:
        return str(Path(given).expanduser())
    default = default_memory_path()
    return str(default) if default is not None else None


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:12]
