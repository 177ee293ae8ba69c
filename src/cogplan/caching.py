"""Derived data kept on disk between processes, so that a one-shot command does not work it out again.

An entry is JSON under $COGPLAN_CACHE_DIR, else $XDG_CACHE_HOME/cogplan (~/.cache/cogplan), named
by a digest of everything it is derived from: the caller's key, the versions of the libraries named
and the source of the module that works it out, so that editing that module is a new entry.
Anything wrong with the cache (unwritable, a damaged or foreign entry) only means working the
data out again; `COGPLAN_CACHE_DIR=off` turns it off.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import sys
import tempfile
from importlib import metadata
from pathlib import Path
from typing import IO, Any, Callable, TypeVar

T = TypeVar("T")
OFF = "off"
_FORMAT = 1  # bump when what an entry holds changes shape


def cache_dir() -> Path | None:
    """Where entries go, or None when the cache is off."""
    chosen = os.environ.get("COGPLAN_CACHE_DIR")
    if chosen == OFF:
        return None
    if chosen:
        return Path(chosen)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "cogplan"


def entry_path(kind: str, key: Any, libraries: tuple[str, ...] = (), module: str = "", suffix: str = ".json") -> Path | None:
    """The file of `kind`'s entry for `key` derived by `module` with `libraries` at their installed versions."""
    root = cache_dir()
    if root is None:
        return None
    versions = [(name, _version(name)) for name in libraries]
    digest = hashlib.sha256(json.dumps([_FORMAT, kind, key, versions, _source_digest(module)], sort_keys=True,
                                       default=str).encode())
    return root / kind / f"{digest.hexdigest()[:32]}{suffix}"


def cached(kind: str, key: Any, compute: Callable[[], T], encode: Callable[[T], Any], decode: Callable[[Any], T],
           libraries: tuple[str, ...] = ()) -> T:
    """`compute()`, or what an earlier process stored for the same `key` (see `entry_path`), as JSON."""
    path = entry_path(kind, key, libraries, getattr(compute, "__module__", ""))
    if path is not None:
        try:
            return decode(json.loads(path.read_text(encoding="utf-8")))
        except (OSError, ValueError, TypeError, KeyError):
            pass  # not there yet, or not readable as this kind: work it out again
    value = compute()
    if path is not None:
        _store(path, lambda out: json.dump(encode(value), out), binary=False)
    return value


def cached_pickle(kind: str, key: Any, compute: Callable[[], T], libraries: tuple[str, ...] = ()) -> T:
    """As `cached`, for a library's own objects that only pickle can keep (a parser's result, say).

    The entry is read back only by the versions of `libraries` that wrote it, in a folder of the
    user's own; an entry that does not unpickle is worked out again.
    """
    path = entry_path(kind, key, libraries, getattr(compute, "__module__", ""), suffix=".pickle")
    if path is not None:
        try:
            return pickle.loads(path.read_bytes())
        except Exception:  # noqa: BLE001  (unpickling fails in as many ways as there are classes)
            pass
    value = compute()
    if path is not None:
        _store(path, lambda out: pickle.dump(value, out, protocol=pickle.HIGHEST_PROTOCOL), binary=True)
    return value


def _store(path: Path, write: Callable[[IO], None], binary: bool) -> None:
    """Write an entry with `write` so that a reader sees all of it or none of it."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        mode, encoding = ("wb", None) if binary else ("w", "utf-8")
        with tempfile.NamedTemporaryFile(mode, dir=path.parent, suffix=".tmp", delete=False, encoding=encoding) as out:
            try:
                write(out)
            except BaseException:
                out.close()
                os.unlink(out.name)
                raise
        os.replace(out.name, path)
    except OSError:
        pass  # a read-only home: the next process works it out too


def _source_digest(module: str) -> str:
    """A digest of `module`'s source file, or "" when it has none to read."""
    try:
        return hashlib.sha256(Path(sys.modules[module].__file__).read_bytes()).hexdigest()[:16]
    except (KeyError, TypeError, OSError):
        return ""


def _version(distribution: str) -> str:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return "absent"
