"""The server's sessions: each a world and backend of its own (a `cogplan shell` session), one command
at a time, with a live feed of what it does for every page and program watching it."""

from __future__ import annotations

import asyncio
import base64
import json
import threading
import time
import uuid
from dataclasses import dataclass, field, replace
from typing import Any, Callable

from cogplan.errors import CogplanError, InternalError, UsageError

TRACE_KEPT = 2000  # events a newcomer catches up on: a whole long run, not an unbounded log
QUEUE_LIMIT = 500  # messages waiting for one slow viewer before the oldest are dropped
FEEDBACK_EVERY_S = 0.2  # a tree whose only change is a feedback message is sent at most this often
SHOWN_KINDS = {"plan", "action_start", "action_end", "retry", "recovery", "timeout", "replan", "fault", "state",
               "stage_done", "feedback", "step"}


class Busy(CogplanError):
    """The session is running another command."""

    kind = "busy"


class NoSuchSession(CogplanError):
    """No session has that id (it was closed, or never made)."""

    kind = "not_found"


class Cancelled(KeyboardInterrupt):
    """Raised in a run's own thread at its next tick: the run stops as Ctrl-C stops `cogplan run`."""


@dataclass(frozen=True)
class SessionSpec:
    """What a session is made of; the server's defaults fill what a request leaves out."""

    scene: str = "kitchen"
    backend: str | None = None  # None: the scene's or the domain's
    planner: str = "auto"
    timeout: float = 60.0
    retries: int = 3
    max_replans: int = 3
    seed: int = 0
    nlu: str = "spacy"
    choose: str = "question"  # or "nearest": an ambiguous reference takes the candidate with the cheapest plan
    fail: tuple[str, ...] = ()
    inject: tuple[str, ...] = ()


class LiveFeed:
    """Messages for every connected viewer of one session, handed from the run's thread to each
    viewer's event loop; a viewer too slow to keep up loses its oldest messages, not the run."""

    def __init__(self) -> None:
        self._viewers: dict[asyncio.Queue, asyncio.AbstractEventLoop] = {}
        self._lock = threading.Lock()

    def join(self) -> asyncio.Queue:
        queue: asyncio.Queue = asyncio.Queue()
        with self._lock:
            self._viewers[queue] = asyncio.get_running_loop()
        return queue

    def leave(self, queue: asyncio.Queue) -> None:
        with self._lock:
            self._viewers.pop(queue, None)

    @property
    def viewers(self) -> int:
        return len(self._viewers)

    def publish(self, message: dict) -> None:
        text = json.dumps(message, default=str)
        with self._lock:
            viewers = list(self._viewers.items())
        for queue, loop in viewers:
            try:
                loop.call_soon_threadsafe(_offer, queue, text)
            except RuntimeError:  # that viewer's loop has closed
                self.leave(queue)


    def publish_end(self) -> None:
        """Tell every viewer the feed ends (the server is stopping)."""
        with self._lock:
            viewers = list(self._viewers.items())
        for queue, loop in viewers:
            try:
                loop.call_soon_threadsafe(queue.put_nowait, None)
            except RuntimeError:
                pass


def _offer(queue: asyncio.Queue, text: str) -> None:
    if queue.qsize() >= QUEUE_LIMIT:
        queue.get_nowait()
    queue.put_nowait(text)


@dataclass
class _Showing:
    """What the session's last (or current) run shows, for a viewer who joins late."""

    command: str | None = None
    tree: dict | None = None
    plan: dict | None = None
    trace: list = field(default_factory=list)
    account: str | None = None
    result: dict | None = None
    frame: str | None = None  # base64 JPEG


