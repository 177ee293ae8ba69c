"""The remote-performer protocol (cogplan.performer/1): topic names, timing, QoS and the JSON of its messages.

A performer carries out the node's ground actions in its own world and tells it what it perceives.
Per performer P, three `std_msgs/String` topics of JSON: `request` (node → performer: ping,
perform, cancel, perceive, reset), `events` (performer → node: pong, accepted, progress, result,
facts, reset) and `heartbeat` (performer → node, every HEARTBEAT_PERIOD_S). Requests and events
are reliable and volatile, so a stale request is never replayed to a restarted performer; every
event names the performer's `boot` (new on each start). Facts are PDDL atoms as text, "(on
red_cup table)": the dynamic ones only, the static ones (types, places) being the node's scene's.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any, Iterable

from cogplan.errors import UsageError
from cogplan.events import StepStatus
from cogplan.world import Atom, GroundAction, Scene, WorldState, parse_atom

PROTOCOL = "cogplan.performer/1"
DEFAULT_PERFORMER = "robot"
HEARTBEAT_PERIOD_S = 0.2  # a performer's heartbeat, at 5 Hz
HEARTBEAT_LIMIT_S = 1.0  # no heartbeat for this long: the performer is lost, and its action fails
RESEND_EVERY_S = 0.3  # a request not yet accepted or answered is sent again (its reader may not be matched yet)
ACCEPT_WITHIN_S = 3.0  # a perform request not accepted within this fails
PROGRESS_EVERY_S = 0.1  # a performer sends progress at most this often
# Requests (node → performer) and events (performer → node), by their "type".
PING, PERFORM, CANCEL, PERCEIVE, RESET = "ping", "perform", "cancel", "perceive", "reset"
PONG, ACCEPTED, PROGRESS, RESULT, FACTS = "pong", "accepted", "progress", "result", "facts"
# How an action ended: cogplan's words for a step's status.
ENDINGS = frozenset({StepStatus.SUCCEEDED.value, StepStatus.FAILED.value, StepStatus.CANCELLED.value})
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class Topics:
    """A performer's three topics."""

    request: str
    events: str
    heartbeat: str


def check_name(name: str, what: str = "a performer's name") -> str:
    """`name` when it can be part of a ROS 2 name (a letter, then letters, digits and _), else UsageError."""
    if not _NAME.match(name):
        raise UsageError(f"{what} is a letter followed by letters, digits and _ (a ROS 2 name), not {name!r}")
    return name


def check_namespace(namespace: str | None) -> str:
    """A namespace as ROS 2 takes it: "" for none, else "/a/b" with each part a name."""
    parts = [part for part in (namespace or "").strip("/").split("/") if part]
    for part in parts:
        check_name(part, "each part of a namespace")
    return "/" + "/".join(parts) if parts else ""


def performer_topics(performer: str, namespace: str = "") -> Topics:
    base = f"{check_namespace(namespace)}/cogplan/performers/{check_name(performer)}"
    return Topics(f"{base}/request", f"{base}/events", f"{base}/heartbeat")


def encode(**fields: Any) -> str:
    return json.dumps(fields, separators=(",", ":"), default=str)


def decode(text: str) -> dict:
    """A message's JSON object; {} for anything else (a peer's garbage is ignored, never raised)."""
    try:
        fields = json.loads(text)
    except ValueError:
        return {}
    return fields if isinstance(fields, dict) else {}


def perform_request(call: str, action: GroundAction, recover: bool = False) -> dict:
    """A perform request: the action, its arguments, and what the plan expects of it (a performer may ignore that)."""
    return {"type": PERFORM, "id": call, "action": action.name, "args": list(action.args), "recover": recover,
            "preconditions": [str(atom) for atom in action.preconditions],
            "add": [str(atom) for atom in action.add_effects], "delete": [str(atom) for atom in action.delete_effects]}


def action_of(request: dict) -> GroundAction:
    """The ground action a perform request asks for (ValueError when it is malformed)."""
    name, args = request.get("action"), request.get("args", [])
    if not isinstance(name, str) or not name or not isinstance(args, list) or not all(isinstance(a, str) for a in args):
        raise ValueError('a perform request needs "action": str and "args": [str]')
    atoms = {key: tuple(parse_atom(text) for text in request.get(key, []))
             for key in ("preconditions", "add", "delete")}
    return GroundAction(name, tuple(args), atoms["preconditions"], atoms["add"], atoms["delete"])


def dynamic_facts(state: WorldState, static: Iterable[str]) -> list[str]:
    """What a performer reports of its state: the facts that can change, as text."""
    fixed = set(static)
    return [str(atom) for atom in sorted(state.facts) if atom.predicate not in fixed]


def state_from(facts: Iterable[Any], scene: Scene) -> tuple[WorldState, list[str]]:
    """The state a performer's facts describe, with the scene's static facts; and the facts that could not be read."""
    static = set(scene.domain.static)
    atoms: set[Atom] = {atom for atom in scene.initial_state.facts if atom.predicate in static}
    unread = []
    for text in facts:
        try:
            atom = parse_atom(text) if isinstance(text, str) else None
        except ValueError:
            atom = None
        if atom is None or atom.negated:
            unread.append(str(text))
        elif atom.predicate not in static:
            atoms.add(atom)
    return WorldState(frozenset(atoms)), unread


def qos_profiles() -> tuple[Any, Any]:
    """(requests and events, heartbeat): reliable and volatile; the heartbeat keeps only its newest (imports rclpy)."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    def reliable(depth: int) -> QoSProfile:
        return QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)

    return reliable(100), reliable(1)
