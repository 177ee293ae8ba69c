"""Fixtures for the ROS 2 tests: a DDS domain per module, cogplan processes in it, and a plain rclpy client.

Without ROS 2 the tests that talk DDS are skipped, saying what they need; with COGPLAN_REQUIRE_ROS2=1
(as `.ci/run` sets) a missing ROS 2, or typed interfaces not built, is an error instead.
"""

import importlib.util
import os
from pathlib import Path

import pytest

from rosnodes import NEEDS_ROS2, NodeClient, Processes, clean_dead_segments, ros_domain

from cogplan.ros2.environment import ros2_installed

HERE = Path(__file__).parent
REQUIRED = os.environ.get("COGPLAN_REQUIRE_ROS2") == "1"
NEEDS_INTERFACES = "needs the typed interfaces: cogplan ros2 --build-interfaces (.ci/run builds them)"


def pytest_collection_modifyitems(config, items):
    """Tests marked ros2 (or interfaces) skipped where ROS 2 (or the typed action) is not installed, an error where
    it is required; each module here in one xdist worker, as its tests share the module's node and performer."""
    absent = {mark: why for mark, why, present in (
        ("ros2", NEEDS_ROS2, ros2_installed()),
        ("interfaces", NEEDS_INTERFACES, importlib.util.find_spec("cogplan_interfaces") is not None)) if not present}
    wanted = {mark: why for mark, why in absent.items() if any(item.get_closest_marker(mark) for item in items)}
    if REQUIRED and wanted:
        raise pytest.UsageError(f"COGPLAN_REQUIRE_ROS2=1, but the ROS 2 tests cannot run: {'; '.join(wanted.values())}")
    for item in items:
        for mark, why in wanted.items():
            if item.get_closest_marker(mark):
                item.add_marker(pytest.mark.skip(reason=why))
        if item.path.parent == HERE:
            item.add_marker(pytest.mark.xdist_group(f"ros2-{item.path.stem}"))


@pytest.fixture(scope="module")
def domain():
    with ros_domain() as held:
        yield held


@pytest.fixture(scope="module")
def processes(domain, tmp_path_factory):
    started = Processes(tmp_path_factory.mktemp("ros2"))
    yield started
    started.stop_all()


@pytest.fixture(scope="module")
def client_for(domain):
    """client_for(namespace="") -> a NodeClient in the module's domain, closed at the end."""
    made = []

    def make(namespace: str = "") -> NodeClient:
        made.append(NodeClient(domain, namespace))
        return made[-1]

    yield make
    for client in made:
        client.close()


def pytest_sessionfinish(session, exitstatus):
    clean_dead_segments()