class ServerSession:
    """One world and backend, one command at a time; every step of a run goes to the live feed."""

    def __init__(self, spec: SessionSpec, scene, record: Callable[[dict], str | None] | None = None) -> None:
        from cogplan.backends.options import backend_options
        from cogplan.shell import Session

        self.id = uuid.uuid4().hex[:12]
        self.spec = spec
        self.created = time.time()
        backend = spec.backend or scene.layout.get("backend") or scene.domain.default_backend
        options = backend_options(backend, fail=spec.fail, inject=spec.inject, seed=spec.seed)
        if backend == "pybullet":
            from cogplan.world.layout import laid_out

            laid_out(scene)  # a room that cannot be laid out is the request's fault, said now
        self.session = Session(scene, backend, spec.planner, spec.timeout, spec.retries, spec.max_replans,
                               options, nlu=spec.nlu)
        self.feed = LiveFeed()
        self.showing = _Showing()
        self._record = record
        self._running = threading.Lock()
        self._cancel = threading.Event()
        self._last_signature: tuple = ()
        self._last_tree_sent = 0.0
        self._closed = False
        self._watch_camera()

    @property
    def backend_name(self) -> str:
        return self.session.backend_name

    @property
    def running(self) -> bool:
        return self._running.locked()

    def describe(self) -> dict:
        return {"id": self.id, "scene": self.session.scene.name, "backend": self.backend_name,
                "running": self.running, "command": self.showing.command if self.running else None,
                "viewers": self.feed.viewers}

    def hello(self) -> dict:
        """The first message to a viewer: where the session is and what its last run showed."""
        showing = self.showing
        if showing.frame is None and not self.running and self.backend_name == "pybullet":
            self._show_frame_now()
        return {"type": "hello", "session": self.describe(), "tree": showing.tree, "plan": showing.plan,
                "trace": list(showing.trace), "account": showing.account, "result": showing.result,
                "frame": showing.frame}

    # --- running a command --------------------------------------------------------------------

    def run(self, command: str, wait: bool = False) -> dict:
        """Run `command` to its end and return what `cogplan run --json` prints for it.

        While another command runs: Busy, or with `wait` after it. A failure of the run is in the
        result; nothing a run does can leave the session unusable."""
        if self._closed:
            raise NoSuchSession(f"session {self.id} is closed")
        if not self._running.acquire(blocking=wait):
            raise Busy(f"session {self.id} is running {self.showing.command!r}; send it again when that ends, "
                       "ask to wait (\"wait\": true), or cancel it")
        try:
            return self._run(command)
        finally:
            self._running.release()

    def _run(self, command: str) -> dict:
        from cogplan.pipeline import describe_run, unfinished_payload
        from cogplan.shell import command_payload

        self._cancel.clear()
        self.showing = _Showing(command=command, frame=self.showing.frame)
        self._last_signature = ()
        self.feed.publish({"type": "run_start", "command": command})
        trace = self._open_trace(command)
        self._chooser_for(command)
        try:
            payload, outcome = command_payload(self.session, command, lambda event: self._on_event(event, trace))
        except Exception as exc:  # a bug in cogplan: this run fails, the session and the server go on
            error = InternalError(f"internal error: {type(exc).__name__}: {exc}")
            payload, outcome = unfinished_payload(command, error, backend=self.backend_name), None
        payload["session"] = self.id
        if trace is not None:
            trace.write("run_end", success=payload["success"], replans=payload.get("replans", 0),
                        message=(payload["error"] or {}).get("message", ""))
            trace.close()
            payload["trace"] = str(trace.path)
        if self._record is not None:
            payload["record"] = self._record(payload)
        account = describe_run(outcome) if outcome is not None else f"Not understood: {payload['error']['message']}"
        self.showing.result, self.showing.account = payload, account
        self.feed.publish({"type": "run_end", "result": payload, "account": account})
        return payload

    def cancel(self) -> bool:
        """Stop the running command at its next tick (the robot halts where it is); False when none runs."""
        if not self.running:
            return False
        self._cancel.set()
        return True

    def plan(self, command: str) -> dict:
        """What `cogplan plan --json` prints for `command` from the state the session observes now."""
        from cogplan.pipeline import plan_payload

        if not self._running.acquire(blocking=False):
            raise Busy(f"session {self.id} is running {self.showing.command!r}")
        try:
            self._chooser_for(command)
            return plan_payload(self.session.plan(command))
        finally:
            self._running.release()

    def reset(self) -> None:
        if not self._running.acquire(blocking=False):
            raise Busy(f"session {self.id} is running {self.showing.command!r}; cancel it first")
        try:
            self.session.reset()
            self.showing = _Showing()
            self._watch_camera()
        finally:
            self._running.release()

    def habits(self) -> list[dict]:
        """The household's habits the session was told, as `cogplan run --json` gives them."""
        return [habit.to_json() for habit in self.session.habits]

    def forget(self, what: str = "") -> list[dict]:
        """Forget the habits about `what` (all when empty); the habits left."""
        if not self._running.acquire(blocking=False):
            raise Busy(f"session {self.id} is running {self.showing.command!r}; cancel it first")
        try:
            self.session.forget(what)
        finally:
            self._running.release()
        return self.habits()

    def state(self) -> list[str]:
        static = set(self.session.scene.domain.static)
        return sorted(str(a) for a in self.session.state if a.predicate not in static)

    def close(self) -> None:
        """Stop what runs, wait for it to end, and close the backend (a recording is saved)."""
        self._closed = True
        self.cancel()
        with self._running:
            self.session.close()

    # --- what a run shows --------------------------------------------------------------------------

    def _on_event(self, event, trace) -> None:
        if event.kind == "tick":
            self._show_tree(event.data["root"])
            if self._cancel.is_set():
                raise Cancelled()
            return
        if trace is not None:
            trace.event(event)
        if event.kind == "plan":
            plans = (self.showing.plan or {}).get("plans", []) + [list(event.data.get("steps", []))]
            self._show_plan({"type": "plan", "plans": plans, "stage": event.stage, "step": None})
        elif event.kind == "action_start" and self.showing.plan and not event.data.get("recover"):
            steps = self.showing.plan["plans"][-1]
            action = event.data.get("action")
            if action in steps:
                self._show_plan({**self.showing.plan, "step": steps.index(action)})
        if event.kind in SHOWN_KINDS:
            shown = {"kind": event.kind, "stage": event.stage, "message": event.message,
                     "data": {k: v for k, v in event.data.items() if k != "root"}}
            self.showing.trace = (self.showing.trace + [shown])[-TRACE_KEPT:]
            self.feed.publish({"type": "event", "event": shown})

    def _show_plan(self, message: dict) -> None:
        self.showing.plan = message
        self.feed.publish(message)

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
        self.feed.publish({"type": "tree", "tree": snapshot})

    def _watch_camera(self) -> None:
        watch = getattr(self.session.backend, "watch_camera", None)
        if watch is not None:
            watch(self._show_frame, wanted=lambda: self.feed.viewers > 0)

    def _show_frame(self, jpeg: bytes, sim_time: float) -> None:
        self.showing.frame = base64.b64encode(jpeg).decode("ascii")
        self.feed.publish({"type": "frame", "jpeg": self.showing.frame, "t": round(sim_time, 3)})

    def _show_frame_now(self) -> None:
        if self._running.acquire(blocking=False):  # the backend is the run's while one runs
            try:
                self._show_frame(self.session.backend.camera_jpeg(), self.session.backend.sim_time_s)
            finally:
                self._running.release()

    def camera_jpeg(self) -> bytes | None:
        if self.showing.frame is None and self.backend_name == "pybullet":
            self._show_frame_now()
        return base64.b64decode(self.showing.frame) if self.showing.frame else None

    def _chooser_for(self, command: str) -> None:
        if self.spec.choose == "nearest":
            from cogplan.choosing import nearest_chooser

            self.session.choose = nearest_chooser(command, self.session.scene, self.spec.planner, self.spec.timeout)

    def _open_trace(self, command: str):
        from cogplan.records import trace_path
        from cogplan.trace import TraceWriter

        try:
            trace = TraceWriter(trace_path(command), durable=False)
        except OSError:  # runs still run where traces cannot be written; the record says so
            return None
        trace.write("run_start", command=command, scene=self.session.scene.name, backend=self.backend_name,
                    seed=self.spec.seed, session=self.id)
        return trace


