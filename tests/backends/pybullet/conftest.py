"""Fixtures for the PyBullet backend: the real kitchen in a DIRECT client, and a way to run a skill."""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import pytest

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import PyBulletBackend  # PyBullet is a hard dependency: a broken install fails here
from cogplan.world import GroundAction, load_scene

MAX_TICKS = 3000
SCENES = Path(__file__).parents[2] / "data" / "scenes"
sys.path.insert(0, str(Path(__file__).parent))  # the tests here share checks.py


@pytest.fixture
def backend(kitchen):
    sim = PyBulletBackend(kitchen, seed=0)
    yield sim
    sim.close()


@functools.lru_cache(maxsize=None)
def scene_named(name: str):
    return load_scene(SCENES / f"{name}.toml")


@pytest.fixture
def scene_backend(request):
    """A backend on a scene of tests/data/scenes: the test's parameter, else the module's `SCENE`."""
    sim = PyBulletBackend(scene_named(getattr(request, "param", None) or request.module.SCENE), seed=0)
    yield sim
    sim.close()


@pytest.fixture
def make_backend(kitchen):
    """Build more backends in one test (each is closed afterwards)."""
    made = []

    def make(**options):
        sim = PyBulletBackend(kitchen, **options)
        made.append(sim)
        return sim

    yield make
    for sim in made:
        sim.close()


def run(backend, name: str, *args: str, max_ticks: int = MAX_TICKS):
    """Start the action and step its skill until it stops running (bounded); returns the skill."""
    skill = backend.start(GroundAction(name, tuple(args)))
    for _ in range(max_ticks):
        if skill.step() is not SkillStatus.RUNNING:
            break
    return skill


def run_ok(backend, name: str, *args: str):
    skill = run(backend, name, *args)
    assert skill.step() is SkillStatus.SUCCEEDED, skill.feedback
    return skill


@pytest.fixture
def run_skill():
    return run


@pytest.fixture
def succeed():
    return run_ok
