"""`cogplan run --view`: the run served on loopback, its page's address printed, the run shown to who opens it."""

from __future__ import annotations

import json
import os
import re
import subprocess
import time

from serving import free_port
from websockets.sync.client import connect

from paths import COGPLAN


def test_run_view_prints_the_address_and_shows_the_run_to_the_page(tmp_path):
    port = free_port()
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path)}
    process = subprocess.Popen([str(COGPLAN), "run", "pick up the ball", "--backend", "symbolic", "--view",
                                "--port", str(port)], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = process.stderr.readline()
        address = re.search(r"http://127\.0\.0\.1:(\d+)/\?session=(\w+)", line)
        assert address and int(address.group(1)) == port, line
        kinds = []
        with connect(f"ws://127.0.0.1:{port}/api/sessions/{address.group(2)}/stream", open_timeout=10) as page:
            while not kinds or kinds[-1]["type"] != "run_end":
                kinds.append(json.loads(page.recv(timeout=60)))
        out, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
    assert [message["type"] for message in kinds][:2] == ["hello", "run_start"]  # the run waited for the page
    assert any(message["type"] == "tree" for message in kinds)
    assert kinds[-1]["result"]["success"] and kinds[-1]["result"]["plan"] == ["(navigate kitchen sofa)", "(pick ball sofa)"]
    assert process.returncode == 0 and out.startswith("Done: 'pick up the ball'") and "Traceback" not in err
    records = [json.loads(path.read_text()) for path in tmp_path.glob("*-pick-up-the-ball.json")]
    assert len(records) == 1 and records[0]["argv"][0] == "run" and records[0]["success"]


def test_run_view_without_a_page_runs_after_a_while_all_the_same(tmp_path):
    started = time.monotonic()
    done = subprocess.run([str(COGPLAN), "run", "pick up the ball", "--backend", "symbolic", "--view", "--port", "0",
                           "--json"], stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120,
                          env={**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path)})
    assert done.returncode == 0 and json.loads(done.stdout)["success"]
    assert time.monotonic() - started >= 10  # it waited for a page that did not come
