"""Fixtures of the ALFRED tests: a task file with one small kitchen task."""

import pytest

from alfred.helpers import small_task, write_tasks


@pytest.fixture
def small_file(tmp_path):
    return write_tasks(tmp_path / "tasks.jsonl", [small_task()])
