"""Which household a scene is, and which memory file a command uses."""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from cogplan.memory import default_memory_path, household_of, memory_path
from cogplan.world import load_scene


@pytest.fixture(scope="module")
def memory_when_a_module_starts():
    """The memory a module's own server or node would use, made before any test's fixtures run."""
    return default_memory_path()


def test_the_suite_runs_without_memory_from_the_first_fixture_on(memory_when_a_module_starts):
    assert memory_when_a_module_starts is None and default_memory_path() is None


def test_an_installed_scene_is_the_household_of_its_name(kitchen):
    assert household_of(kitchen).key == "kitchen" and household_of(kitchen).scene == "kitchen"


def test_a_scene_file_is_a_household_of_its_own_path_wherever_its_content(kitchen, tmp_path):
    one, two = tmp_path / "one" / "home.toml", tmp_path / "two" / "home.toml"
    for copy in (one, two):
        copy.parent.mkdir()
        shutil.copy(kitchen.path, copy)
    first, second = household_of(load_scene(one)), household_of(load_scene(two))
    assert first.scene == second.scene == "kitchen" and first.key != second.key and first.key.startswith("kitchen@")
    one.write_text(one.read_text().replace('colour = "black"\nshape = "box"', 'colour = "green"\nshape = "box"', 1))
    assert load_scene(one).object("pen").colour == "green"
    assert household_of(load_scene(one)) == first  # edited, it is the same home


def test_a_scene_without_a_file_is_known_by_its_things(kitchen):
    sent = replace(kitchen, path=Path("scene.toml"))
    fewer = replace(sent, objects={name: obj for name, obj in kitchen.objects.items() if name != "pen"})
    assert household_of(sent).key.startswith("kitchen#") and household_of(sent) != household_of(fewer)


def test_the_memory_file_is_the_one_named_else_the_environment_s_else_the_state_directory(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    monkeypatch.delenv("COGPLAN_MEMORY")
    assert default_memory_path() == tmp_path / "state" / "cogplan" / "memory.sqlite3"
    assert memory_path(None, False) == str(tmp_path / "state" / "cogplan" / "memory.sqlite3")
    assert memory_path(str(tmp_path / "mine.db"), False) == str(tmp_path / "mine.db")
    assert memory_path(str(tmp_path / "mine.db"), True) is None
    monkeypatch.setenv("COGPLAN_MEMORY", str(tmp_path / "env.db"))
    assert memory_path(None, False) == str(tmp_path / "env.db")
    monkeypatch.setenv("COGPLAN_MEMORY", "off")
    assert memory_path(None, False) is None
    assert memory_path(str(tmp_path / "mine.db"), False) == str(tmp_path / "mine.db")
