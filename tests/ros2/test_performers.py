"""Remote performers on real DDS: `cogplan ros2 --performers remote` in one process, `cogplan perform` in another,
killed with SIGKILL mid-action and restarted; cancel, the queue and busy on a run slow enough to catch."""

import signal
import time

import pytest

from rosnodes import wait_for

pytestmark = [pytest.mark.ros2, pytest.mark.slow]

ACTION_S = 1.0  # each action of the symbolic performer takes this long: a run to catch mid-action
HEARTBEAT_LIMIT_S = 1.0
SEED = "Pick up the red cup and place it on the table"
PERFORMER = ("perform", "--backend", "symbolic", "--action-time", str(ACTION_S))


@pytest.fixture(scope="module")
def node(processes):
    return processes.start("ros2", "--performers", "remote", "--queue", "1",
                           "--heartbeat-limit", str(HEARTBEAT_LIMIT_S), "--performer-wait", "60")


@pytest.fixture(scope="module")
def client(node, client_for):
    client = client_for()
    client.connect()
    return client


@pytest.fixture(scope="module")
def performer(processes):
    """The performer process of the moment: started by the first test, killed and started again by others."""
    return {"process": None, "start": lambda: processes.start(*PERFORMER)}


def running(performer):
    if performer["process"] is None or performer["process"].process.poll() is not None:
        performer["process"] = performer["start"]()
    return performer["process"]


def action_started(client, id):
    return wait_for(lambda: any(e["kind"] == "action_start" for e in client.find(client.feedback, id)),
                    f"an action of {id!r} to start", 30)


def test_a_command_waits_for_its_performer_saying_so_then_succeeds(node, client, performer):
    assert node.ready["backend"] == "remote" and node.ready["performer"] == "robot"
    client.send_json("pick up the ball", "early")
    waiting = wait_for(lambda: [e for e in client.find(client.feedback, "early") if e["kind"] == "waiting"],
                       "the node to say it waits", 10)
    assert "waiting for performer 'robot'" in waiting[0]["message"] and waiting[0]["seq"] == 0
    assert not client.find(client.results, "early")
    running(performer)
    result = client.result("early", 60)
    assert result["success"], result["error"]
    assert result["backend"] == "remote" and "(holding ball)" in result["final_state"]
    kinds = [e["kind"] for e in client.events("early")]
    assert kinds.index("run_start") > kinds.index("waiting")
    assert any(e["kind"] == "feedback" and "of 1 s" in e["message"] for e in client.events("early"))


def test_a_command_succeeds_with_the_performer_in_another_process(client, performer):
    running(performer)
    result = client.run("put the ball on the sofa", id="remote", timeout=60)
    assert result["success"], result["error"]
    assert result["plan"] == ["(navigate sofa sofa)"] or "(on ball sofa)" in result["final_state"]
    wait_for(lambda: "(on ball sofa)" in client.latest_state(), "the state the performer perceives")


def test_cancel_halts_the_running_command_and_drops_the_one_waiting_while_a_third_is_busy(client, performer):
    running(performer)
    client.send_json(SEED, "long")
    action_started(client, "long")
    client.send_json("pick up the ball", "waits")
    client.send_json("pick up the ball", "refused")
    refused = client.result("refused", 10)
    assert refused["error"]["kind"] == "busy" and "1 waiting" in refused["error"]["message"]
    asked = time.monotonic()
    answer = client.call("cancel")
    assert answer.success and "stopped" in answer.message and "dropped 1 waiting" in answer.message
    stopped = client.result("long", 10)
    assert time.monotonic() - asked < 3.0
    assert stopped["success"] is False and stopped["error"]["kind"] == "interrupted"
    assert any(step["status"] == "cancelled" for step in stopped["steps"])
    dropped = client.result("waits", 10)
    assert dropped["error"]["kind"] == "interrupted" and "before it ran" in dropped["error"]["message"]
    assert client.call("reset").success  # the performer's world back to the start too
    wait_for(lambda: "(on red_cup counter)" in client.latest_state(), "the state after the reset")


def test_a_performer_killed_mid_action_fails_the_command_within_the_heartbeat_limit(node, client, performer):
    process = running(performer)
    client.send_json(SEED, "killed")
    action_started(client, "killed")
    time.sleep(0.3)  # well inside the action
    process.process.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    result = client.result("killed", 15)
    took = time.monotonic() - killed
    assert took < HEARTBEAT_LIMIT_S + 1.5, f"the result came {took:.2f} s after the kill"
    assert result["success"] is False and result["error"]["kind"] == "execution_failed"
    assert "performer 'robot' lost: no heartbeat" in result["error"]["message"]
    ended = [e for e in client.events("killed") if e["kind"] == "action_end"]
    assert "performer 'robot' lost" in ended[-1]["data"]["feedback"]
    assert node.process.poll() is None
    assert client.call("cancel").message == "nothing is running"  # the node still answers


def test_a_restarted_performer_is_perceived_afresh_and_the_next_command_succeeds(client, performer):
    process = running(performer)
    assert process.process.poll() is None and process.ready["boot"]
    wait_for(lambda: "(on red_cup counter)" in client.latest_state() and "(hand-empty)" in client.latest_state(),
             "the new performer's world on /cogplan/state")
    result = client.run(SEED, id="after-restart", timeout=60)
    assert result["success"], result["error"]
    assert "(on red_cup table)" in result["final_state"]


def test_a_performer_stopped_by_sigterm_mid_action_says_so_and_exits_0(client, performer):
    process = running(performer)
    client.send_json("put the red cup on the counter", "terminated")
    action_started(client, "terminated")
    assert process.stop(signal.SIGTERM) == 0
    result = client.result("terminated", 15)
    assert result["success"] is False and "performer shutting down" in " ".join(result["incidents"])