class Sessions:
    """The server's sessions by id, with the scenes they are made from read once."""

    def __init__(self, defaults: SessionSpec, record: Callable[[dict], str | None] | None = None,
                 limit: int = 16) -> None:
        self.defaults = defaults
        self.limit = limit
        self._record = record
        self._sessions: dict[str, ServerSession] = {}
        self._scenes: dict[str, Any] = {}
        self._lock = threading.Lock()

    def spec(self, **given) -> SessionSpec:
        """The defaults with what a request gave (None: not given)."""
        fields = {key: value for key, value in given.items() if value is not None}
        for key in ("fail", "inject"):
            if key in fields:
                fields[key] = tuple(fields[key])
        return replace(self.defaults, **fields)

    def scene(self, name: str):
        from cogplan.world import load_scene

        with self._lock:
            if name not in self._scenes:
                self._scenes[name] = load_scene(name)
            return self._scenes[name]

    def open(self, spec: SessionSpec) -> ServerSession:
        if len(self._sessions) >= self.limit:
            raise UsageError(f"the server holds its limit of {self.limit} sessions; close one first "
                             "(DELETE /api/sessions/ID)")
        session = ServerSession(spec, self.scene(spec.scene), self._record)
        with self._lock:
            self._sessions[session.id] = session
        return session

    def get(self, session_id: str) -> ServerSession:
        session = self._sessions.get(session_id)
        if session is None:
            raise NoSuchSession(f"no session {session_id!r}; open one with POST /api/sessions")
        return session

    def all(self) -> list[ServerSession]:
        return list(self._sessions.values())

    def close(self, session_id: str) -> None:
        with self._lock:
            session = self._sessions.pop(session_id, None)
        if session is None:
            raise NoSuchSession(f"no session {session_id!r}")
        session.close()

    def cancel_all(self) -> int:
        return sum(session.cancel() for session in self.all())

    def close_all(self) -> None:
        for session_id in list(self._sessions):
            try:
                self.close(session_id)
            except NoSuchSession:
                pass
