"""The node's commands one at a time: a bounded queue in front of a `LiveSession`, run by a thread of its own.

Every command the node takes (from the command topic or the typed action) becomes a `Job`. The
runner's thread is the only one that runs commands, resets the session or reads its state, so the
backend is only ever used from one thread. A command that comes while another runs waits in the
queue, up to `queue_limit` of them; past that it is answered `busy` at once. What the session
shows of a run (its events, its tree, camera frames) goes to an `Outlet`, with the job's id.
"""

from __future__ import annotations

import collections
import threading
from dataclasses import dataclass, field
from typing import Callable, Protocol

from cogplan.errors import Busy, CogplanError, InternalError, Interrupted
from cogplan.events import EventKind, MessageType
from cogplan.ros2.contract import Command, Refused, feedback_payload, refused_payload, result_payload
from cogplan.session.live import LiveSession

QUEUE_LIMIT = 10  # commands waiting behind the running one before more are refused as busy
IDLE_S = 0.2  # how often an idle runner looks whether the state should be published again
Say = Callable[[str, dict], None]  # (message, data): a `waiting` feedback message for the job


class Outlet(Protocol):
    """Where the runner's messages go: the node's publishers."""

    def result(self, payload: dict) -> None: ...

    def feedback(self, payload: dict) -> None: ...

    def tree(self, payload: dict) -> None: ...

    def state(self, payload: dict) -> None: ...

    def frame(self, jpeg_base64: str, sim_time: float) -> None: ...


@dataclass
class Hooks:
    """What the node adds around runs: waiting for a performer, and what follows a change of the world."""

    # Before a command runs: wait for what it needs, saying so; an error if it cannot run.
    prepare: Callable[["Job", Say], CogplanError | None] = lambda job, say: None
    # Whose world the state is published of: the state is published again when this changes (None: not yet).
    world: Callable[[], object] = lambda: 0
    before_reset: Callable[[], str] = lambda: ""  # a note for the reset's answer
    after_change: Callable[[], None] = lambda: None  # after each command and reset, in the runner's thread


@dataclass
class Job:
    """One command taken by the node, with what watches it (the typed action's goal) and, at the end, its result."""

    command: Command | None  # None: a reset
    watcher: Callable[[dict], None] | None = None  # each feedback message of this job, besides the topic
    cancelled: threading.Event = field(default_factory=threading.Event)
    done: threading.Event = field(default_factory=threading.Event)
    result: dict | None = None  # the result topic's message
    success: bool = False
    seq: int = 0

    @property
    def id(self) -> str:
        return self.command.id if self.command is not None else "reset"


