"""The node's side of the remote-performer protocol: `PerformerLink` talks to one performer, `RemoteBackend`
makes it a cogplan backend whose skills step the tree without blocking it.

The link's subscriptions run in the executor's threads; the tree's thread calls `start`, `poll`,
`perceive` and `cancel`. A performer counts as lost when its heartbeat is older than the limit: a
skill then fails naming it (and saying trying again cannot help), so the tree's recovery and
replanning take over and the command ends; it never waits for a performer that is gone. A new
`boot` in the heartbeat means the performer restarted: what it was doing failed, and its world is
perceived afresh.
"""

from __future__ import annotations

import dataclasses
import itertools
import threading
import time
import uuid
from dataclasses import dataclass, field
from typing import Any, Callable

from cogplan.backends.base import SkillStatus
from cogplan.events import StepStatus
from cogplan.ros2.protocol import (ACCEPT_WITHIN_S, ACCEPTED, CANCEL, ENDINGS, FACTS, HEARTBEAT_LIMIT_S, PERCEIVE,
                                   PING, PONG, PROGRESS, RESEND_EVERY_S, RESET, RESULT, decode, encode,
                                   perform_request, performer_topics, qos_profiles, state_from)
from cogplan.world import GroundAction, Scene, WorldState

RUNNING = "running"
TICK_S = 0.02  # a remote skill's step waits at most this long for news from its performer
FACTS_FRESH_S = 0.5  # facts the performer sent this recently (with a result) stand for perceiving again
SAY_EVERY_S = 1.0  # how often waiting for a performer is said


@dataclass
class Call:
    """One request to the performer and what came of it."""

    id: str
    request: str
    boot: str | None = None  # the performer's boot that accepted it
    status: str = RUNNING  # or a StepStatus word
    accepted: bool = False
    feedback: str = ""
    cannot: str | None = None  # why trying again cannot help
    facts: list | None = None
    incidents: list = field(default_factory=list)
    sent: float = 0.0
    first_sent: float = 0.0


