"""Fixtures for the ROS 2 tests: a DDS domain per module, cogplan processes in it, and a plain rclpy client."""

import pytest

from rosnodes import NEEDS_ROS2, NodeClient, Processes, clean_dead_segments, ros_domain

from cogplan.ros2.environment import ros2_installed


def pytest_collection_modifyitems(config, items):
    """Every test here that talks DDS is marked ros2, and skipped, saying what it needs, where ROS 2 is not installed."""
    for item in items:
        if "ros2" in item.keywords and not ros2_installed():
            item.add_marker(pytest.mark.skip(reason=NEEDS_ROS2))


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
