"""cogplan serve's API against a real server: sessions, commands, their live feed, and every refusal."""

from __future__ import annotations

import json
import threading
import time
import urllib.request

import pytest
from serving import launched, request
from websockets.sync.client import connect

COMMAND = "Pick up the red cup and place it on the table"
SLOW = "heat the tomato in the microwave and put it on the table"  # a minute of simulated heating
DELIVERY = ["(navigate kitchen counter)", "(pick red_cup counter)", "(navigate counter table)", "(place red_cup table)"]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """The URL of a `cogplan serve` with its defaults, for this module's tests."""
    with launched(tmp_path_factory.mktemp("serve")) as served:
        yield served.url


@pytest.fixture
def api(server):
    """api("POST", "/api/sessions", {...}) -> (status, JSON answer)."""
    return lambda method, path, body=None: request(method, server + path, body)


def _stream(server: str, session_id: str):
    return connect(server.replace("http://", "ws://") + f"/api/sessions/{session_id}/stream", open_timeout=10)


def _until(websocket, kind: str, limit_s: float = 120.0) -> list[dict]:
    """The messages received up to and including the first of `kind`."""
    messages, deadline = [], time.monotonic() + limit_s
    while time.monotonic() < deadline:
        message = json.loads(websocket.recv(timeout=limit_s))
        messages.append(message)
        if message["type"] == kind:
            return messages
    raise AssertionError(f"no {kind} message within {limit_s} s")


def test_a_session_runs_a_command_and_keeps_its_world(api):
    status, session = api("POST", "/api/sessions", {"backend": "symbolic"})
    assert status == 201 and session["backend"] == "symbolic" and session["scene"] == "kitchen"
    path = f"/api/sessions/{session['id']}"
    status, result = api("POST", f"{path}/commands", {"command": COMMAND})
    assert status == 200
    assert result["success"] is True and result["error"] is None and result["plan"] == DELIVERY
    assert result["goals"] == [["(holding red_cup)"], ["(on red_cup table)"]]
    assert "(on red_cup table)" in result["final_state"] and result["session"] == session["id"]
    # the world carries over: the cup is on the table now, and "it" is the cup
    assert "(on red_cup table)" in api("GET", f"{path}/state")[1]["state"]
    status, again = api("POST", f"{path}/commands", {"command": "put it on the counter"})
    assert again["success"] and again["plan"][-1] == "(place red_cup counter)"
    status, last = api("GET", f"{path}/last")
    assert last["command"] == "put it on the counter" and last["account"].startswith("Done:")
    status, tree = api("GET", f"{path}/tree")
    names = {node["name"]: node["status"] for node in tree["tree"]["behaviours"].values()}
    assert names["(place red_cup counter)"] == "SUCCESS"
    assert api("DELETE", path)[0] == 204
    status, gone = api("GET", path)
    assert status == 404 and gone["error"]["kind"] == "not_found"


def test_the_result_is_what_run_json_prints(api, tmp_path):
    import subprocess

    from paths import COGPLAN

    local = subprocess.run([str(COGPLAN), "run", COMMAND, "--backend", "symbolic", "--json"], capture_output=True,
                           text=True, env={**__import__("os").environ, "COGPLAN_RUNS_DIR": str(tmp_path)})
    expected = json.loads(local.stdout)
    status, served = api("POST", "/api/run", {"command": COMMAND, "backend": "symbolic"})
    assert status == 200
    assert set(expected) - {"trace", "record"} <= set(served)
    for key in ("command", "goals", "plan", "success", "final_state", "replans", "plans", "backend", "tidied", "error"):
        assert served[key] == expected[key], key


def test_the_stream_shows_every_tick_plan_step_and_the_account(api, server):
    status, session = api("POST", "/api/sessions", {"backend": "symbolic"})
    with _stream(server, session["id"]) as websocket:
        hello = json.loads(websocket.recv(timeout=10))
        assert hello["type"] == "hello" and hello["session"]["id"] == session["id"] and hello["result"] is None
        answer = {}
        sender = threading.Thread(target=lambda: answer.update(
            api("POST", f"/api/sessions/{session['id']}/commands", {"command": COMMAND})[1]))
        sender.start()
        messages = _until(websocket, "run_end")
        sender.join(timeout=30)
    kinds = [message["type"] for message in messages]
    assert kinds[0] == "run_start" and kinds[-1] == "run_end"
    seen = {(node["name"], node["status"]) for message in messages if message["type"] == "tree"
            for node in message["tree"]["behaviours"].values()}
    assert {("(pick red_cup counter)", "RUNNING"), ("(pick red_cup counter)", "SUCCESS")} <= seen
    steps = [message["step"] for message in messages if message["type"] == "plan" and message["step"] is not None]
    assert steps[:2] == [0, 1]  # the current step moves along the plan
    events = [message["event"]["kind"] for message in messages if message["type"] == "event"]
    assert "action_start" in events and "action_end" in events and "state" in events
    assert messages[-1]["result"] == answer
    assert messages[-1]["account"].startswith("Done:") and "(on red_cup table)" in messages[-1]["account"]


def test_a_late_viewer_catches_up_from_hello(api, server):
    status, session = api("POST", "/api/sessions", {"backend": "symbolic"})
    api("POST", f"/api/sessions/{session['id']}/commands", {"command": COMMAND})
    with _stream(server, session["id"]) as websocket:
        hello = json.loads(websocket.recv(timeout=10))
    assert hello["result"]["plan"] == DELIVERY and hello["account"].startswith("Done:")
    assert hello["plan"]["plans"][-1] == DELIVERY[2:] or hello["plan"]["plans"][0] == DELIVERY[:2]
    assert {event["kind"] for event in hello["trace"]} >= {"plan", "action_start", "action_end"}
    assert all(node["status"] == "SUCCESS" for node in hello["tree"]["behaviours"].values()
               if node["name"].startswith(("1.", "2.")))


