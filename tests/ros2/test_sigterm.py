"""SIGTERM to `cogplan ros2` mid-command: the running command's result is published, the one waiting is answered,
and the node exits 0. A slow remote performer makes the run long enough to catch."""

import signal
import time

import pytest

from rosnodes import wait_for

pytestmark = [pytest.mark.ros2, pytest.mark.slow]


def test_sigterm_publishes_the_running_commands_result_and_exits_0(processes, client_for):
    node = processes.start("ros2", "--performers", "remote")
    performer = processes.start("perform", "--backend", "symbolic", "--action-time", "2")
    client = client_for()
    client.connect()
    client.send_json("Pick up the red cup and place it on the table", "running")
    client.send_json("pick up the ball", "waiting")
    wait_for(lambda: any(e["kind"] == "action_start" for e in client.find(client.feedback, "running")),
             "the command to start acting", 30)
    asked = time.monotonic()
    assert node.stop(signal.SIGTERM) == 0, node.output()
    took = time.monotonic() - asked
    result = client.result("running", 5)
    assert result["success"] is False and result["error"]["kind"] == "interrupted"
    assert any(step["status"] == "cancelled" for step in result["steps"])
    waiting = client.result("waiting", 5)
    assert waiting["error"]["kind"] == "interrupted" and "shut down before it ran" in waiting["error"]["message"]
    assert took < 10, f"the node took {took:.1f} s to stop"
    assert "Traceback" not in node.output() and "cogplan ros2: stopped" in node.output()
    assert performer.process.poll() is None  # the performer outlives its node, and is stopped cleanly after
    assert performer.stop(signal.SIGTERM) == 0
