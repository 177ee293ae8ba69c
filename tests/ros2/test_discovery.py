"""`--discovery` on `cogplan perform` and `cogplan ros2`: the discovery range the process's rclpy starts with is the
option's (localhost unless subnet is asked for), not what ROS_AUTOMATIC_DISCOVERY_RANGE said before."""

import subprocess

import pytest

from paths import COGPLAN

from cogplan.ros2.process import GIL_SWITCH_INTERVAL_S


@pytest.mark.ros2
@pytest.mark.parametrize("given, inherited, in_force", [
    ([], "SUBNET", "LOCALHOST"),  # the default overrides a range the environment would have opened
    (["--discovery", "localhost"], "SUBNET", "LOCALHOST"),
    (["--discovery", "subnet"], "LOCALHOST", "SUBNET"),
])
def test_the_performer_process_runs_with_the_range_of_its_option(processes, monkeypatch, given, inherited, in_force):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", inherited)
    performer = processes.start("perform", "--backend", "symbolic", "--name", f"d{len(processes.spawned)}", *given)
    assert performer.ready["discovery"] == in_force
    assert performer.ready["gil_switch_interval_s"] == pytest.approx(GIL_SWITCH_INTERVAL_S)  # not Python's 5 ms
    assert performer.stop() == 0


@pytest.mark.parametrize("command", ["ros2", "perform"])
def test_a_range_that_is_not_one_of_the_two_is_a_usage_error(command):
    done = subprocess.run([str(COGPLAN), command, "--discovery", "everywhere"], capture_output=True, text=True)
    assert done.returncode == 2
    assert "--discovery: invalid choice: 'everywhere' (choose from 'localhost', 'subnet')" in done.stderr
    assert "Traceback" not in done.stderr
