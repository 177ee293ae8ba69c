"""The memory file: kept across stores and processes, whole after a SIGKILL mid-write, shared by writers at once,
and refused with a message when it is not one."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cogplan.errors import MemoryUnusable
from cogplan.memory import Entry, Household, HouseholdStore
from cogplan.memory import store as store_module

HOME = Household("kitchen", "kitchen")
SRC = Path(__file__).resolve().parents[2] / "src"

# A process writing preference entries k0, k1, … one transaction each, printing each key once its write returned
# (committed); with a go-file, it waits for the file before it starts, so that several start together, and pauses a
# moment between writes, as a shell's commands come apart (else the first to win the lock may write all of its own
# before the other's wait for it ends: nothing is lost either way, but the writes would not be seen to interleave).
WRITER = """
import os, sys, time
from cogplan.memory import Entry, Household, HouseholdStore
path, prefix, count, go, pause = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], float(sys.argv[5])
while go and not os.path.exists(go):
    time.sleep(0.005)
store, home = HouseholdStore(path), Household("kitchen", "kitchen")
for n in range(count):
    key = f"{prefix}{n}"
    store.change(home, "preference", lambda now, key=key: [*now, Entry("preference", key, {"about": key, "n": n})])
    print(key, flush=True)
    time.sleep(pause)
"""


def writer(path: Path, prefix: str, count: int, go: Path | None = None, pause: float = 0.0) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", WRITER, str(path), prefix, str(count), str(go or ""), str(pause)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": str(SRC)})


def keys(store: HouseholdStore, kind: str = "preference") -> list[str]:
    return [entry.key for entry in store.entries(HOME, kind)]


def test_what_one_store_writes_another_reads_from_the_write_ahead_log_file(tmp_path):
    path = tmp_path / "deep" / "memory.sqlite3"
    HouseholdStore(path).change(HOME, "habit", lambda now: [Entry("habit", "cup", {"where": "sofa"})])
    again = HouseholdStore(path)
    assert [(e.key, dict(e.value)) for e in again.entries(HOME)] == [("cup", {"where": "sofa"})]
    assert again.households() == (HOME,)
    with sqlite3.connect(path) as connection:
        assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_a_change_is_all_or_nothing_and_what_is_told_anew_goes_last(tmp_path):
    store = HouseholdStore(tmp_path / "m.sqlite3")
    store.change(HOME, "place", lambda now: [Entry("place", "a", {"v": 1}), Entry("place", "b", {"v": 2})])

    def half_done(now):
        raise RuntimeError("the revision failed")
    with pytest.raises(RuntimeError):
        store.change(HOME, "place", half_done)
    assert keys(store, "place") == ["a", "b"]
    store.change(HOME, "place", lambda now: [Entry("place", "a", {"v": 3}), now[1]])
    assert [(e.key, e.value["v"]) for e in store.entries(HOME, "place")] == [("b", 2), ("a", 3)]
    store.change(HOME, "place", lambda now: [e for e in now if e.key != "b"])
    assert keys(store, "place") == ["a"] and keys(store, "habit") == []


@pytest.mark.parametrize("after", [5, 40])
def test_a_sigkill_in_the_middle_of_writing_loses_nothing_acknowledged(tmp_path, after):
    path = tmp_path / "m.sqlite3"
    process = writer(path, "k", 100_000)
    acknowledged = []
    while len(acknowledged) < after:
        line = process.stdout.readline()
        assert line, process.stderr.read()
        acknowledged.append(line.strip())
    time.sleep(0.005)  # a moment into the writes that follow
    process.send_signal(signal.SIGKILL)
    acknowledged += [line.strip() for line in process.stdout.read().splitlines()]  # printed before the kill
    assert process.wait() == -signal.SIGKILL
    store = HouseholdStore(path)
    assert store.check() == "ok"
    found = keys(store)
    assert set(acknowledged) <= set(found) and len(acknowledged) >= after
    assert found == [f"k{n}" for n in range(len(found))]  # every write whole, in order: none half-done
    store.change(HOME, "preference", lambda now: [*now, Entry("preference", "after", {})])  # it takes writes still
    assert keys(store)[-1] == "after"


@pytest.mark.parametrize("pause", [0.0, 0.003])
def test_two_processes_writing_at_once_lose_no_write_and_never_see_it_locked(tmp_path, pause):
    path, go = tmp_path / "m.sqlite3", tmp_path / "go"
    HouseholdStore(path).households()  # made first, so both race on the writes, not on making the file
    processes = [writer(path, prefix, 150, go, pause) for prefix in ("a", "b")]
    time.sleep(1.0)  # both started and waiting
    go.touch()
    outputs = [process.communicate(timeout=180) for process in processes]
    assert [process.returncode for process in processes] == [0, 0], [err for _, err in outputs]
    assert all("locked" not in err for _, err in outputs)
    found = keys(HouseholdStore(path))
    assert sorted(found) == sorted(f"{p}{n}" for p in "ab" for n in range(150))
    if pause:
        firsts = {prefix: found.index(f"{prefix}0") for prefix in "ab"}
        lasts = {prefix: found.index(f"{prefix}149") for prefix in "ab"}
        assert firsts["b"] < lasts["a"] and firsts["a"] < lasts["b"], "the writes did not overlap in time"


def test_a_lock_held_too_long_is_a_clear_error_not_a_hang(tmp_path, monkeypatch):
    monkeypatch.setattr(store_module, "BUSY_TIMEOUT_S", 0.05)
    monkeypatch.setattr(store_module, "PATIENCE_S", 0.3)
    store = HouseholdStore(tmp_path / "m.sqlite3")
    store.households()
    holder = sqlite3.connect(tmp_path / "m.sqlite3", isolation_level=None)
    holder.execute("BEGIN EXCLUSIVE")
    started = time.monotonic()
    with pytest.raises(MemoryUnusable, match="stayed locked by another process") as raised:
        store.change(HOME, "habit", lambda now: [Entry("habit", "cup", {})])
    holder.execute("ROLLBACK")
    assert raised.value.kind == "memory_unusable" and time.monotonic() - started < 5
    store.change(HOME, "habit", lambda now: [Entry("habit", "cup", {})])  # once the lock is let go, it writes
    assert keys(store, "habit") == ["cup"]


def foreign_database(path: Path) -> None:
    with sqlite3.connect(path) as connection:
        connection.execute("CREATE TABLE invoices (id INTEGER)")


def newer_memory(path: Path) -> None:
    HouseholdStore(path).households()
    with sqlite3.connect(path) as connection:
        connection.execute("PRAGMA user_version = 99")


@pytest.mark.parametrize("make, said", [
    (lambda path: path.write_bytes(b"not a database at all, " * 100), "file is not a database"),
    (lambda path: path.mkdir(), "it is a folder, not a file"),
    (foreign_database, "an SQLite file of something else"),
    (newer_memory, "written by a newer cogplan"),
])
def test_a_file_that_is_no_memory_is_refused_saying_what_to_do(tmp_path, make, said):
    path = tmp_path / "memory.sqlite3"
    make(path)
    with pytest.raises(MemoryUnusable) as raised:
        HouseholdStore(path).entries(HOME)
    message = raised.value.message
    assert said in message and str(path) in message and "--no-memory" in message
    assert raised.value.kind == "memory_unusable" and json.dumps(raised.value.to_json())


def test_a_folder_that_cannot_be_made_is_refused(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(MemoryUnusable, match="cannot be used"):
        HouseholdStore(blocker / "memory.sqlite3").entries(HOME)
