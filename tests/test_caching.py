"""The disk cache of derived data: an entry read back equals what was worked out, anything wrong with it means
working it out again, and COGPLAN_CACHE_DIR=off keeps nothing."""

import json

import pytest

from cogplan import caching
from cogplan.language.words import verb_forms


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


class Counted:
    """A computation that says how often it ran."""

    def __init__(self, value):
        self.value, self.calls = value, 0

    def __call__(self):
        self.calls += 1
        return self.value


def lookup(compute, key="k"):
    return caching.cached("test-kind", key, compute, encode=lambda v: {"v": v}, decode=lambda d: d["v"])


def test_a_second_process_reads_what_the_first_worked_out(cache):
    compute = Counted([1, 2, 3])
    assert lookup(compute) == [1, 2, 3]
    assert lookup(compute) == [1, 2, 3]
    assert compute.calls == 1
    stored = list((cache / "test-kind").glob("*.json"))
    assert len(stored) == 1 and json.loads(stored[0].read_text()) == {"v": [1, 2, 3]}


def test_a_different_key_or_library_is_a_different_entry(cache):
    assert caching.entry_path("k", "a") != caching.entry_path("k", "b")
    assert caching.entry_path("k", "a") != caching.entry_path("k", "a", libraries=("pytest",))
    compute = Counted("x")
    lookup(compute, "a")
    lookup(compute, "b")
    assert compute.calls == 2


def test_a_damaged_entry_is_worked_out_again_and_replaced(cache):
    compute = Counted({"a": 1})
    lookup(compute)
    (entry,) = (cache / "test-kind").glob("*.json")
    entry.write_text('{"v": ')  # cut off, as a full disk leaves it
    assert lookup(compute) == {"a": 1}
    assert compute.calls == 2
    assert json.loads(entry.read_text()) == {"v": {"a": 1}}
    entry.write_text('{"other": 1}')  # readable, but not this kind's shape
    assert lookup(compute) == {"a": 1} and compute.calls == 3


def test_off_keeps_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_CACHE_DIR", caching.OFF)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    compute = Counted(7)
    assert lookup(compute) == 7 and lookup(compute) == 7
    assert compute.calls == 2
    assert caching.cache_dir() is None and list(tmp_path.iterdir()) == []


def test_an_unwritable_cache_only_means_working_it_out(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("COGPLAN_CACHE_DIR", str(blocker / "cache"))  # under a file: no folder can be made
    compute = Counted(5)
    assert lookup(compute) == 5 and lookup(compute) == 5
    assert compute.calls == 2


def test_the_domains_word_forms_read_back_equal_those_worked_out(cache, kitchen, monkeypatch):
    monkeypatch.setattr(verb_forms, "_FORMS", {})
    worked_out = verb_forms.domain_word_forms(kitchen.domain)
    assert list((cache / "word-forms").glob("*.json"))
    monkeypatch.setattr(verb_forms, "_FORMS", {})
    monkeypatch.setattr(verb_forms, "_forms", lambda domain: pytest.fail("worked out again, not read back"))
    assert verb_forms.domain_word_forms(kitchen.domain) == worked_out
