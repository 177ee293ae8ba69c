"""`cogplan perform`: a performer that carries out the node's actions with a local backend's skills, in a world of its own.

The executor's threads answer pings, take requests and send the heartbeat; one worker thread owns
the backend: it steps the running skill (the executor stays free, so the heartbeat goes on) and
answers perceive requests between steps. On SIGTERM the running action is stopped and reported
failed ("performer shutting down") before the process exits 0.
"""

from __future__ import annotations

import collections
import sys
import threading
import time
import uuid
from typing import Any, Callable

from cogplan.backends.base import Backend, SkillStatus
from cogplan.events import StepStatus
from cogplan.ros2.environment import DEFAULT_DISCOVERY
from cogplan.ros2.protocol import (ACCEPTED, CANCEL, FACTS, HEARTBEAT_PERIOD_S, PERCEIVE, PERFORM, PING, PONG,
                                   PROGRESS, PROGRESS_EVERY_S, PROTOCOL, RESET, RESULT, action_of, decode,
                                   dynamic_facts, encode, performer_topics, qos_profiles)
from cogplan.world import Scene

SEEN_KEPT = 1000  # request ids remembered, so that a request sent again is carried out once
WAIT_S = 0.05  # how often an idle worker, or one pacing an action, looks for news


class Performer:
    """Answers one node's requests on `cogplan/performers/NAME/…` with the skills of a backend of its own."""

    def __init__(self, node: Any, scene: Scene, make_backend: Callable[[], Backend], name: str,
                 namespace: str = "", action_time: float = 0.0) -> None:
        from std_msgs.msg import String

        self.node, self.scene, self.name, self.action_time = node, scene, name, action_time
        self._make_backend, self._string = make_backend, String
        self.backend = make_backend()
        self.boot = uuid.uuid4().hex[:8]
        self._born = time.monotonic()
        self._static = tuple(scene.domain.static)
        topics = performer_topics(name, namespace)
        requests, heartbeat = qos_profiles()
        self._events = node.create_publisher(String, topics.events, requests)
        self._heartbeat = node.create_publisher(String, topics.heartbeat, heartbeat)
        node.create_subscription(String, topics.request, self._on_request, requests)
        self._lock = threading.Condition()
        self._work: collections.deque[dict] = collections.deque()  # perform and reset requests, in order
        self._perceive: list[str] = []  # perceive requests, answered between steps
        self._seen: collections.OrderedDict[str, None] = collections.OrderedDict()
        self._cancelled: set[str] = set()
        self.current: str | None = None
        self.stopping = False
        self._seq = 0
        self._worker = threading.Thread(target=self._work_loop, name="cogplan-performer", daemon=True)
        self._worker.start()
        node.create_timer(HEARTBEAT_PERIOD_S, self._beat)
        self._beat()

    @property
    def events(self) -> Any:
        return self._events

    def clock(self) -> float:
        """The simulated seconds of the backend, where it simulates; else the seconds since the performer started."""
        simulated = getattr(self.backend, "sim_time_s", None)
        return round(float(simulated) if simulated is not None else time.monotonic() - self._born, 3)

    def _beat(self) -> None:
        self._seq += 1
        self._heartbeat.publish(self._string(data=encode(
            protocol=PROTOCOL, performer=self.name, boot=self.boot, seq=self._seq, busy=self.current,
            clock=self.clock(), backend=getattr(self.backend, "name", "?"), scene=self.scene.name)))

    def emit(self, call: str, kind: str, **fields: Any) -> None:
        self._events.publish(self._string(data=encode(id=call, boot=self.boot, type=kind, clock=self.clock(),
                                                      **fields)))

    # --- requests (the executor's threads) -------------------------------------------------------------

    def _on_request(self, message: Any) -> None:
        request = decode(message.data)
        kind, call = request.get("type"), request.get("id")
        if not isinstance(call, str):
            return
        if kind == PING:
            self.emit(call, PONG)
            return
        with self._lock:
            if kind == CANCEL:
                self._cancelled.add(call)
            elif kind == PERCEIVE:
                self._perceive.append(call)
            elif kind in (PERFORM, RESET) and call not in self._seen:
                self._seen[call] = None
                while len(self._seen) > SEEN_KEPT:
                    self._seen.popitem(last=False)
                busy = self.current or next((r["id"] for r in self._work if r.get("type") == PERFORM), None)
                if kind == PERFORM and busy:
                    self.emit(call, RESULT, status=StepStatus.FAILED.value, feedback=f"performer busy with {busy}")
                    return
                self._work.append(request)
                if kind == PERFORM:
                    self.emit(call, ACCEPTED)
            self._lock.notify_all()

    # --- the backend's thread ------------------------------------------------------------------------

    def _work_loop(self) -> None:
        while True:
            with self._lock:
                if not self._work and not self._perceive and not self.stopping:
                    self._lock.wait(WAIT_S)
                if self.stopping:
                    return
                request = self._work.popleft() if self._work else None
                if request is not None and request["type"] == PERFORM:
                    self.current = request["id"]
            self._answer_perceive()
            if request is None:
                continue
            try:
                self._perform(request) if request["type"] == PERFORM else self._reset(request)
            finally:
                with self._lock:
                    self.current = None

    def _answer_perceive(self) -> None:
        with self._lock:
            asked, self._perceive = self._perceive, []
        if asked:
            facts = self._facts()
            for call in asked:
                self.emit(call, FACTS, facts=facts)

    def _facts(self) -> list[str]:
        return dynamic_facts(self.backend.perceive_state(), self._static)

    def _stop_asked(self, call: str) -> str | None:
        if self.stopping:
            return "performer shutting down"
        return "cancelled" if call in self._cancelled else None

    def _perform(self, request: dict) -> None:
        call = request["id"]
        try:
            action = action_of(request)
        except ValueError as exc:
            self.emit(call, RESULT, status=StepStatus.FAILED.value, feedback=str(exc), facts=self._facts())
            return
        label = f"recovering from {action}" if request.get("recover") else str(action)
        started, said, stopped = time.monotonic(), 0.0, None
        while (elapsed := time.monotonic() - started) < self.action_time and stopped is None:
            if time.monotonic() - said >= PROGRESS_EVERY_S * 5:  # a slow stand-in for a robot says so twice a second
                self.emit(call, PROGRESS, feedback=f"{label}: {elapsed:.1f} of {self.action_time:g} s")
                said = time.monotonic()
            self._answer_perceive()
            time.sleep(WAIT_S)
            stopped = self._stop_asked(call)
        skill = self.backend.recover(action) if request.get("recover") else self.backend.start(action)
        status, feedback = SkillStatus.RUNNING, ""
        while stopped is None:
            status = skill.step()
            if skill.feedback != feedback and time.monotonic() - said >= PROGRESS_EVERY_S:
                feedback, said = skill.feedback, time.monotonic()
                self.emit(call, PROGRESS, feedback=feedback)
            if status is not SkillStatus.RUNNING:
                break
            self._answer_perceive()
            stopped = self._stop_asked(call)
        if stopped is not None:
            skill.cancel()
        incidents = getattr(self.backend, "take_incidents", lambda: [])()
        ending = (StepStatus.SUCCEEDED if status is SkillStatus.SUCCEEDED and stopped is None else
                  StepStatus.CANCELLED if stopped == "cancelled" else StepStatus.FAILED)
        said_last = stopped if stopped is not None and stopped != "cancelled" else skill.feedback
        cannot = getattr(skill, "cannot", None)
        self.emit(call, RESULT, status=ending.value, feedback=said_last, facts=self._facts(), incidents=incidents,
                  **({"cannot": cannot} if cannot else {}))
        with self._lock:
            self._cancelled.discard(call)

    def _reset(self, request: dict) -> None:
        old, self.backend = self.backend, None
        old.close()
        self.backend = self._make_backend()
        self.emit(request["id"], RESET, status=StepStatus.SUCCEEDED.value, feedback="back to the scene's start",
                  facts=self._facts())

    def stop(self, timeout: float = 10.0) -> None:
        """Stop the running action (reported failed: "performer shutting down") and end the worker."""
        with self._lock:
            self.stopping = True
            self._lock.notify_all()
        self._worker.join(timeout)

    def close(self) -> None:
        if self.backend is not None:
            self.backend.close()


