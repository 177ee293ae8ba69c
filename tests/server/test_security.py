"""cogplan serve made safe to expose, against real servers: the Host and Origin checks, the scenes a request may
name, TLS with a client that verifies the certificate, the token kept out of the log, and the warning off loopback."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from serving import launched, wait_until
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from cogplan.world.scene import domains_root
from paths import COGPLAN

WAREHOUSE = domains_root() / "warehouse" / "scenes" / "warehouse.toml"
DEPOT = WAREHOUSE.read_text().replace('name = "warehouse"', 'name = "depot"')  # a scene file of one's own
DASHBOARD = "https://dashboard.example"
TOKEN = "a-token-for-the-security-tests"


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


def test_a_loopback_client_is_given_the_paths_of_the_trace_and_record(guarded):
    status, result = guarded.request("POST", "/api/run", {"command": "pick up the ball"})
    assert Path(result["trace"]).is_file() and Path(result["record"]).is_file()
    assert result["trace_id"] == Path(result["trace"]).name and result["record_id"] == Path(result["record"]).name


def test_a_scene_path_is_refused_listing_the_named_scenes(guarded, tmp_path):
    readable = tmp_path / "depot.toml"
    readable.write_text(DEPOT)  # a good scene file the server could read
    for scene in ("/etc/passwd", "../../../../etc/passwd", str(readable), str(WAREHOUSE), "depot.toml"):
        for path, body in (("/api/sessions", {"scene": scene}), ("/api/run", {"command": "lift the red crate",
                                                                               "scene": scene})):
            status, answer = guarded.request("POST", path, body)
            assert status == 400 and answer["error"]["kind"] == "usage", (scene, answer)
            assert {"kitchen", "warehouse"} <= set(answer["error"]["candidates"])
            assert "scene_toml" in answer["error"]["message"] and "root:" not in json.dumps(answer)
    status, answer = guarded.request("POST", "/api/sessions", {"scene": "no-such-room"})
    assert status == 400 and "no scene named 'no-such-room'" in answer["error"]["message"]
    status, session = guarded.request("POST", "/api/sessions", {"scene": "warehouse"})
    assert status == 201 and session["scene"] == "warehouse"


def test_scene_toml_in_the_request_is_read_as_a_scene_file_is(guarded):
    status, session = guarded.request("POST", "/api/sessions", {"scene_toml": DEPOT})
    assert status == 201 and session["scene"] == "depot" and session["backend"] == "symbolic"
    status, result = guarded.request("POST", f"/api/sessions/{session['id']}/commands",
                                     {"command": "move the red crate to dock 1"})
    assert result["success"] and "(stored red_crate dock_1)" in result["final_state"]
    status, result = guarded.request("POST", "/api/run", {"command": "scan the green crate", "scene_toml": DEPOT})
    assert status == 200 and result["success"]
    refused = {
        "not TOML": "name = [unclosed",
        "malformed": DEPOT + '\n[objects.ghost]\ntype = "spaceship"\n',
        "not installed": DEPOT.replace('domain = "warehouse"', 'domain = "../../../tmp/elsewhere"'),
        "names no domain": DEPOT.replace('domain = "warehouse"', ""),
    }
    for why, text in refused.items():
        status, answer = guarded.request("POST", "/api/sessions", {"scene_toml": text})
        assert status == 400 and answer["error"]["kind"] == "usage" and why in answer["error"]["message"], answer
    status, answer = guarded.request("POST", "/api/sessions", {"scene_toml": DEPOT, "scene": "kitchen"})
    assert status == 400 and "not both" in answer["error"]["message"]
    status, answer = guarded.request("POST", "/api/sessions", {"scene_toml": DEPOT + "#" * 300_000})
    assert status == 422 and answer["error"]["fields"] == ["scene_toml"]


def test_run_server_with_a_scene_file_sends_its_content(guarded, tmp_path):
    scene = tmp_path / "depot.toml"
    scene.write_text(DEPOT)
    done = subprocess.run([str(COGPLAN), "run", "move the blue crate to dock 2", "--server", guarded.url, "--scene",
                           str(scene), "--json"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "(stored blue_crate dock_2)" in json.loads(done.stdout)["final_state"]


@pytest.fixture(scope="module")
def scene_folder(tmp_path_factory):
    """A `cogplan serve --scene-dir` and its folder: rooms/depot.toml in it, a link out of it, a scene beside it."""
    root = tmp_path_factory.mktemp("scene-dir")
    folder = root / "scenes"
    (folder / "rooms").mkdir(parents=True)
    (folder / "rooms" / "depot.toml").write_text(DEPOT)
    (root / "outside.toml").write_text(DEPOT.replace('"depot"', '"outside"'))
    (folder / "escape.toml").symlink_to(root / "outside.toml")
    with launched(root, "--backend", "symbolic", "--scene-dir", str(folder)) as served:
        yield served, folder


def test_with_a_scene_dir_only_the_files_under_it_are_read(scene_folder):
    served, folder = scene_folder
    for scene in ("rooms/depot.toml", str(folder / "rooms" / "depot.toml"), "rooms/../rooms/depot.toml"):
        status, session = served.request("POST", "/api/sessions", {"scene": scene})
        assert status == 201 and session["scene"] == "depot", (scene, session)
    assert served.request("POST", "/api/sessions", {"scene": "kitchen"})[1]["scene"] == "kitchen"
    for scene in ("../outside.toml", "escape.toml", str(folder.parent / "outside.toml"), "/etc/passwd"):
        status, answer = served.request("POST", "/api/sessions", {"scene": scene})
        assert status == 400 and "not under the server's scene folder" in answer["error"]["message"], (scene, answer)
    status, answer = served.request("POST", "/api/sessions", {"scene": "rooms/missing.toml"})
    assert status == 400 and "rooms/depot.toml" in answer["error"]["candidates"]
    assert "escape.toml" not in answer["error"]["candidates"]
    assert str(folder) not in answer["error"]["message"]  # the server's folder is its own business


def _certificates(folder: Path) -> tuple[Path, Path, Path]:
    """A private certificate authority, and a certificate it signed for localhost and 127.0.0.1 with its key."""
    if shutil.which("openssl") is None:
        why = "the HTTPS test makes its certificates with the openssl command: apt-get install openssl"
        if os.environ.get("CI"):
            pytest.fail(why)
        pytest.skip(why)
    ca, ca_key, cert, key, request = (folder / name for name in ("ca.pem", "ca.key", "server.pem", "server.key",
                                                                 "server.csr"))
    extensions = folder / "server.ext"
    extensions.write_text("subjectAltName = DNS:localhost, IP:127.0.0.1\nbasicConstraints = CA:FALSE\n"
                          "keyUsage = digitalSignature, keyEncipherment\nextendedKeyUsage = serverAuth\n"
                          "subjectKeyIdentifier = hash\nauthorityKeyIdentifier = keyid\n")
    new_key = ["-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"]
    for command in (
        ["req", "-x509", *new_key, "-keyout", ca_key, "-out", ca, "-days", "2", "-subj", "/CN=cogplan test CA"],
        ["req", *new_key, "-keyout", key, "-out", request, "-subj", "/CN=localhost"],
        ["x509", "-req", "-in", request, "-CA", ca, "-CAkey", ca_key, "-set_serial", "2", "-days", "2",
         "-out", cert, "-extfile", extensions],
    ):
        subprocess.run(["openssl", *map(str, command)], check=True, capture_output=True, timeout=60)
    return ca, cert, key


def test_https_and_wss_and_a_client_that_refuses_an_unknown_certificate(tmp_path):
    ca, cert, key = _certificates(tmp_path)
    with launched(tmp_path, "--backend", "symbolic", "--tls-cert", str(cert), "--tls-key", str(key),
                  cafile=ca) as served:
        assert served.url.startswith("https://127.0.0.1:")
        status, session = served.request("POST", "/api/sessions", {})
        assert status == 201
        with connect(_stream_url(served, session["id"]), ssl=served.context, open_timeout=10) as websocket:
            assert json.loads(websocket.recv(timeout=10))["type"] == "hello"
        command = [str(COGPLAN), "run", "pick up the ball", "--backend", "symbolic", "--server", served.url]
        env = {key: value for key, value in os.environ.items() if key != "COGPLAN_CAFILE"}
        untrusted = subprocess.run(command, capture_output=True, text=True, timeout=60, env=env)
        assert untrusted.returncode != 0 and untrusted.stdout == ""
        assert "is not trusted" in untrusted.stderr and "--cafile" in untrusted.stderr
        assert "Traceback" not in untrusted.stderr
        trusted = subprocess.run(command + ["--cafile", str(ca)], capture_output=True, text=True, timeout=60, env=env)
        assert trusted.returncode == 0 and trusted.stdout.startswith("Done:"), trusted.stderr
    assert "plain HTTP" not in served.output()


def test_off_loopback_the_server_warns_of_clear_text_and_keeps_the_token_out_of_its_log(tmp_path):
    token_file = tmp_path / "token"
    token_file.write_text(TOKEN + "\n")
    token_file.chmod(0o600)
    env = {"COGPLAN_TOKEN": "", "COGPLAN_TOKEN_FILE": str(token_file)}
    with launched(tmp_path, "--host", "0.0.0.0", "--backend", "symbolic", "--access-log", env=env) as served:
        assert served.request("POST", "/api/sessions", {})[0] == 401  # the token of the file is needed
        status, session = served.request("POST", "/api/sessions", {}, token=TOKEN)
        assert status == 201
        served.request("GET", f"/api/sessions/{session['id']}?token={TOKEN}")
        for wrong in ({"path": f"/api/sessions/{session['id']}?token=not-{TOKEN}"},
                      {"path": f"/api/sessions/{session['id']}", "token": f"not-{TOKEN}"},
                      {"path": f"/api/sessions/{session['id']}", "token": TOKEN[:-1]}):  # one character short
            status, answer = served.request("GET", **wrong)
            assert status == 401 and TOKEN[:-1] not in json.dumps(answer)  # a token is never echoed
        with connect(_stream_url(served, session["id"]) + f"?token={TOKEN}", open_timeout=10) as websocket:
            assert json.loads(websocket.recv(timeout=10))["type"] == "hello"
        assert served.request("GET", "/api/health", headers={"Host": "evil.example"})[0] == 421
        done = subprocess.run([str(COGPLAN), "run", "pick up the ball", "--backend", "symbolic", "--server",
                               served.url], capture_output=True, text=True, timeout=60, env={**os.environ, **env})
        assert done.returncode == 0, done.stderr  # the client reads the token file too
        wait_until(lambda: "[hidden]" in served.output(), "the access log", 10)
    output = served.output()
    assert "warning: serving plain HTTP on 0.0.0.0" in output and "--tls-cert" in output
    assert TOKEN not in output and f'"GET /api/sessions/{session["id"]}?token=[hidden]" 200' in output


@pytest.mark.parametrize("mode, problem", [(0o644, "chmod 600"), (0o640, "chmod 600"), (None, "cannot read")])
def test_a_token_file_others_may_read_or_that_is_missing_is_refused(tmp_path, capfd, monkeypatch, mode, problem):
    from cogplan.cli import main

    token_file = tmp_path / "token"
    if mode is not None:
        token_file.write_text(TOKEN)
        token_file.chmod(mode)
    monkeypatch.delenv("COGPLAN_TOKEN", raising=False)
    monkeypatch.setenv("COGPLAN_TOKEN_FILE", str(token_file))
    status = main(["serve", "--port", "0"])
    err = capfd.readouterr().err
    assert status == 2 and problem in err and "COGPLAN_TOKEN_FILE" in err and TOKEN not in err


@pytest.mark.parametrize("options, problem", [
    (["--tls-cert", "server.pem"], "go together"),
    (["--tls-cert", "missing.pem", "--tls-key", "missing.key"], "cannot serve TLS"),
    (["--allowed-host", "*"], "--token"),
    (["--allowed-origin", "evil.example"], "--allowed-origin takes an origin"),
    (["--scene-dir", "no-such-folder"], "is not a folder"),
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
