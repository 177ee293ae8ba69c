"""Starting and stopping `cogplan serve`: loopback unless a token is given, the token checked, and a clean
stop on SIGTERM that halts the running command and closes its trace and record."""

from __future__ import annotations

import json
import signal
import subprocess
import threading
import time

import pytest
from serving import launched, wait_until

from cogplan.cli import main

TOKEN = "s3cret-token-for-tests"


def test_listening_off_loopback_needs_a_token(capfd):
    status = main(["serve", "--host", "0.0.0.0", "--port", "0", "--json"])
    captured = capfd.readouterr()
    assert status == 2
    assert "--token" in captured.err and "Traceback" not in captured.err + captured.out
    assert json.loads(captured.out)["error"]["kind"] == "usage"


def test_a_port_in_use_is_said_at_once(capfd):
    import socket

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        status = main(["serve", "--port", str(taken.getsockname()[1])])
    err = capfd.readouterr().err
    assert status == 2 and "in use" in err and "Traceback" not in err


def test_a_server_with_a_token_refuses_requests_without_it(tmp_path):
    with launched(tmp_path, "--token", TOKEN) as served:
        server, request = served.url, served.request
        assert request("GET", "/api/health")[0] == 200  # probes need no token
        status, answer = request("POST", "/api/sessions", {"backend": "symbolic"})
        assert status == 401 and answer["error"]["kind"] == "unauthorized"
        status, answer = request("POST", "/api/sessions", {"backend": "symbolic"}, token="not-the-token")
        assert status == 401 and answer["error"]["kind"] == "unauthorized"
        status, session = request("POST", "/api/sessions", {"backend": "symbolic"}, token=TOKEN)
        assert status == 201
        status, result = request("POST", f"/api/sessions/{session['id']}/commands",
                                 {"command": "pick up the ball"}, token=TOKEN)
        assert status == 200 and result["success"]
        from websockets.exceptions import InvalidStatus
        from websockets.sync.client import connect

        stream = server.replace("http://", "ws://") + f"/api/sessions/{session['id']}/stream"
        with pytest.raises(InvalidStatus):
            connect(stream, open_timeout=10).close()
        with connect(stream + f"?token={TOKEN}", open_timeout=10) as websocket:
            assert json.loads(websocket.recv(timeout=10))["type"] == "hello"


@pytest.mark.pybullet
@pytest.mark.slow
def test_sigterm_halts_the_running_command_and_exits_cleanly(tmp_path):
    runs = tmp_path / "runs"
    with launched(tmp_path) as served:
        request = served.request
        status, session = request("POST", "/api/sessions", {"backend": "pybullet"})
        answer = {}
        sender = threading.Thread(target=lambda: answer.update(result=request(
            "POST", f"/api/sessions/{session['id']}/commands",
            {"command": "heat the tomato in the microwave and put it on the table"}, timeout=60)))
        sender.start()
        wait_until(lambda: request("GET", f"/api/sessions/{session['id']}")[1]["running"], "the command to start")
        process = served.process
        process.send_signal(signal.SIGTERM)
        status = process.wait(timeout=30)
        sender.join(timeout=30)
    assert status == 0, served.output()
    assert "stopping 1 running command" in served.output() and "Traceback" not in served.output()
    code, result = answer["result"]
    assert code == 200 and result["error"]["kind"] == "interrupted"
    record = json.loads(next(runs.glob("*-heat-the-tomato*.json")).read_text())
    assert record["error"]["kind"] == "interrupted" and record["argv"][0] == "serve"
    trace = [json.loads(line) for line in next(runs.glob("*.trace.jsonl")).read_text().splitlines()]
    assert trace[0]["kind"] == "run_start" and trace[-1]["kind"] == "run_end" and trace[-1]["success"] is False
    assert any(event["kind"] == "action_end" and event.get("status") == "cancelled" for event in trace)


def test_plan_and_run_send_the_work_to_a_server(tmp_path):
    from paths import COGPLAN

    with launched(tmp_path) as served:
        server, request = served.url, served.request
        env_run = subprocess.run([str(COGPLAN), "run", "pick up the ball", "--backend", "symbolic", "--server", server],
                                 capture_output=True, text=True, timeout=60)
        assert env_run.returncode == 0 and env_run.stdout.startswith("Done: 'pick up the ball'")
        unknown = subprocess.run([str(COGPLAN), "run", "pick up the purple elephant", "--backend", "symbolic",
                                  "--server", server, "--json"], capture_output=True, text=True, timeout=60)
        assert unknown.returncode == 4 and json.loads(unknown.stdout)["error"]["kind"] == "unknown_object"
        planned = subprocess.run([str(COGPLAN), "plan", "pick up the ball", "--json", "--server", server],
                                 capture_output=True, text=True, timeout=60)
        assert json.loads(planned.stdout)["plan"] == ["(navigate kitchen sofa)", "(pick ball sofa)"]
        shell = subprocess.run([str(COGPLAN), "shell", "--backend", "symbolic", "--json", "--server", server],
                               input="pick up the ball\n:state\nput it on the table\n", capture_output=True, text=True,
                               timeout=60)
        lines = [json.loads(line) for line in shell.stdout.splitlines()]
        assert lines[0]["success"] and "(holding ball)" in lines[1]["state"]
        assert lines[2]["plan"][-1] == "(place ball table)"  # "it" carried over on the server
        assert request("GET", "/api/sessions")[1] == []  # the shell closed its session


def test_no_server_at_the_address_is_a_clear_error(capfd):
    status = main(["run", "pick up the ball", "--backend", "symbolic", "--server", "http://127.0.0.1:9"])
    err = capfd.readouterr().err
    assert status != 0 and "no cogplan server answers at http://127.0.0.1:9" in err and "Traceback" not in err


def test_stopping_from_another_thread_delivers_all_that_was_published_and_closes_normally():
    from websockets.exceptions import ConnectionClosed
    from websockets.sync.client import connect

    from cogplan.server.run import ServeConfig, Server
    from cogplan.session import RunConfig

    server = Server(ServeConfig(port=0, defaults=RunConfig(backend="symbolic")))
    thread = server.start_in_background()
    session = server.sessions.open(RunConfig(backend="symbolic"))
    received, code = [], None
    with connect(f"{server.url.replace('http', 'ws')}/api/sessions/{session.id}/stream", open_timeout=10) as page:
        assert json.loads(page.recv(timeout=30))["type"] == "hello"
        for number in range(300):  # 6 MB, more than the socket holds: sending takes until the page reads
            session.feed.publish({"type": "note", "number": number, "padding": "x" * 20_000})
        stopping = threading.Thread(target=server.stop)  # at once, as `run --view` does when its run ends
        stopping.start()
        time.sleep(1.0)  # a page slow to read
        try:
            while True:
                received.append(json.loads(page.recv(timeout=30))["number"])
        except ConnectionClosed as closed:
            code = closed.rcvd.code if closed.rcvd else None
    stopping.join(timeout=30)
    thread.join(timeout=30)
    assert received == list(range(300)) and code == 1001 and not thread.is_alive()
