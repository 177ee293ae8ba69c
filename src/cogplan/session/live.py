"""`LiveSession`: a session others watch and steer, one command at a time, each step sent to its listeners.

The server's sessions and the ROS 2 node are adapters over it: the server hands each message to
the event loops of the pages watching (its LiveFeed), the ROS 2 node publishes it on topics. A
listener is called in the run's own thread with a message of `events.MessageType`: run_start,
event, tree, plan, frame and run_end; a viewer joining late gets `hello()`, what the last (or
current) run showed.
"""

from __future__ import annotations

import base64
import contextlib
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Iterator

from cogplan.backends.base import BackendMaker
from cogplan.errors import Busy, NotFound
from cogplan.events import SHOWN, Event, EventKind, MessageType, protocol
from cogplan.session.config import RunConfig
from cogplan.session.plans import CommandPlan
from cogplan.session.result import RunResult
from cogplan.session.session import Session
from cogplan.world import Scene

TRACE_KEPT = 2000  # events a newcomer catches up on: a whole long run, not an unbounded log
FEEDBACK_EVERY_S = 0.2  # a tree whose only change is a feedback message is sent at most this often
Listener = Callable[[dict], None]


@dataclass
class Showing:
    """What the session's last (or current) run shows, for a viewer who joins late."""

    command: str | None = None
    tree: dict | None = None  # the py_trees_js snapshot
    plan: dict | None = None  # the plans so far and the step running
    trace: list = field(default_factory=list)  # the events shown
    account: str | None = None
    result: dict | None = None  # RunResult.to_json()
    frame: str | None = None  # the last camera frame, base64 JPEG


