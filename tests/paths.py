"""Paths and tables the tests share: the project root and the IPC benchmark set."""

from __future__ import annotations

import csv
import os
import re
import sys
from pathlib import Path

PROJECT_ROOT = Path(__file__).resolve().parents[1]
COGPLAN = Path(sys.executable).parent / "cogplan"  # the installed console script
BENCHMARKS = Path(os.environ.get("COGPLAN_BENCHMARKS", PROJECT_ROOT.parent / "shared" / "benchmarks"))


def benchmark_rows() -> list[dict]:
    """The benchmark problems with their expected Fast Downward plan lengths."""
    table = BENCHMARKS / "expected.csv"
    if not table.is_file():
        raise FileNotFoundError(f"benchmark table {table} is missing: set COGPLAN_BENCHMARKS to the benchmarks folder")
    with table.open() as handle:
        return list(csv.DictReader(handle))


def beyond_pyperplan() -> set[tuple[str, str]]:
    """Problems the benchmarks README lists as beyond pyperplan's reach within 20 s."""
    text = (BENCHMARKS / "README.md").read_text()
    match = re.search(r"pyperplan \(default settings\) found no plan within \d+ s on: ([^.]+)\.", text)
    assert match, "the benchmarks README no longer lists the problems beyond pyperplan"
    return {tuple(item.split()) for item in match.group(1).split(",")}
