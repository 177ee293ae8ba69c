"""Reading the node's command messages without ROS: plain text, JSON with an id, and every refusal's kind."""

import json
import os

import pytest

from cogplan.errors import UsageError
from cogplan.ros2.contract import COMMAND_LIMIT, Command, Refused, read_command, refused_payload
from cogplan.ros2.environment import prepare
from cogplan.ros2.protocol import action_of, check_namespace, dynamic_facts, perform_request, state_from


def test_plain_text_is_the_command_and_its_own_id():
    assert read_command("pick up the ball") == Command("pick up the ball", "pick up the ball")


def test_json_gives_the_id_and_the_id_defaults_to_the_text():
    assert read_command('{"id": "7", "command": "pick up the ball"}') == Command("7", "pick up the ball")
    assert read_command('  {"command": "pick up the ball"}') == Command("pick up the ball", "pick up the ball")
    assert read_command("pick up the ball", id="goal-1") == Command("goal-1", "pick up the ball")


@pytest.mark.parametrize("message, kind, says", [
    ('{"id": "7", "command": "pick', "usage", "not JSON"),
    ("[1, 2]", None, None),  # not starting with "{": plain text, which the session reads (and refuses) itself
    ('{"id": 7, "command": "go"}', "usage", "its id is not a string"),
    ('{"command": "go", "wait": true}', "usage", "unknown field(s) wait"),
    ('{"id": "a"}', "usage", "with a string command"),
    ("", "unparseable", "empty"),
    (" \t\n", "unparseable", "empty"),
    ("y" * (COMMAND_LIMIT + 1), "usage", f"at most {COMMAND_LIMIT}"),
    (json.dumps({"id": "i" * 201, "command": "go"}), "usage", "the id is 201 characters"),
])
def test_refusals_say_what_is_wrong_with_their_kind(message, kind, says):
    read = read_command(message)
    if kind is None:
        assert isinstance(read, Command)
        return
    assert isinstance(read, Refused) and read.error.kind == kind and says in read.error.message
    payload = refused_payload(read)
    assert payload["success"] is False and payload["error"]["kind"] == kind and payload["id"] == read.id
    assert len(payload["command"]) <= COMMAND_LIMIT + 1


def test_a_performers_request_carries_the_action_and_what_the_plan_expects(kitchen):
    from cogplan.world import GroundAction, parse_atom

    action = GroundAction("pick", ("red_cup", "counter"), (parse_atom("(hand-empty)"),),
                          (parse_atom("(holding red_cup)"),), (parse_atom("(on red_cup counter)"),))
    request = json.loads(json.dumps(perform_request("c1", action)))
    assert action_of(request) == action
    with pytest.raises(ValueError):
        action_of({"type": "perform", "id": "c2", "args": ["red_cup"]})


def test_facts_travel_without_the_static_ones_and_come_back_with_the_scenes(kitchen):
    sent = dynamic_facts(kitchen.initial_state, kitchen.domain.static)
    assert sent and all(not fact.startswith(tuple(f"({p} " for p in kitchen.domain.static)) for fact in sent)
    state, unread = state_from(sent + ["not an atom", 3], kitchen)
    assert state == kitchen.initial_state and unread == ["not an atom", "3"]


def test_namespaces_are_read_as_ros_names():
    assert check_namespace("") == "" and check_namespace("/robot1/") == "/robot1" and check_namespace("a/b") == "/a/b"
    with pytest.raises(Exception, match="each part of a namespace"):
        check_namespace("robot-1")


def test_discovery_stays_on_this_host_unless_asked_whatever_the_environment_said(monkeypatch):
    monkeypatch.delenv("FASTDDS_DEFAULT_PROFILES_FILE", raising=False)
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET")
    chosen = prepare()
    assert chosen["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST" == os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"]
    assert chosen["FASTDDS_DEFAULT_PROFILES_FILE"].endswith("fastdds_fast_discovery.xml")
    monkeypatch.setenv("FASTDDS_DEFAULT_PROFILES_FILE", "/mine.xml")
    assert prepare("subnet") == {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET", "FASTDDS_DEFAULT_PROFILES_FILE": "/mine.xml"}
    with pytest.raises(UsageError, match="--discovery is one of localhost, subnet"):
        prepare("everywhere")