def test_a_command_that_is_not_understood_is_a_result_and_the_server_goes_on(api):
    status, result = api("POST", "/api/run", {"command": "put the purple elephant on the table", "backend": "symbolic"})
    assert status == 200 and result["success"] is False and result["error"]["kind"] == "unknown_object"
    status, health = api("GET", "/api/health")
    assert status == 200 and health["status"] == "ok"


@pytest.mark.parametrize("body, field", [
    ({}, "command"),
    ({"command": 3}, "command"),
    ({"command": ""}, "command"),
    ({"command": COMMAND, "colour": "red"}, "colour"),
    ({"command": COMMAND, "wait": "maybe"}, "wait"),
])
def test_a_malformed_command_is_422_naming_the_field(api, body, field):
    status, session = api("POST", "/api/sessions", {"backend": "symbolic"})
    status, answer = api("POST", f"/api/sessions/{session['id']}/commands", body)
    assert status == 422 and answer["error"]["kind"] == "invalid_request"
    assert field in answer["error"]["fields"] and field in answer["error"]["message"]
    assert "Traceback" not in json.dumps(answer)


def test_a_body_that_is_not_json_is_422(server):
    request = urllib.request.Request(server + "/api/sessions", b"{not json", {"Content-Type": "application/json"},
                                     method="POST")
    with pytest.raises(urllib.error.HTTPError) as refused:
        urllib.request.urlopen(request, timeout=10)
    assert refused.value.code == 422
    assert json.loads(refused.value.read())["error"]["kind"] == "invalid_request"


def test_an_oversized_body_is_413(api):
    status, answer = api("POST", "/api/run", {"command": "pick up the cup " * 10000})
    assert status == 413 and answer["error"]["kind"] == "too_large" and "65536" in answer["error"]["message"]


def test_settings_the_server_cannot_honour_are_refused_clearly(api):
    status, answer = api("POST", "/api/sessions", {"scene": "no-such-room"})
    assert status == 400 and answer["error"]["kind"] == "usage" and "no-such-room" in answer["error"]["message"]
    status, answer = api("POST", "/api/sessions", {"backend": "symbolic", "inject": ["grasp-slip"]})
    assert status == 400 and "pybullet" in answer["error"]["message"]
    status, answer = api("POST", "/api/sessions", {"backend": "gazebo"})
    assert status == 422 and "backend" in answer["error"]["fields"]
    assert api("POST", "/api/sessions/feedfeedfeed/commands", {"command": COMMAND})[0] == 404


@pytest.mark.pybullet
@pytest.mark.slow
def test_a_busy_session_is_409_and_cancel_halts_the_robot(api, server):
    status, session = api("POST", "/api/sessions", {"backend": "pybullet"})
    path = f"/api/sessions/{session['id']}"
    first = {}
    runner = threading.Thread(target=lambda: first.update(api("POST", f"{path}/commands", {"command": SLOW})[1]))
    with _stream(server, session["id"]) as websocket:
        json.loads(websocket.recv(timeout=10))  # hello
        runner.start()
        messages = _until(websocket, "run_start")
        status, busy = api("POST", f"{path}/commands", {"command": "pick up the ball"})
        assert status == 409 and busy["error"]["kind"] == "busy" and SLOW in busy["error"]["message"]
        messages += _until(websocket, "frame")  # the robot is moving and the camera shows it
        assert api("GET", path)[1]["running"] is True
        assert api("POST", f"{path}/cancel")[1] == {"cancelled": True}
        messages += _until(websocket, "run_end", limit_s=30)
    runner.join(timeout=30)
    assert first["success"] is False and first["error"]["kind"] == "interrupted"
    assert "(hot tomato)" not in first["final_state"]
    frames = [message["jpeg"] for message in messages if message["type"] == "frame"]
    assert frames and frames[0][:4] == "/9j/"  # base64 of a JPEG's first bytes
    assert api("POST", f"{path}/cancel")[1] == {"cancelled": False}  # nothing runs now
    status, again = api("POST", f"{path}/commands", {"command": COMMAND})  # the session is usable again
    assert status == 200 and again["success"] is True


def test_clients_in_sessions_of_their_own_are_all_answered_correctly(server):
    from cogplan.bench.serve import load_test

    summary = load_test(server, clients=4, commands=10)
    assert summary["answered"] == 40 and summary["lost"] == 0
    assert summary["correct"] == 40, summary["wrong"]
    assert summary["latency_ms"]["p50"] <= summary["latency_ms"]["p95"] <= summary["latency_ms"]["max"]


def test_the_openapi_page_is_served_with_its_assets_from_here(server):
    with urllib.request.urlopen(server + "/docs", timeout=10) as page:
        html = page.read().decode()
    scripts = [part.split('"')[0] for part in html.split('src="')[1:]]
    assert scripts and all(script.startswith("/") for script in scripts)  # no CDN
    for script in scripts:
        with urllib.request.urlopen(server + script, timeout=10) as asset:
            assert asset.status == 200 and len(asset.read()) > 10000
    with urllib.request.urlopen(server + "/openapi.json", timeout=10) as spec:
        paths = json.load(spec)["paths"]
    assert {"/api/sessions", "/api/sessions/{session_id}/commands", "/api/run", "/api/plan"} <= set(paths)
