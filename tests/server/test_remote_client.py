"""A client on another machine is shown no path of the server's own: a network namespace the test makes stands for
that machine, with a veth pair between it and this one.

How it is made (as root, with iproute2's `ip`; PID is the test process's id):

    ip netns add cogplan-PID                              # a network stack of its own: interfaces, addresses, routes
    ip link add cpvhPID type veth peer name cpvnPID       # a virtual cable with two ends
    ip link set cpvnPID netns cogplan-PID                 # one end into the namespace
    ip addr add 10.213.X.1/30 dev cpvhPID                 # the host's end, then `ip link set cpvhPID up`
    ip netns exec cogplan-PID ip addr add 10.213.X.2/30 dev cpvnPID   # the namespace's end, up, and its lo up

The /30 is private: one block of four addresses of 10.213.0.0/16, chosen by the process id. The server is
bound to the host's end (`cogplan serve --host 10.213.X.1 --token TOKEN`), so what the namespace sends it
arrives from 10.213.X.2, not from a loopback address; the client runs in the namespace with
`ip netns exec cogplan-PID python -c CLIENT` and `ip netns exec cogplan-PID cogplan run --server …`. The
namespace (and with it its end of the cable) and the host's end are deleted when the test ends, whether it
passed or failed. Without root, `ip` or the right to make a namespace the test cannot run and says what it needs:
skipped, or failed where $CI is set (.ci/run installs iproute2).
"""

from __future__ import annotations

import ipaddress
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from serving import launched

import cogplan
from cogplan.world.scene import domains_root

from paths import COGPLAN

TOKEN = "a-token-for-the-remote-client"
NETWORK = ipaddress.ip_network("10.213.0.0/16")
# The client in the namespace: a session, a command while it watches the live feed, then everything that
# tells of the run (the answer, the feed's run_end, a late viewer's hello, /last, the trace, a one-shot run),
# and the answers to requests refused (a scene path, a malformed scene_toml, a trace id that is a path).
CLIENT = r"""
import json, sys, urllib.error, urllib.request
from websockets.sync.client import connect

url, token = sys.argv[1], sys.argv[2]

def call(method, path, body=None):
    data = json.dumps(body).encode() if body is not None else None
    headers = {"Authorization": "Bearer " + token, "Content-Type": "application/json"}
    with urllib.request.urlopen(urllib.request.Request(url + path, data, headers, method=method), timeout=60) as got:
        return json.loads(got.read())

def refused(method, path, body=None):
    try:
        call(method, path, body)
    except urllib.error.HTTPError as error:
        return {"status": error.code, **json.loads(error.read())}
    raise SystemExit(f"{method} {path} was not refused")

session = call("POST", "/api/sessions", {})
path = "/api/sessions/" + session["id"]
stream = url.replace("http", "ws", 1) + path + "/stream?token=" + token
with connect(stream, open_timeout=10, proxy=None) as live:
    json.loads(live.recv(timeout=10))
    command = call("POST", path + "/commands", {"command": "pick up the ball"})
    ended = json.loads(live.recv(timeout=30))
    while ended["type"] != "run_end":
        ended = json.loads(live.recv(timeout=30))
with connect(stream, open_timeout=10, proxy=None) as late:
    hello = json.loads(late.recv(timeout=10))
print(json.dumps({"command": command, "run_end": ended, "hello": hello, "last": call("GET", path + "/last"),
                  "trace": call("GET", path + "/trace"),
                  "by_id": call("GET", path + "/trace?trace_id=" + command["trace_id"]),
                  "one_shot": call("POST", "/api/run", {"command": "pick up the ball", "account": True}),
                  "refusals": [refused("POST", "/api/sessions", {"scene": "/etc/passwd"}),
                               refused("POST", "/api/sessions", {"scene_toml": "domain = 'kitchen'\n[objects.x]"}),
                               refused("GET", path + "/trace?trace_id=../../etc/passwd")]}))
"""


@dataclass(frozen=True)
class OtherMachine:
    """A network namespace joined to this machine by a veth pair: its name and the two ends' addresses."""

    name: str
    server_address: str  # this machine's end
    client_address: str  # the namespace's end

    def run(self, command: list[str], timeout: float = 120) -> subprocess.CompletedProcess:
        return subprocess.run(["ip", "netns", "exec", self.name, *command], capture_output=True, text=True,
                              timeout=timeout)


