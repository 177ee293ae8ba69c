"""docs/examples/ros2_performer.py, the plain-rclpy performer of docs/ros2.md, carries out a node's commands: it is
the file the docs show, under 100 lines, imports nothing of cogplan, and works against `cogplan ros2 --performers remote`."""

import ast
import json
import os
import signal
import subprocess
import sys

import pytest

from paths import PROJECT_ROOT
from rosnodes import wait_for

EXAMPLE = PROJECT_ROOT / "docs" / "examples" / "ros2_performer.py"
SEED = "Pick up the red cup and place it on the table"


def test_the_example_is_under_100_lines_plain_rclpy_and_the_one_the_docs_show():
    code = EXAMPLE.read_text()
    assert len(code.splitlines()) < 100
    imported = {alias.name.split(".")[0] for node in ast.walk(ast.parse(code)) if isinstance(node, ast.Import)
                for alias in node.names}
    imported |= {node.module.split(".")[0] for node in ast.walk(ast.parse(code))
                 if isinstance(node, ast.ImportFrom) and node.module}
    assert "rclpy" in imported and "std_msgs" in imported
    assert imported <= {"json", "sys", "time", "uuid", "rclpy", "std_msgs"}, "plain rclpy: nothing of cogplan"
    assert code.strip() in (PROJECT_ROOT / "docs" / "ros2.md").read_text(), "docs/ros2.md shows the file as it is"


@pytest.mark.ros2
@pytest.mark.slow
def test_the_example_performer_carries_out_the_seed_command_and_a_reset(processes, client_for, cogplan, tmp_path):
    status, scene, _ = cogplan("scene", "--json")
    assert status == 0
    (tmp_path / "scene.json").write_text(json.dumps(scene))
    node = processes.start("ros2", "--performers", "remote")
    with open(tmp_path / "performer.log", "w") as log:
        performer = subprocess.Popen([sys.executable, str(EXAMPLE), str(tmp_path / "scene.json")], stdout=log,
                                     stderr=subprocess.STDOUT, env=os.environ.copy(), start_new_session=True)
    try:
        client = client_for()
        client.connect()
        result = client.run(SEED, id="example", timeout=60)
        assert result["success"], result["error"]
        assert result["backend"] == "remote" and "(on red_cup table)" in result["final_state"]
        assert any(e["kind"] == "feedback" and "doing navigate" in e["message"] for e in client.events("example"))
        wait_for(lambda: "(on red_cup table)" in client.latest_state(), "the state the example reports")
        assert client.call("reset").success
        wait_for(lambda: "(on red_cup counter)" in client.latest_state(), "the example's world after the reset")
        assert node.process.poll() is None
    finally:
        performer.send_signal(signal.SIGINT)
        assert performer.wait(15) == 0, (tmp_path / "performer.log").read_text()