class PerformerLink:
    """One performer, seen from the node: its heartbeat, a handshake with its current boot, and calls to it."""

    def __init__(self, node: Any, performer: str, namespace: str = "", limit: float = HEARTBEAT_LIMIT_S,
                 group: Any = None) -> None:
        from std_msgs.msg import String

        self.performer, self.limit, self._string = performer, limit, String
        topics = performer_topics(performer, namespace)
        requests, heartbeat = qos_profiles()
        self._requests = node.create_publisher(String, topics.request, requests)
        node.create_subscription(String, topics.events, self._on_event, requests, callback_group=group)
        node.create_subscription(String, topics.heartbeat, self._on_heartbeat, heartbeat, callback_group=group)
        self._changed = threading.Condition()
        self._heard: float | None = None  # when the last heartbeat came (monotonic)
        self.boot: str | None = None
        self.heartbeat: dict = {}
        self.clock = 0.0  # the performer's clock: its simulated seconds, or its seconds since it started
        self._ponged: str | None = None  # the boot that answered our ping
        self._ping: str | None = None
        self._ping_sent = 0.0
        self._calls: dict[str, Call] = {}
        self._facts: tuple[list, str | None, float] | None = None  # the latest facts, their boot, when
        self._ids = itertools.count(1)
        self._prefix = uuid.uuid4().hex[:8]

    # --- from the performer (the executor's threads) -----------------------------------------------

    def _on_heartbeat(self, message: Any) -> None:
        beat = decode(message.data)
        boot = beat.get("boot")
        if not isinstance(boot, str):
            return
        with self._changed:
            if self.boot is not None and boot != self.boot:
                for call in self._calls.values():
                    if call.status == RUNNING and call.accepted and call.boot == self.boot:
                        self._end(call, StepStatus.FAILED, f"failed: performer {self.performer!r} restarted "
                                  f"(boot {self.boot} → {boot}) and lost it")
                self._facts = None  # a new world: perceived afresh
            self.boot, self._heard, self.heartbeat = boot, time.monotonic(), beat
            self._note_clock(beat)
            self._changed.notify_all()

    def _on_event(self, message: Any) -> None:
        event = decode(message.data)
        kind, boot = event.get("type"), event.get("boot")
        with self._changed:
            self._note_clock(event)
            if kind == PONG and event.get("id") == self._ping:
                self._ponged = boot
            call = self._calls.get(event.get("id"))
            if call is not None and call.status == RUNNING:
                self._update(call, kind, event)
            self._changed.notify_all()

    def _update(self, call: Call, kind: str, event: dict) -> None:
        if kind == ACCEPTED:
            call.accepted, call.boot = True, event.get("boot")
        elif kind == PROGRESS and isinstance(event.get("feedback"), str):
            call.feedback = event["feedback"]
        elif kind in (RESULT, FACTS, RESET):
            status = event.get("status", StepStatus.SUCCEEDED.value)
            call.facts = event.get("facts") if isinstance(event.get("facts"), list) else None
            call.incidents = [i for i in event.get("incidents", []) if isinstance(i, dict) and "message" in i]
            cannot = event.get("cannot")
            self._end(call, status if status in ENDINGS else StepStatus.FAILED.value,
                      str(event.get("feedback") or status), cannot if isinstance(cannot, str) else None)
            if call.facts is not None:
                self._facts = (call.facts, event.get("boot"), time.monotonic())

    def _note_clock(self, fields: dict) -> None:
        clock = fields.get("clock")
        if isinstance(clock, (int, float)) and not isinstance(clock, bool):
            self.clock = float(clock)

    @staticmethod
    def _end(call: Call, status: str, feedback: str, cannot: str | None = None) -> None:
        call.status, call.feedback, call.cannot = str(status), feedback, cannot

    # --- to the performer (any thread) ---------------------------------------------------------------

    def heartbeat_age(self) -> float | None:
        return None if self._heard is None else time.monotonic() - self._heard

    def lost(self) -> str | None:
        """Why the performer counts as gone (no heartbeat within the limit), or None while it beats."""
        age = self.heartbeat_age()
        if age is None:
            return f"performer {self.performer!r} is not up: no heartbeat from it yet"
        if age > self.limit:
            return f"performer {self.performer!r} lost: no heartbeat for {age:.1f} s (limit {self.limit:g} s)"
        return None

    def ready(self) -> bool:
        """Whether the performer beats and its current boot has answered a ping (so requests reach it now)."""
        with self._changed:
            if self.lost() is not None:
                return False
            if self._ponged is not None and self._ponged == self.boot:
                return True
            now = time.monotonic()
            if now - self._ping_sent > RESEND_EVERY_S:
                self._ping, self._ping_sent = self._new_id("ping"), now
                self._publish(encode(type=PING, id=self._ping))
            return False

    def world(self) -> str | None:
        """The boot whose world the node sees, once it is ready (a new one after a restart); None before."""
        return self.boot if self.ready() else None

    def wait_ready(self, timeout: float, say: Callable[[str, dict], None],
                   cancelled: threading.Event | None = None) -> bool:
        """Wait up to `timeout` s for the performer, saying so every second; whether it is ready."""
        deadline, next_say = time.monotonic() + timeout, 0.0
        while not self.ready():
            now = time.monotonic()
            if now >= deadline or (cancelled is not None and cancelled.is_set()):
                return False
            if now >= next_say:
                age = self.heartbeat_age()
                why = ("no heartbeat yet" if age is None else f"its last heartbeat was {age:.1f} s ago"
                       if age > self.limit else "it beats; waiting for its answer")
                say(f"waiting for performer {self.performer!r} ({why})", {"performer": self.performer})
                next_say = now + SAY_EVERY_S
            with self._changed:
                self._changed.wait(0.05)
        return True

    def start(self, action: GroundAction, recover: bool = False) -> str:
        """Ask the performer to carry out `action` (or recover from it failing); the call's id, to poll."""
        call_id = self._new_id("recover" if recover else "act")
        return self._call(call_id, encode(**perform_request(call_id, action, recover)))

    def poll(self, call_id: str, wait: float = 0.0) -> Call:
        """The call as it stands (a copy), after waiting up to `wait` s for news; fails it when the performer
        is lost, or did not accept it in time, and sends it again when it is not yet accepted."""
        with self._changed:
            call = self._calls[call_id]
            if wait > 0 and call.status == RUNNING:
                self._changed.wait(wait)
            if call.status == RUNNING:
                self._check(call)
            return dataclasses.replace(call)

    def _check(self, call: Call) -> None:
        lost, now = self.lost(), time.monotonic()
        if lost is not None:
            self._end(call, StepStatus.FAILED.value, f"failed: {lost}", lost)
        elif not call.accepted and now - call.first_sent > ACCEPT_WITHIN_S:
            self._end(call, StepStatus.FAILED.value,
                      f"failed: performer {self.performer!r} did not take it within {ACCEPT_WITHIN_S:g} s")
        elif not call.accepted and now - call.sent > RESEND_EVERY_S:
            call.sent = now
            self._publish(call.request)

    def cancel(self, call_id: str) -> None:
        """Tell the performer to stop the call; it is forgotten here."""
        self._publish(encode(type=CANCEL, id=call_id))
        self.forget(call_id)

    def forget(self, call_id: str) -> None:
        with self._changed:
            self._calls.pop(call_id, None)

    def perceive(self) -> list | None:
        """The performer's facts now (those it sent with a result just before stand for them); None when it is
        lost or does not answer within the heartbeat limit."""
        with self._changed:
            if self._facts is not None and self._facts[1] == self.boot \
                    and time.monotonic() - self._facts[2] <= FACTS_FRESH_S:
                return self._facts[0]
        return self.ask(PERCEIVE, self.limit)

    def ask(self, kind: str, timeout: float) -> list | None:
        """Send a perceive or reset request, again every RESEND_EVERY_S until its answer comes; the answer's
        facts, or None when none comes within `timeout` s or the performer is lost meanwhile."""
        if self.lost() is not None:
            return None
        call_id = self._new_id(kind)
        self._call(call_id, encode(type=kind, id=call_id))
        deadline = time.monotonic() + timeout
        try:
            with self._changed:
                call = self._calls[call_id]
                while call.status == RUNNING:
                    now = time.monotonic()
                    if now > deadline or self.lost() is not None:
                        return None
                    if now - call.sent > RESEND_EVERY_S:
                        call.sent = now
                        self._publish(call.request)
                    self._changed.wait(0.05)
                return call.facts if call.status == StepStatus.SUCCEEDED.value else None
        finally:
            self.forget(call_id)

    def _call(self, call_id: str, request: str) -> str:
        now = time.monotonic()
        with self._changed:
            self._calls[call_id] = Call(call_id, request, sent=now, first_sent=now)
        self._publish(request)
        return call_id

    def _publish(self, text: str) -> None:
        self._requests.publish(self._string(data=text))

    def _new_id(self, kind: str) -> str:
        return f"{kind}-{self._prefix}-{next(self._ids)}"


