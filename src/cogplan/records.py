"""Run records: every `cogplan run` leaves a JSON file saying what was asked and what happened."""

from __future__ import annotations

import json
import os
import re
import time
from pathlib import Path


def state_directory() -> Path:
    """$XDG_STATE_HOME/cogplan (~/.local/state/cogplan): runs and the shell's history."""
    state_home = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(state_home) / "cogplan"


def runs_directory() -> Path:
    """$COGPLAN_RUNS_DIR, else $XDG_STATE_HOME/cogplan/runs (~/.local/state/cogplan/runs)."""
    configured = os.environ.get("COGPLAN_RUNS_DIR")
    if configured:
        return Path(configured)
    return state_directory() / "runs"


def trace_path(command: str) -> Path:
    """Where a run's trace goes by default: beside the run records, named by time, process and command."""
    slug = re.sub(r"[^a-z0-9]+", "-", command.lower()).strip("-")[:40] or "run"
    return runs_directory() / f"{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}-{slug}.trace.jsonl"


def record_run(payload: dict) -> Path | None:
    """Write one run's JSON record; returns its path, or None when the folder cannot be written."""
    directory = runs_directory()
    slug = re.sub(r"[^a-z0-9]+", "-", str(payload.get("command", "")).lower()).strip("-")[:40] or "run"
    stamp = time.strftime("%Y%m%d-%H%M%S")
    try:
        directory.mkdir(parents=True, exist_ok=True)
        path = directory / f"{stamp}-{os.getpid()}-{slug}.json"
        path.write_text(json.dumps({"recorded_at": time.strftime("%Y-%m-%dT%H:%M:%S%z"), **payload}, indent=2) + "\n")
        return path
    except OSError:
        return None