class CommandRunner:
    """Runs the node's commands and resets in one thread, in the order they came."""

    def __init__(self, live: LiveSession, outlet: Outlet, queue_limit: int = QUEUE_LIMIT,
                 hooks: Hooks | None = None) -> None:
        self.live, self.outlet, self.queue_limit = live, outlet, queue_limit
        self.hooks = hooks or Hooks()
        self._queue: collections.deque[Job] = collections.deque()
        self._wake = threading.Condition()
        self._current: Job | None = None
        self._stopping = False
        self._published: object = None
        self._thread = threading.Thread(target=self._loop, name="cogplan-ros2-runner", daemon=True)
        live.listen(self._on_message)

    def start(self) -> None:
        self._thread.start()

    @property
    def running(self) -> Command | None:
        job = self._current
        return job.command if job is not None else None

    # --- taking commands (any thread) ---------------------------------------------------------------

    def submit(self, command: Command, watcher: Callable[[dict], None] | None = None) -> Job:
        """Queue `command`; refused at once (the job done, its result busy) when the queue is full."""
        job = Job(command, watcher)
        with self._wake:
            refusal = self._refusal()
            if refusal is None:
                self._queue.append(job)
                self._wake.notify_all()
        if refusal is not None:
            self._finish(job, refused_payload(Refused(command.id, command.text, refusal)))
        return job

    def _refusal(self) -> CogplanError | None:
        if self._stopping:
            return Interrupted("the node is shutting down: the command was not run")
        waiting = sum(1 for job in self._queue if job.command is not None)
        if (self._current is not None or waiting) and waiting >= self.queue_limit:
            running = self._current.command.text if self._current and self._current.command else None
            doing = f"running {running!r}" if running else "starting a command"
            return Busy(f"the node is {doing} with {waiting} waiting, its limit; send it again when one ends, "
                        "or call the cancel service")
        return None

    def refuse(self, refused: Refused) -> dict:
        """Answer a message that will not run: its result, at once."""
        payload = refused_payload(refused)
        self.outlet.result(payload)
        return payload

    def cancel(self) -> str | None:
        """Stop the running command at its next tick and drop those waiting (each answered `interrupted`);
        what was stopped, or None when nothing was running or waiting."""
        with self._wake:
            dropped = [job for job in self._queue if job.command is not None]
            for job in dropped:
                self._queue.remove(job)
            current = self._current
        for job in dropped:
            self._answer_interrupted(job, "cancelled before it ran")
        if current is not None and current.command is not None:
            current.cancelled.set()
            self.live.cancel()
        parts = [f"stopped {current.command.text!r}"] if current is not None and current.command is not None else []
        parts += [f"dropped {len(dropped)} waiting"] if dropped else []
        return "; ".join(parts) or None

    def cancel_job(self, job: Job) -> None:
        """Stop this one job: at its next tick if it runs, at once if it waits."""
        with self._wake:
            waiting = job in self._queue
            if waiting:
                self._queue.remove(job)
        if waiting:
            self._answer_interrupted(job, "cancelled before it ran")
        elif self._current is job:
            job.cancelled.set()
            self.live.cancel()

    def reset(self, timeout: float = 120.0) -> tuple[bool, str]:
        """Back to the scene's start, between commands; refused while one runs or waits."""
        job = Job(None)
        with self._wake:
            if self._current is not None or self._queue or self._stopping:
                doing = f"running {self.running.text!r}" if self.running else "busy"
                return False, f"the node is {doing}; cancel it first"
            self._queue.append(job)
            self._wake.notify_all()
        if not job.done.wait(timeout):
            return False, f"the reset did not end within {timeout:g} s"
        return job.success, (job.result or {}).get("message", "")

    def stop(self, timeout: float = 30.0) -> bool:
        """Refuse new commands, drop those waiting, stop the running one (its result is published) and end
        the thread; whether it ended in time."""
        with self._wake:
            self._stopping = True
            dropped = list(self._queue)
            self._queue.clear()
            current = self._current
            self._wake.notify_all()
        for job in dropped:
            self._answer_interrupted(job, "the node shut down before it ran")
        if current is not None:
            current.cancelled.set()
            self.live.cancel()
        if self._thread.is_alive():
            self._thread.join(timeout)
        return not self._thread.is_alive()

    # --- the runner's thread -------------------------------------------------------------------------

    def _loop(self) -> None:
        self._publish_state_if_new()
        while True:
            with self._wake:
                if not self._queue and not self._stopping:
                    self._wake.wait(IDLE_S)
                if not self._queue:
                    if self._stopping:
                        return
                    job = None
                else:
                    job = self._current = self._queue.popleft()
            if job is None:
                self._publish_state_if_new()
                continue
            try:
                self._reset(job) if job.command is None else self._run(job)
            finally:
                with self._wake:
                    self._current = None

    def _run(self, job: Job) -> None:
        command = job.command
        error = self.hooks.prepare(job, lambda message, data: self._feedback(job, EventKind.WAITING, message, data))
        if error is None and job.cancelled.is_set():
            error = Interrupted(f"interrupted: stopped {command.text!r} before it ran: nothing was done")
        if error is not None:
            payload = refused_payload(Refused(command.id, command.text, error))
        else:
            try:
                result = self.live.run(command.text, wait=True)
                payload, job.success = result_payload(result.to_json(), command.id), result.success
            except CogplanError as exc:  # the session closed under it
                payload = refused_payload(Refused(command.id, command.text, exc))
            except Exception as exc:  # a bug: this command fails, the node goes on
                payload = refused_payload(Refused(command.id, command.text, InternalError(
                    f"internal error: {type(exc).__name__}: {exc}")))
        self._finish(job, payload)
        self._after_change()

    def _reset(self, job: Job) -> None:
        try:
            note = self.hooks.before_reset()
            self.live.reset()
            job.success, message = True, "back to the scene's start" + (f"; {note}" if note else "")
        except CogplanError as exc:
            message = exc.message
        job.result = {"message": message}
        job.done.set()
        self._after_change()

    def _after_change(self) -> None:
        self._published = None
        self._publish_state_if_new()
        self.hooks.after_change()

    def _publish_state_if_new(self) -> None:
        world = self.hooks.world()
        if world is None or world == self._published:
            return
        self._published = world
        self.outlet.state({"state": self.live.state()})

    def _finish(self, job: Job, payload: dict) -> None:
        job.result = payload
        self.outlet.result(payload)
        job.done.set()

    def _answer_interrupted(self, job: Job, why: str) -> None:
        command = job.command
        error = Interrupted(f"interrupted: {command.text!r} was {why}: nothing was done")
        self._finish(job, refused_payload(Refused(command.id, command.text, error)))

    # --- what the session shows (the run's thread) -------------------------------------------------

    def _on_message(self, message: dict) -> None:
        kind = message["type"]
        if kind == MessageType.FRAME:
            self.outlet.frame(message["jpeg"], message["t"])
            return
        job = self._current
        if job is None or job.command is None:
            return
        if job.cancelled.is_set():
            self.live.cancel()  # a cancel that came as the run started, before the session cleared its flag
        if kind == MessageType.RUN_START:
            self._feedback(job, EventKind.RUN_START, job.command.text, {})
        elif kind == MessageType.EVENT:
            self._send_feedback(job, message["event"])
        elif kind == MessageType.TREE:
            self.outlet.tree({**message["tree"], "id": job.id})
        elif kind == MessageType.RUN_END:
            result = message["result"]
            self._feedback(job, EventKind.RUN_END, message["account"],
                           {"success": result.get("success"), "error": result.get("error")})

    def _feedback(self, job: Job, kind: EventKind, message: str, data: dict) -> None:
        self._send_feedback(job, {"kind": kind.value, "stage": 0, "message": message, "data": data})

    def _send_feedback(self, job: Job, event: dict) -> None:
        payload = feedback_payload(event, job.id, job.seq)
        job.seq += 1
        self.outlet.feedback(payload)
        if job.watcher is not None:
            job.watcher(payload)
