"""The `cogplan` node's contract with outside tools: its topic and service names, QoS, limits, and the JSON each message carries.

Every message is a `std_msgs/String` holding JSON (docs/ros2.md has the table). A command is plain
text or `{"id": str, "command": str}`; its result is exactly what `cogplan run --json` prints, plus
"id"; each event of its trace goes to feedback with the same "id" and a "seq" counting from 0.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from cogplan.errors import CogplanError, UnparseableCommand, UsageError

NODE_NAME = "cogplan"
# The node's names, relative to it: /cogplan/command with no namespace, /NS/cogplan/command with one.
COMMAND, RESULT, FEEDBACK, STATE, TREE = "~/command", "~/result", "~/feedback", "~/state", "~/tree"
CANCEL, RESET = "~/cancel", "~/reset"
ROBOT_POSE, JOINT_STATES = "~/robot_pose", "~/joint_states"
CAMERA_IMAGE, CAMERA_COMPRESSED = "~/camera/image", "~/camera/image/compressed"
RUN_COMMAND = "~/run_command"  # the typed action, where cogplan_interfaces is built

COMMAND_LIMIT = 2000  # characters of a command, as the HTTP API's command field
ID_LIMIT = 200  # characters of a command's id
JSON_FIELDS = frozenset({"id", "command"})
# Depths: feedback comes in bursts (a plan, then several events per step); a reader that falls this
# far behind loses the oldest.
FEEDBACK_DEPTH = 1000
RESULT_DEPTH = 100
COMMAND_DEPTH = 100


@dataclass(frozen=True)
class Command:
    """A command as the node read it: its id (the text itself when none was given) and its text."""

    id: str
    text: str


@dataclass(frozen=True)
class Refused:
    """A message the node will not run, and why: answered on the result topic at once."""

    id: str  # the id it gave, else the message's text
    text: str
    error: CogplanError


def read_command(message: str, id: str | None = None) -> Command | Refused:
    """The command in a message: plain text, or JSON `{"id", "command"}` when it starts with "{".

    A message that starts as JSON but is not, or is JSON of the wrong shape, is a usage error; an
    empty command is unparseable; a command over COMMAND_LIMIT characters (or an id over ID_LIMIT)
    is a usage error. `id` is an id given beside the text (the typed action's goal has one).
    """
    text = message
    if id is None and message.lstrip().startswith("{"):
        read = _read_json(message)
        if isinstance(read, Refused):
            return read
        id, text = read
    if id and len(id) > ID_LIMIT:
        return Refused(id, _clipped(text), UsageError(f"the id is {len(id)} characters long; at most {ID_LIMIT}"))
    id = id or text
    if not text.strip():
        return Refused(id, text, UnparseableCommand("the command is empty: say what the robot should do"))
    if len(text) > COMMAND_LIMIT:
        return Refused(id, _clipped(text), UsageError(
            f"the command is {len(text)} characters long; at most {COMMAND_LIMIT}"))
    return Command(id, text)


def _read_json(message: str) -> tuple[str | None, str] | Refused:
    """(id, command) from a JSON message, or why it is refused."""
    shape = '{"id": "...", "command": "..."}'
    try:
        fields = json.loads(message)
    except ValueError as exc:
        return Refused(message, _clipped(message), UsageError(
            f"the message starts with '{{' but is not JSON ({exc}); send plain text, or {shape}"))
    if not isinstance(fields, dict) or not isinstance(fields.get("command"), str):
        given_id = fields.get("id") if isinstance(fields, dict) else None
        return Refused(given_id if isinstance(given_id, str) else message, _clipped(message),
                       UsageError(f"a JSON message is an object {shape} with a string command"))
    given_id, unknown = fields.get("id"), sorted(set(fields) - JSON_FIELDS)
    if unknown or not (given_id is None or isinstance(given_id, str)):
        why = f"unknown field(s) {', '.join(unknown)}" if unknown else "its id is not a string"
        return Refused(given_id if isinstance(given_id, str) else message, _clipped(fields["command"]),
                       UsageError(f"a JSON message is {shape}: {why}"))
    return given_id, fields["command"]


def _clipped(text: str) -> str:
    """A command as a refusal echoes it: at most COMMAND_LIMIT characters."""
    return text if len(text) <= COMMAND_LIMIT else text[:COMMAND_LIMIT] + "…"


def result_payload(result_json: dict, id: str) -> dict:
    """The result topic's message: `cogplan run --json`'s object with the command's id."""
    return {**result_json, "id": id}


def refused_payload(refused: Refused) -> dict:
    """The result of a message refused before it ran: what `cogplan run --json` prints for that error."""
    from cogplan.session.presentation import unfinished_payload

    return result_payload(unfinished_payload(refused.text, refused.error), refused.id)


def feedback_payload(event: dict, id: str, seq: int) -> dict:
    """One feedback message: a trace event (`Event.to_json()`) with the command's id and its place in order."""
    return {**event, "id": id, "seq": seq}


def encode(payload: dict[str, Any]) -> str:
    return json.dumps(payload, default=str, separators=(",", ":"))


def qos_profiles() -> dict[str, Any]:
    """The QoS of each topic, by name (imports rclpy)."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

    def reliable(depth: int, latched: bool = False) -> QoSProfile:
        return QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)

    return {COMMAND: reliable(COMMAND_DEPTH), RESULT: reliable(RESULT_DEPTH), FEEDBACK: reliable(FEEDBACK_DEPTH),
            STATE: reliable(1, latched=True), TREE: reliable(10), ROBOT_POSE: reliable(1, latched=True),
            JOINT_STATES: reliable(1, latched=True), CAMERA_IMAGE: qos_profile_sensor_data,
            CAMERA_COMPRESSED: qos_profile_sensor_data}
