"""`HouseholdStore`: the memory file, in write-ahead-log mode, written in transactions committed before they return.

A write is one `BEGIN IMMEDIATE` transaction: it takes the file's write lock first, reads what is
there, writes what changes and commits; a process killed before the commit leaves nothing of it,
and one killed after leaves all of it, so what a caller was told is written stays written. Another
process writing at the same moment is waited for (the busy timeout), and a lock still held after
it is tried again with growing pauses up to `PATIENCE_S`: two shells writing at once both get their
writes in, neither sees "database is locked". Each operation opens its own connection, so a store
may be used from any thread.
"""

from __future__ import annotations

import json
import random
import sqlite3
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence, TypeVar

from cogplan.errors import MemoryUnusable
from cogplan.memory.households import Household

KINDS = ("habit", "place", "preference")  # what a household tells: where things go, what it calls places, what it likes
SCHEMA_VERSION = 1
BUSY_TIMEOUT_S = 5.0  # SQLite waits this long for another writer's lock before answering busy
PATIENCE_S = 30.0  # then cogplan tries again, with growing pauses, this long in all
_SCHEMA = """
CREATE TABLE IF NOT EXISTS households (
    key TEXT PRIMARY KEY,
    scene TEXT NOT NULL,
    created REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS entries (
    seq INTEGER PRIMARY KEY AUTOINCREMENT,
    household TEXT NOT NULL REFERENCES households(key),
    kind TEXT NOT NULL,
    key TEXT NOT NULL,
    value TEXT NOT NULL,
    told_at REAL NOT NULL,
    UNIQUE (household, kind, key)
);
"""
_ELSEWHERE = "choose another file with --memory PATH, or run without memory with --no-memory"
_ADVICE = f"move it aside, or {_ELSEWHERE}"
T = TypeVar("T")


@dataclass(frozen=True)
class Entry:
    """One thing a household told: its `kind`, the `key` that names it within the kind, its JSON `value`."""

    kind: str
    key: str
    value: Mapping[str, Any] = field(compare=False, hash=False)
    told_at: float = field(default=0.0, compare=False)

    def to_json(self) -> dict:
        return {"kind": self.kind, "key": self.key, **self.value}


class HouseholdStore:
    """The memory file at `path` (made, with its folder, on first use)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._prepared = False

    # --- reading and writing --------------------------------------------------------------------

    def entries(self, household: Household, kind: str | None = None) -> tuple[Entry, ...]:
        """What `household` told (of one kind, or all), in the order told."""
        def read(connection: sqlite3.Connection) -> tuple[Entry, ...]:
            return _entries(connection, household.key, kind)
        return self._attempt(read)

    def change(self, household: Household, kind: str,
               revise: Callable[[tuple[Entry, ...]], Sequence[Entry]]) -> tuple[Entry, ...]:
        """Replace the household's entries of `kind` with `revise(those now)`, in one transaction committed
        before this returns; the entries now. `revise` is called again if the write has to be tried again."""
        if kind not in KINDS:
            raise ValueError(f"unknown kind of memory {kind!r}")

        def write(connection: sqlite3.Connection) -> tuple[Entry, ...]:
            _household_row(connection, household)
            now = _entries(connection, household.key, kind)
            revised = list(revise(now))
            if any(entry.kind != kind for entry in revised):
                raise ValueError(f"revise gave entries of another kind than {kind!r}")
            kept = {entry.key: entry for entry in revised}
            before = {entry.key: _dumps(entry.value) for entry in now}
            for key, value in before.items():  # gone, or told anew: a value told anew goes last, as it was told last
                if key not in kept or _dumps(kept[key].value) != value:
                    connection.execute("DELETE FROM entries WHERE household = ? AND kind = ? AND key = ?",
                                       (household.key, kind, key))
            for entry in kept.values():
                value = _dumps(entry.value)
                if before.get(entry.key) != value:
                    connection.execute(
                        "INSERT INTO entries (household, kind, key, value, told_at) VALUES (?, ?, ?, ?, ?)",
                        (household.key, kind, entry.key, value, entry.told_at or time.time()))
            return _entries(connection, household.key, kind)
        return self._attempt(lambda connection: _transaction(connection, write))

    def households(self) -> tuple[Household, ...]:
        """Every household the file holds, in the order first told."""
        def read(connection: sqlite3.Connection) -> tuple[Household, ...]:
            rows = connection.execute("SELECT key, scene FROM households ORDER BY created, key").fetchall()
            return tuple(Household(key, scene) for key, scene in rows)
        return self._attempt(read)

    def check(self) -> str:
        """SQLite's integrity check of the file: "ok" when it is sound."""
        return self._attempt(lambda connection: connection.execute("PRAGMA integrity_check").fetchone()[0])

    # --- the file ----------------------------------------------------------------------------------

    def _attempt(self, work: Callable[[sqlite3.Connection], T]) -> T:
        """`work` on a fresh connection, tried again while another process holds the lock; MemoryUnusable
        with a message saying what to do for anything else SQLite or the file system refuses."""
        deadline = time.monotonic() + PATIENCE_S
        pause = 0.01
        while True:
            try:
                connection = self._connect()
                try:
                    if not self._prepared:
                        _prepare(connection)
                        self._prepared = True
                    return work(connection)
                finally:
                    connection.close()
            except sqlite3.OperationalError as exc:
                if not _busy(exc):
                    raise self._unusable(exc) from None
                if time.monotonic() > deadline:
                    raise MemoryUnusable(f"the household memory {self.path} stayed locked by another process for "
                                         f"{PATIENCE_S:g} s; try again when it is done") from None
                time.sleep(pause * (1 + random.random()))  # apart from the other writer's own retries
                pause = min(pause * 2, 0.5)
            except sqlite3.DatabaseError as exc:
                raise self._unusable(exc) from None
            except OSError as exc:
                raise MemoryUnusable(f"the household memory {self.path} cannot be used: {exc.strerror or exc}; "
                                     f"{_ELSEWHERE}") from None

    def _connect(self) -> sqlite3.Connection:
        if self.path.is_dir():
            raise IsADirectoryError(21, "it is a folder, not a file")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        connection = sqlite3.connect(self.path, timeout=BUSY_TIMEOUT_S, isolation_level=None)
        connection.execute("PRAGMA synchronous = FULL")  # a commit is on disk, not only handed to the system
        return connection

    def _unusable(self, exc: sqlite3.Error) -> MemoryUnusable:
        return MemoryUnusable(f"the household memory {self.path} cannot be used: {exc}; {_ADVICE}")


