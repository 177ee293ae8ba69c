"""Fixtures for the language tests that carry a reading out in physics."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import pytest

from cogplan.shell import Session


@pytest.fixture
def physics_session(kitchen):
    """A PyBullet session on the kitchen, and the body checks of tests/backends/pybullet/checks.py."""
    sys.path.insert(0, str(Path(__file__).parents[1] / "backends" / "pybullet"))
    checks = importlib.import_module("checks")
    session = Session(kitchen, "pybullet")
    yield session, checks
    session.close()