def run_performer(scene: Scene, backend: str, options: dict, name: str, namespace: str = "",
                  action_time: float = 0.0, discovery: str = DEFAULT_DISCOVERY,
                  announce: Callable[[dict], None] = lambda ready: None) -> int:
    """Be performer `name` until SIGTERM or Ctrl-C: the backend started, then the heartbeat; 0 when stopped."""
    from cogplan.backends import create_backend
    from cogplan.ros2.process import RosProcess

    ros = RosProcess(f"cogplan_performer_{name}", namespace, discovery, threads=2)
    try:
        performer = Performer(ros.node, scene, lambda: create_backend(backend, scene, **options), name, namespace,
                              action_time)
    except BaseException:
        ros.close()
        raise
    ros.spin_in_background()
    topics = performer_topics(name, namespace)
    announce({"performer": name, "boot": performer.boot, "backend": backend, "scene": scene.name,
              "request": topics.request, "events": topics.events, "heartbeat": topics.heartbeat,
              "domain": ros.domain, "discovery": ros.environment["ROS_AUTOMATIC_DISCOVERY_RANGE"],
              "gil_switch_interval_s": sys.getswitchinterval()})
    ros.wait()
    performer.stop()
    ros.flush(performer.events)
    ros.close()
    performer.close()
    return 0
