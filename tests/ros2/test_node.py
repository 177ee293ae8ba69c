"""`cogplan ros2` on real DDS over loopback: a plain rclpy client in this process, the node in another (symbolic)."""

import pytest

pytestmark = [pytest.mark.ros2, pytest.mark.slow]

SEED = "Pick up the red cup and place it on the table"
# Five commands that leave the kitchen as they found it, each with the goals its final state must show.
ROUND = [
    ("put the red cup on the table", "(on red_cup table)"),
    ("pick up the ball", "(holding ball)"),
    ("put it on the coffee table", "(on ball coffee_table)"),
    ("put the red cup on the counter", "(on red_cup counter)"),
    ("put the ball on the sofa", "(on ball sofa)"),
]


@pytest.fixture(scope="module")
def node(processes):
    return processes.start("ros2", "--backend", "symbolic")


@pytest.fixture(scope="module")
def client(node, client_for):
    client = client_for()
    client.connect()
    return client


def test_the_node_says_where_it_is_and_publishes_the_state_latched(node, client, client_for):
    assert node.ready["node"] == "/cogplan" and node.ready["backend"] == "symbolic"
    assert node.ready["discovery"] == "LOCALHOST"
    late = client_for()  # subscribes after the state was published: transient-local gives it the last one
    from rosnodes import wait_for

    state = wait_for(late.latest_state, "the latched state")
    assert "(on red_cup counter)" in state or "(on red_cup table)" in state
    assert not any(fact.startswith("(connected") for fact in state)  # static facts are left out, as in the API


def test_five_commands_get_five_right_results_with_their_feedback_in_order(client):
    for number, (command, goal) in enumerate(ROUND):
        result = client.run(command, id=f"round-{number}")
        assert result["id"] == f"round-{number}" and result["command"] == command
        assert result["success"], result["error"]
        assert goal in result["final_state"]
        events = client.events(f"round-{number}")
        assert [event["seq"] for event in events] == list(range(len(events)))
        kinds = [event["kind"] for event in events]
        assert kinds[0] == "run_start" and kinds[-1] == "run_end"
        assert "plan" in kinds and kinds.index("plan") < kinds.index("action_start")
        assert events[-1]["data"]["success"] is True
    assert client.find(client.trees, "round-0"), "tree snapshots carry the command's id"
    assert client.latest_state() and "(on ball sofa)" in client.latest_state()


def test_a_plain_text_command_is_answered_with_its_text_as_id_exactly_as_run_json(client):
    from cogplan.session import RunConfig, run_once

    assert client.call("reset").success
    result = client.run(SEED)
    assert result["id"] == SEED and result["success"]
    printed = run_once(SEED, RunConfig(backend="symbolic")).to_json()  # what `cogplan run --json` prints
    assert set(result) - {"id"} == set(printed)
    for key in ("command", "goals", "plan", "success", "final_state", "error", "steps", "backend"):
        assert result[key] == printed[key], key
    client.run("put the red cup on the counter")


UNENDED = '{"id": "x", "command": "pick up the ball"'


@pytest.mark.parametrize("message, id, kind", [
    (UNENDED, UNENDED, "usage"),  # JSON begun, never ended: its id is its text, as for any text
    ("{not json at all", "{not json at all", "usage"),
    ('{"id": "y", "command": 7}', "y", "usage"),
    ('{"id": "z", "command": "pick up the ball", "speed": 3}', "z", "usage"),
    ("", "", "unparseable"),
    ("   \n\t ", "   \n\t ", "unparseable"),
    ("x" * 100_000, "x" * 100_000, "usage"),
])
def test_bad_messages_are_answered_with_their_error_kind_and_the_node_stays_up(client, message, id, kind):
    client.send(message)
    answered = client.result(id)
    assert answered["success"] is False and answered["error"]["kind"] == kind
    assert answered["plan"] == [] and answered["goals"] == []
    if len(message) > 2000:
        assert "at most 2000" in answered["error"]["message"] and len(answered["command"]) <= 2001
    assert client.run("pick up the ball", id=f"after-{kind}-{len(message)}")["success"]
    assert client.run("put the ball on the sofa", id=f"back-{kind}-{len(message)}")["success"]


def test_a_command_not_understood_is_answered_with_its_kind(client):
    result = client.run("fly me to the moon", id="moon")
    assert result["success"] is False and result["error"]["kind"] in ("unparseable", "unknown_object")


def test_commands_sent_together_are_queued_and_answered_in_order(client):
    for number, (command, _) in enumerate(ROUND):
        client.send_json(command, f"queued-{number}")
    results = [client.result(f"queued-{number}") for number in range(len(ROUND))]
    assert all(result["success"] for result in results), [r["error"] for r in results]
    order = [r["id"] for r in list(client.results) if r["id"].startswith("queued-")]
    assert order == [f"queued-{number}" for number in range(len(ROUND))]


def test_cancel_with_nothing_running_says_so_and_reset_brings_the_scene_back(client):
    answer = client.call("cancel")
    assert answer.success is False and answer.message == "nothing is running"
    assert client.run("put the red cup on the table", id="moved")["success"]
    from rosnodes import wait_for

    wait_for(lambda: "(on red_cup table)" in client.latest_state(), "the state after the move")
    answer = client.call("reset")
    assert answer.success, answer.message
    wait_for(lambda: "(on red_cup counter)" in client.latest_state(), "the state after the reset")
