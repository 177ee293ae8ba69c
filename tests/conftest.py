"""Shared fixtures: the real kitchen scene."""

import pytest

from cogplan.world import load_scene


@pytest.fixture(scope="session")
def kitchen():
    return load_scene("kitchen")
