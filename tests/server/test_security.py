"""cogplan serve made safe to expose, against real servers: the Host and Origin checks."""

from __future__ import annotations

import json
from urllib.parse import urlsplit

import pytest
from serving import launched, wait_until
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

DASHBOARD = "https://dashboard.example"


@pytest.fixture(scope="module")
def guarded(tmp_path_factory):
    """A `cogplan serve` on loopback that also answers to robot.example and takes requests from DASHBOARD's pages."""
    with launched(tmp_path_factory.mktemp("guarded"), "--backend", "symbolic", "--allowed-host", "robot.example",
                  "--allowed-origin", DASHBOARD, "--max-body", "1000000") as served:
        yield served


def _port(served) -> int:
    return urlsplit(served.url).port


def _stream_url(served, session_id: str) -> str:
    return served.url.replace("http", "ws", 1) + f"/api/sessions/{session_id}/stream"


def test_a_request_naming_another_host_is_refused_and_allowed_hosts_are_answered(guarded):
    port = _port(guarded)
    status, session = guarded.request("POST", "/api/sessions", {})
    evil = {"Host": f"evil.example:{port}"}  # what a browser sends after DNS rebinding evil.example to 127.0.0.1
    status, answer = guarded.request("POST", f"/api/sessions/{session['id']}/commands", {"command": "pick up the ball"},
                                     headers=evil)
    assert status == 421 and answer["error"]["kind"] == "host_not_allowed"
    assert "--allowed-host" in answer["error"]["message"]
    assert guarded.request("GET", f"/api/sessions/{session['id']}/state", headers=evil)[0] == 421
    assert guarded.request("GET", "/api/health", headers={"Host": "127.0.0.1.evil.example"})[0] == 421
    assert guarded.request("GET", f"/api/sessions/{session['id']}")[1]["command"] is None  # nothing ran
    for host in (f"robot.example:{port}", "ROBOT.Example.", f"localhost:{port}", f"[::1]:{port}", "127.0.0.1"):
        assert guarded.request("GET", "/api/health", headers={"Host": host})[0] == 200, host
    status, result = guarded.request("POST", f"/api/sessions/{session['id']}/commands",
                                     {"command": "pick up the ball"}, headers={"Host": f"robot.example:{port}"})
    assert status == 200 and result["success"]
    wait_until(lambda: "refused POST" in guarded.output() and "'evil.example:" in guarded.output(),
               "the refusal in the server's log", 10)


def test_a_page_of_another_site_may_not_drive_the_server_nor_open_its_feed(guarded):
    evil = {"Origin": "http://evil.example"}
    status, answer = guarded.request("POST", "/api/sessions", {}, headers=evil)
    assert status == 403 and answer["error"]["kind"] == "origin_not_allowed"
    assert "--allowed-origin" in answer["error"]["message"]
    status, session = guarded.request("POST", "/api/sessions", {})  # a program: no Origin
    assert status == 201
    path = f"/api/sessions/{session['id']}"
    assert guarded.request("POST", f"{path}/commands", {"command": "pick up the ball"}, headers=evil)[0] == 403
    assert guarded.request("DELETE", path, headers=evil)[0] == 403
    assert guarded.request("GET", path, headers=evil)[0] == 200  # reading is not changing
    for page in (guarded.url, f"http://localhost:{_port(guarded)}", DASHBOARD):
        status, result = guarded.request("POST", f"{path}/commands", {"command": "pick up the ball"},
                                         headers={"Origin": page})
        assert status == 200, (page, result)
    with pytest.raises(InvalidStatus) as refused:
        connect(_stream_url(guarded, session["id"]), origin="http://evil.example", open_timeout=10).close()
    assert refused.value.response.status_code == 403
    assert json.loads(refused.value.response.body)["error"]["kind"] == "origin_not_allowed"
    for origin in (guarded.url, DASHBOARD, None):
        with connect(_stream_url(guarded, session["id"]), origin=origin, open_timeout=10) as websocket:
            assert json.loads(websocket.recv(timeout=10))["type"] == "hello"
    wait_until(lambda: "refused WS" in guarded.output() and "Origin 'http://evil.example'" in guarded.output(),
               "the refusal in the server's log", 10)


@pytest.mark.parametrize("options, problem", [
    (["--allowed-host", "*"], "--token"),
    (["--allowed-origin", "evil.example"], "--allowed-origin takes an origin"),
])
def test_security_options_that_cannot_be_honoured_stop_the_server_before_it_starts(tmp_path, capfd, monkeypatch,
                                                                                   options, problem):
    from cogplan.cli import main

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("COGPLAN_TOKEN", raising=False)
    monkeypatch.delenv("COGPLAN_TOKEN_FILE", raising=False)
    status = main(["serve", "--port", "0", *options])
    err = capfd.readouterr().err
    assert status == 2 and problem in err and "Traceback" not in err