def cannot_run(why: str) -> None:
    """The test cannot run here, and says why: a failure on CI (which runs as root with iproute2), a skip elsewhere."""
    if os.environ.get("CI"):
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture
def other_machine():
    if os.geteuid() != 0:
        cannot_run("a client on another machine is played by a network namespace, which needs root "
                   "(ip netns add, ip link add … type veth): run the tests as root, as CI does")
    if shutil.which("ip") is None:
        cannot_run("a client on another machine is played by a network namespace, made with iproute2's ip "
                   "command: apt-get install iproute2 (.ci/run installs it)")
    pid = os.getpid()
    block = NETWORK.network_address + (pid % (NETWORK.num_addresses // 4)) * 4
    machine = OtherMachine(f"cogplan-{pid}", str(block + 1), str(block + 2))
    host_end, namespace_end = f"cpvh{pid}", f"cpvn{pid}"
    inside = ["ip", "netns", "exec", machine.name]
    try:
        made = subprocess.run(["ip", "netns", "add", machine.name], capture_output=True, text=True)
        if made.returncode != 0:
            cannot_run(f"cannot make a network namespace here (ip netns add: {made.stderr.strip()}); it needs root "
                       "with CAP_SYS_ADMIN and CAP_NET_ADMIN, which a restricted container may not give")
        for step in (
            ["ip", "link", "add", host_end, "type", "veth", "peer", "name", namespace_end],
            ["ip", "link", "set", namespace_end, "netns", machine.name],
            ["ip", "addr", "add", f"{machine.server_address}/30", "dev", host_end],
            ["ip", "link", "set", host_end, "up"],
            [*inside, "ip", "addr", "add", f"{machine.client_address}/30", "dev", namespace_end],
            [*inside, "ip", "link", "set", namespace_end, "up"],
            [*inside, "ip", "link", "set", "lo", "up"],
        ):
            done = subprocess.run(step, capture_output=True, text=True)
            assert done.returncode == 0, f"{' '.join(step)}: {done.stderr.strip()}"
        yield machine
    finally:
        subprocess.run(["ip", "netns", "del", machine.name], capture_output=True)  # its end of the pair goes with it
        subprocess.run(["ip", "link", "del", host_end], capture_output=True)  # already gone, unless the move failed
        left = subprocess.run(["ip", "-o", "link", "show"], capture_output=True, text=True).stdout
        assert host_end not in left and machine.name not in subprocess.run(
            ["ip", "netns", "list"], capture_output=True, text=True).stdout


def test_a_client_on_another_machine_is_shown_ids_not_paths(other_machine, tmp_path):
    address = other_machine.server_address
    with launched(tmp_path, "--host", address, "--token", TOKEN, "--backend", "symbolic", "--access-log",
                  host=address) as served:
        client = other_machine.run([sys.executable, "-c", CLIENT, served.url, TOKEN])
        assert client.returncode == 0, client.stderr
        cli = other_machine.run([str(COGPLAN), "run", "pick up the ball", "--server", served.url, "--token", TOKEN,
                                 "--json"])
        assert cli.returncode == 0, cli.stderr
    seen, one_shot = json.loads(client.stdout), json.loads(cli.stdout)
    runs = tmp_path / "runs"
    assert f"{other_machine.client_address}:" in served.output()  # the access log: from the namespace, not loopback
    for folder in (tmp_path, domains_root(), Path(cogplan.__file__).parent):  # the runs folder, the scenes, the code
        assert str(folder) not in client.stdout + cli.stdout, folder
    assert [refusal["status"] for refusal in seen["refusals"]] == [400, 400, 404]
    command = seen["command"]
    assert command["success"] and (runs / command["trace_id"]).is_file() and (runs / command["record_id"]).is_file()
    for result in (command, seen["run_end"]["result"], seen["hello"]["result"], seen["last"]["result"]):
        assert result["trace_id"] == command["trace_id"] and result["record_id"] == command["record_id"]
        assert "trace" not in result and "record" not in result
    for result in (seen["one_shot"]["result"], one_shot):
        assert "trace" not in result and "record" not in result and (runs / result["record_id"]).is_file()
    assert seen["trace"] == seen["by_id"] and seen["trace"]["trace_id"] == command["trace_id"]
    kinds = [event["kind"] for event in seen["trace"]["events"]]
    assert kinds[0] == "run_start" and kinds[-1] == "run_end" and "action_end" in kinds
    assert seen["one_shot"]["result"]["success"] and seen["one_shot"]["account"].startswith("Done:")
    assert one_shot["success"]
    assert f"warning: serving plain HTTP on {address}" in served.output()  # off loopback without TLS
