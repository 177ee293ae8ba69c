"""The typed RunCommand action (`cogplan ros2 --build-interfaces`): a goal gets feedback and its result, a cancelled
goal ends CANCELED. Skipped, saying why, where cogplan_interfaces is not built (conftest.py)."""

import json

import pytest

from rosnodes import wait_for

pytestmark = [pytest.mark.ros2, pytest.mark.interfaces, pytest.mark.slow]


@pytest.fixture(scope="module")
def action(processes, client_for):
    from rclpy.action import ActionClient

    from cogplan_interfaces.action import RunCommand

    node = processes.start("ros2", "--performers", "remote")
    processes.start("perform", "--backend", "symbolic", "--action-time", "1")
    assert node.ready["action"] is True
    client = client_for()
    wait_for(client.latest_state, "the state, published once the performer is up", 60)
    run_command = ActionClient(client.node, RunCommand, "/cogplan/run_command")
    assert run_command.wait_for_server(timeout_sec=30), "no /cogplan/run_command action server"
    return client, run_command, RunCommand


def send(action, command, id):
    client, run_command, kind = action
    feedback = []
    sent = run_command.send_goal_async(kind.Goal(command=command, id=id),
                                       feedback_callback=lambda fb: feedback.append(json.loads(fb.feedback.event_json)))
    goal = wait_for(lambda: sent.done() and sent.result(), "the goal to be accepted", 30)
    assert goal.accepted
    return goal, feedback


def test_a_goal_gets_its_feedback_and_its_result(action):
    from action_msgs.msg import GoalStatus

    goal, feedback = send(action, "pick up the ball", "typed-1")
    ended = goal.get_result_async()
    answer = wait_for(lambda: ended.done() and ended.result(), "the goal's result", 60)
    assert answer.status == GoalStatus.STATUS_SUCCEEDED
    result = json.loads(answer.result.result_json)
    assert result["id"] == "typed-1" and result["success"] and "(holding ball)" in result["final_state"]
    assert [event["seq"] for event in feedback] == list(range(len(feedback)))
    assert feedback[0]["kind"] == "run_start" and feedback[-1]["kind"] == "run_end"
    client = action[0]
    assert client.result("typed-1")["success"], "the topic contract answers typed goals too"


def test_a_cancelled_goal_ends_canceled_with_its_interrupted_result(action):
    from action_msgs.msg import GoalStatus

    goal, feedback = send(action, "Pick up the red cup and place it on the table", "typed-2")
    wait_for(lambda: any(event["kind"] == "action_start" for event in feedback), "the goal's first action", 30)
    cancelling = goal.cancel_goal_async()
    wait_for(cancelling.done, "the cancel to be answered", 10)
    ended = goal.get_result_async()
    answer = wait_for(lambda: ended.done() and ended.result(), "the cancelled goal's result", 15)
    assert answer.status == GoalStatus.STATUS_CANCELED
    assert json.loads(answer.result.result_json)["error"]["kind"] == "interrupted"


def test_a_bad_goal_is_aborted_with_its_error_kind(action):
    from action_msgs.msg import GoalStatus

    goal, _ = send(action, "   ", "typed-3")
    ended = goal.get_result_async()
    answer = wait_for(lambda: ended.done() and ended.result(), "the bad goal's result", 15)
    assert answer.status == GoalStatus.STATUS_ABORTED
    assert json.loads(answer.result.result_json)["error"]["kind"] == "unparseable"
