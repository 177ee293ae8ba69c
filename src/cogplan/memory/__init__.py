"""The household memory: what a household told cogplan (its habits, the names it gives places, its preferences),
kept in SQLite in the state directory so that it outlives the process that heard it.

One file holds every household, one household per scene (`households.household_of`); `store.HouseholdStore`
reads and writes it in transactions that are committed before a write returns, so what was acknowledged
survives a restart or a SIGKILL, and several processes may write at once. It stores entries as JSON values:
what a habit means is the language layer's, and the session turns one into the other. It may import world,
errors and records (for the state directory); only the session and the front ends import it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from cogplan.memory.exchange import MemoryFile, read_memory_file, write_memory_file
    from cogplan.memory.households import Household, default_memory_path, household_of, memory_path
    from cogplan.memory.store import KINDS, Entry, HouseholdStore

_HOMES = {"Household": "households", "household_of": "households", "default_memory_path": "households",
          "memory_path": "households", "KINDS": "store", "Entry": "store", "HouseholdStore": "store",
          "MemoryFile": "exchange", "read_memory_file": "exchange", "write_memory_file": "exchange"}
__all__ = sorted(_HOMES)


def __getattr__(name: str) -> Any:
    if name in _HOMES:
        return getattr(importlib.import_module(f"cogplan.memory.{_HOMES[name]}"), name)
    raise AttributeError(f"module 'cogplan.memory' has no attribute {name!r}")
