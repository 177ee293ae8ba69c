"""Start-up stays light: --help and usage errors import neither unified-planning nor spaCy."""

import json
import subprocess
import sys

import pytest

HEAVY = ("unified_planning", "spacy", "py_trees", "pybullet", "matplotlib", "rclpy")

PROBE = """
import contextlib, io, json, sys
from cogplan.cli import main
argv = json.loads(sys.argv[1])
with contextlib.redirect_stderr(io.StringIO()):
    try:
        status = main(argv)
    except SystemExit as exit:
        status = exit.code
print(json.dumps({"status": status, "loaded": [m for m in json.loads(sys.argv[2]) if m in sys.modules]}))
"""


def loaded_after(argv):
    done = subprocess.run([sys.executable, "-c", PROBE, json.dumps(argv), json.dumps(HEAVY)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.parametrize("argv, status", [
    (["--help"], 0),
    ([], 0),
    (["shell", "--help"], 0),
    (["ros2", "--help"], 0),
    (["perform", "--help"], 0),
    (["ros2", "--queue", "-1"], 2),
    (["perform", "--action-time", "soon"], 2),
    (["run"], 2),  # no command: a usage error
    (["plan", "pick up the ball", "--timeout", "soon"], 2),
    (["shell", "--retries", "0"], 2),
    (["bench", "planning", "--plot", "x.png"], 2),
    (["scene", "--generate", "3"], 2),
])
def test_help_and_usage_errors_load_nothing_heavy(argv, status):
    result = loaded_after(argv)
    assert result["status"] == status
    assert result["loaded"] == []
