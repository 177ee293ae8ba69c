"""Fixtures for the language tests that carry a reading out in physics."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import pytest

from cogplan.session import RunConfig, Session


@pytest.fixture
def physics_session(kitchen):
    """A PyBullet session on the kitchen, and the body checks of tests/backends/pybullet/checks.py."""
    sys.path.insert(0, str(Path(__file__).parents[1] / "backends" / "pybullet"))
    checks = importlib.import_module("checks")
    session = Session(RunConfig(backend="pybullet"), kitchen)
    yield session, checks
    session.close()


@pytest.fixture
def read_clauses(kitchen):
    """Read a command's clauses through the clause passes on the kitchen: (readings, the discourse left)."""
    from cogplan.language.passes.normalise import annotate_command
    from cogplan.language.passes.clauses import split_clauses
    from cogplan.language.records.discourse import Discourse
    from cogplan.language.passes.order import read_clause
    from cogplan.language.records.references import GroundingContext

    def read(text, scene=kitchen):
        command = annotate_command(text, scene)
        clauses, _ = split_clauses(command)
        context = Discourse(GroundingContext(command, scene, scene.initial_state), None)
        readings = []
        for clause in clauses:
            reading, context = read_clause(clause, context)
            readings.append(reading)
        return readings, context

    return read