class RemoteSkill:
    """An action carried out by the performer: each step waits a moment for news and reports where it stands."""

    def __init__(self, backend: "RemoteBackend", action: GroundAction, recover: bool = False) -> None:
        self.backend, self.link = backend, backend.link
        self.call = self.link.start(action, recover)
        self.feedback = f"sent to performer {self.link.performer!r}"
        self.cannot: str | None = None
        self._done: SkillStatus | None = None

    def step(self) -> SkillStatus:
        if self._done is not None:
            return self._done
        call = self.link.poll(self.call, wait=TICK_S)
        self.feedback = call.feedback or self.feedback
        if call.status == RUNNING:
            return SkillStatus.RUNNING
        self.link.forget(self.call)
        self.backend.note_incidents(call.incidents)
        if call.status == StepStatus.SUCCEEDED.value:
            self._done = SkillStatus.SUCCEEDED
        else:
            self.cannot, self._done = call.cannot, SkillStatus.FAILED
            self.feedback = call.feedback if call.feedback.startswith("failed") else f"failed: {call.feedback}"
        return self._done

    def cancel(self) -> None:
        if self._done is None:
            self.link.cancel(self.call)
            self._done = SkillStatus.FAILED


class RemoteBackend:
    """A backend whose skills a remote performer carries out and whose state it perceives."""

    name = "remote"

    def __init__(self, scene: Scene, link: PerformerLink) -> None:
        self.scene, self.link = scene, link
        self._last: WorldState = scene.initial_state  # until the performer first answers
        self._incidents: list[dict] = []

    @property
    def sim_time_s(self) -> float:
        """The performer's clock, which the tree's time limits count."""
        return self.link.clock

    def start(self, action: GroundAction) -> RemoteSkill:
        return RemoteSkill(self, action)

    def recover(self, action: GroundAction) -> RemoteSkill:
        return RemoteSkill(self, action, recover=True)

    def perceive_state(self) -> WorldState:
        """The performer's facts with the scene's static ones; when it cannot answer, the last it gave."""
        facts = self.link.perceive()
        if facts is not None:
            self._last, unread = state_from(facts, self.scene)
            if unread:
                self._incidents.append({"kind": "fault", "message": f"performer {self.link.performer!r} sent facts "
                                        f"that are not ground atoms, left out: {', '.join(unread[:5])}"})
        return self._last

    def note_incidents(self, incidents: list[dict]) -> None:
        self._incidents.extend(incidents)

    def take_incidents(self) -> list[dict]:
        """What the performer reported going wrong (or put right) since the last call."""
        taken, self._incidents = self._incidents, []
        return taken

    def close(self) -> None:
        """Nothing to close: the performer and its link outlive a session's reset."""


@dataclass
class RemotePerformers:
    """Makes each session's backend over the node's link to its performer (a `BackendMaker`)."""

    link: PerformerLink
    name: str = "remote"

    def __call__(self, scene: Scene) -> RemoteBackend:
        return RemoteBackend(scene, self.link)
