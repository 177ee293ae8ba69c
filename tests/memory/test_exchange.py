"""The exported memory file: written whole, read back the same, and refused with a message saying what is wrong."""

from __future__ import annotations

import json

import pytest

from cogplan.errors import UsageError
from cogplan.memory import Entry, Household, MemoryFile, read_memory_file, write_memory_file

MEMORY = MemoryFile(Household("kitchen", "kitchen"), (
    Entry("habit", "cup", {"what": "cups", "nouns": ["cup"], "where": "sofa", "relation": "on"}, 10.0),
    Entry("place", "fruit bowl", {"name": "the fruit bowl", "thing": "bowl"}, 11.0),
    Entry("preference", "coffee", {"about": "coffee", "preference": "black"}, 12.0),
))


def test_a_memory_file_reads_back_what_was_written(tmp_path):
    path = write_memory_file(MEMORY, tmp_path / "memory.json")
    again = read_memory_file(path)
    assert again.household == MEMORY.household
    assert [(e.kind, e.key, dict(e.value), e.told_at) for e in again.entries] == \
        [(e.kind, e.key, dict(e.value), e.told_at) for e in MEMORY.entries]
    assert json.loads(path.read_text())["format"] == "cogplan-memory" and not list(tmp_path.glob("*.partial"))


@pytest.mark.parametrize("text, said", [
    ("{not json", "not JSON"),
    ('{"format": "something"}', "is not a memory file"),
    ('{"format": "cogplan-memory", "version": 7}', "version 7"),
    ('{"format": "cogplan-memory", "version": 1, "household": "kitchen"}', '"household" should be an object'),
    ('{"format": "cogplan-memory", "version": 1, "household": {"key": "k", "scene": "k"}, "habits": []}',
     "unknown part(s) habits"),
    ('{"format": "cogplan-memory", "version": 1, "household": {"key": "k", "scene": "k"}, "habit": [{"key": "x"}]}',
     'habit 1 should be an object with a "key" and a "value"'),
    ('{"format": "cogplan-memory", "version": 1, "household": {"key": "k", "scene": "k"}, "place": {}}',
     '"place" should be a list'),
])
def test_a_file_that_is_not_a_memory_file_says_what_is_wrong(tmp_path, text, said):
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(UsageError) as raised:
        read_memory_file(path)
    assert said in raised.value.message and raised.value.kind == "usage"


def test_a_missing_file_is_a_usage_error(tmp_path):
    with pytest.raises(UsageError, match="cannot read the memory file"):
        read_memory_file(tmp_path / "none.json")