def _prepare(connection: sqlite3.Connection) -> None:
    """The write-ahead log and the tables, made once; a file of a newer or foreign schema is refused."""
    connection.execute("PRAGMA journal_mode = WAL")

    def make(connection: sqlite3.Connection) -> None:
        version = connection.execute("PRAGMA user_version").fetchone()[0]
        tables = {row[0] for row in connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        if version > SCHEMA_VERSION:
            raise sqlite3.DatabaseError(f"it was written by a newer cogplan (schema {version}, this one reads "
                                        f"{SCHEMA_VERSION})")
        if version == 0 and tables - {"sqlite_sequence"}:
            raise sqlite3.DatabaseError(f"it is an SQLite file of something else (tables {', '.join(sorted(tables))})")
        for statement in _SCHEMA.split(";"):  # one by one: executescript would commit the transaction first
            if statement.strip():
                connection.execute(statement)
        connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
    _transaction(connection, make)


def _transaction(connection: sqlite3.Connection, work: Callable[[sqlite3.Connection], T]) -> T:
    """`work` in a transaction that holds the write lock from its start, committed or else rolled back."""
    connection.execute("BEGIN IMMEDIATE")
    try:
        result = work(connection)
        connection.execute("COMMIT")
        return result
    except BaseException:
        if connection.in_transaction:
            connection.execute("ROLLBACK")
        raise


def _household_row(connection: sqlite3.Connection, household: Household) -> None:
    connection.execute("INSERT OR IGNORE INTO households (key, scene, created) VALUES (?, ?, ?)",
                       (household.key, household.scene, time.time()))


def _entries(connection: sqlite3.Connection, household: str, kind: str | None) -> tuple[Entry, ...]:
    query = "SELECT kind, key, value, told_at FROM entries WHERE household = ?"
    rows = connection.execute(query + (" AND kind = ? ORDER BY seq" if kind else " ORDER BY seq"),
                              (household, kind) if kind else (household,)).fetchall()
    return tuple(Entry(row_kind, key, json.loads(value), told_at) for row_kind, key, value, told_at in rows)


def _dumps(value: Mapping[str, Any]) -> str:
    return json.dumps(value, sort_keys=True)


def _busy(exc: sqlite3.OperationalError) -> bool:
    message = str(exc).lower()
    return "locked" in message or "busy" in message