class LiveSession:
    """A `Session` behind a lock, with a cancel and listeners: what a served or ROS 2 session is."""

    def __init__(self, config: RunConfig, scene: Scene | None = None, front_end: str = "serve",
                 make_backend: BackendMaker | None = None) -> None:
        self.session = Session(config, scene, front_end=front_end, make_backend=make_backend)
        self.session.backend  # noqa: B018 - started now: a viewer sees the world before the first command
        self.created = time.time()
        self.showing = Showing()
        self._listeners: list[Listener] = []
        self._running = threading.Lock()
        self._last_signature: tuple = ()
        self._last_tree_sent = 0.0
        self._closed = False
        self._camera_wanted: Callable[[], bool] = lambda: False
        self._watch_camera()

    @property
    def id(self) -> str:
        return self.session.id

    @property
    def backend_name(self) -> str:
        return self.session.backend_name

    @property
    def running(self) -> bool:
        return self._running.locked()

    @property
    def closed(self) -> bool:
        return self._closed

    def listen(self, listener: Listener) -> Callable[[], None]:
        """Call `listener` with every message from now on; returns the call that stops it."""
        self._listeners.append(listener)
        return lambda: self._listeners.remove(listener) if listener in self._listeners else None

    def show_camera_while(self, wanted: Callable[[], bool]) -> None:
        """Render camera frames (pybullet) only while `wanted()` holds: someone is watching."""
        self._camera_wanted = wanted

    def describe(self) -> dict:
        return {"id": self.id, "scene": self.session.scene.name, "backend": self.backend_name,
                "running": self.running, "command": self.showing.command if self.running else None}

    def hello(self) -> dict:
        """The first message to a viewer: the protocol's words, where the session is and what its last run showed."""
        showing = self.showing
        if showing.frame is None and not self.running and self.backend_name == "pybullet":
            self._show_frame_now()
        return {"type": MessageType.HELLO, "protocol": protocol(), "session": self.describe(), "tree": showing.tree,
                "plan": showing.plan, "trace": list(showing.trace), "account": showing.account,
                "result": showing.result, "frame": showing.frame}

    # --- running a command --------------------------------------------------------------------

    def run(self, command: str, wait: bool = False) -> RunResult:
        """Run `command` to its end; while another runs: Busy, or with `wait` after it. A failure of the
        run is in the result; nothing a run does leaves the session unusable."""
        self._check_open()
        if not self._running.acquire(blocking=wait):
            raise Busy(f"session {self.id} is running {self.showing.command!r}; send it again when that ends, "
                       "ask to wait, or cancel it")
        try:
            return self._run(command)
        finally:
            self._running.release()

    def _run(self, command: str) -> RunResult:
        self.showing = Showing(command=command, frame=self.showing.frame)
        self._last_signature = ()
        self._publish({"type": MessageType.RUN_START, "command": command})
        result = self.session.run(command, self._on_event)
        payload, account = result.to_json(), result.account()
        self.showing.result, self.showing.account = payload, account
        self._publish({"type": MessageType.RUN_END, "result": payload, "account": account})
        return result

    def cancel(self) -> bool:
        """Stop the running command at its next tick (the robot halts where it is); False when none runs."""
        if not self.running:
            return False
        self.session.cancel()
        return True

    def plan(self, command: str) -> CommandPlan:
        """Understand and plan `command` from the state the session observes now."""
        with self._idle():
            return self.session.plan(command)

    def reset(self) -> None:
        """Back to the scene's start: a new backend, nothing mentioned (the habits are kept)."""
        with self._idle():
            self.session.reset()
            self.session.backend  # noqa: B018
            self.showing = Showing()
            self._watch_camera()

    def habits(self) -> list[dict]:
        """The household's habits the session was told, as `cogplan run --json` gives them."""
        return [habit.to_json() for habit in self.session.habits]

    def forget(self, what: str = "") -> list[dict]:
        """Forget the habits about `what` (all when empty); the habits left."""
        with self._idle():
            self.session.forget(what)
        return self.habits()

    def state(self) -> list[str]:
        """The facts that can change, as observed now (static facts left out)."""
        static = set(self.session.scene.domain.static)
        return sorted(str(a) for a in self.session.state if a.predicate not in static)

    def close(self) -> None:
        """Stop what runs, wait for it to end, and close the backend (a recording is saved)."""
        self._closed = True
        self.cancel()
        with self._running:
            self.session.close()

    def _check_open(self) -> None:
        if self._closed:
            raise NotFound(f"session {self.id} is closed")

    @contextlib.contextmanager
    def _idle(self) -> Iterator[None]:
        """Hold the session while no command runs (Busy when one does)."""
        self._check_open()
        if not self._running.acquire(blocking=False):
            raise Busy(f"session {self.id} is running {self.showing.command!r}; cancel it first")
        try:
            yield
        finally:
            self._running.release()

    # --- what a run shows --------------------------------------------------------------------------

    def _publish(self, message: dict) -> None:
        for listener in list(self._listeners):
            listener(message)

    def _on_event(self, event: Event) -> None:
        if event.kind is EventKind.TICK:
            self._show_tree(event.data["root"])
            return
        if event.kind is EventKind.PLAN:
            plans = (self.showing.plan or {}).get("plans", []) + [list(event.data.get("steps", []))]
            self._show_plan({"type": MessageType.PLAN, "plans": plans, "stage": event.stage, "step": None})
        elif event.kind is EventKind.ACTION_START and self.showing.plan and not event.data.get("recover"):
            steps = self.showing.plan["plans"][-1]
            action = event.data.get("action")
            if action in steps:
                self._show_plan({**self.showing.plan, "step": steps.index(action)})
        if event.kind in SHOWN:
            shown = event.to_json()
            self.showing.trace = (self.showing.trace + [shown])[-TRACE_KEPT:]
            self._publish({"type": MessageType.EVENT, "event": shown})

    def _show_plan(self, message: dict) -> None:
        self.showing.plan = message
        self._publish(message)

    def _show_tree(self, root) -> None:
        from cogplan.trees.snapshot import snapshot_signature, tree_snapshot

        snapshot = tree_snapshot(root)
        signature = snapshot_signature(snapshot)
        if signature == self._last_signature:
            return
        statuses_changed = [s[:2] for s in signature] != [s[:2] for s in self._last_signature]
        now = time.monotonic()
        if not statuses_changed and now - self._last_tree_sent < FEEDBACK_EVERY_S:
            return
        self._last_signature, self._last_tree_sent = signature, now
        self.showing.tree = snapshot
        self._publish({"type": MessageType.TREE, "tree": snapshot})

    def _watch_camera(self) -> None:
        watch = getattr(self.session.backend, "watch_camera", None)
        if watch is not None:
            watch(self._show_frame, wanted=lambda: self._camera_wanted())

    def _show_frame(self, jpeg: bytes, sim_time: float) -> None:
        self.showing.frame = base64.b64encode(jpeg).decode("ascii")
        self._publish({"type": MessageType.FRAME, "jpeg": self.showing.frame, "t": round(sim_time, 3)})

    def _show_frame_now(self) -> None:
        if self._running.acquire(blocking=False):  # the backend is the run's while one runs
            try:
                backend = self.session.backend
                self._show_frame(backend.camera_jpeg(), backend.sim_time_s)
            finally:
                self._running.release()

    def camera_jpeg(self) -> bytes | None:
        """The latest camera frame (pybullet sessions), rendered now when none was yet."""
        if self.showing.frame is None and self.backend_name == "pybullet":
            self._show_frame_now()
        return base64.b64decode(self.showing.frame) if self.showing.frame else None
