"""The server's sessions: each a `LiveSession` (a world and backend of its own, one command at a time),
its messages handed to the event loop of every page and program watching it."""

from __future__ import annotations

import asyncio
import json
import threading
from pathlib import Path
from typing import Any

from cogplan.errors import NotFound, UsageError
from cogplan.events import MessageType
from cogplan.server.scenes import SceneRules, scene_from_toml
from cogplan.server.visibility import file_id, message_for
from cogplan.session.config import RunConfig
from cogplan.session.live import LiveSession

QUEUE_LIMIT = 500  # messages waiting for one slow viewer before the oldest are dropped
TRACES_KEPT = 1000  # of a session's runs, the traces `GET /api/sessions/ID/trace` serves by id
# The API's names for a session's settings, and the RunConfig field each sets.
SETTINGS = {"scene": "scene", "backend": "backend", "planner": "planner", "timeout": "timeout", "retries": "retries",
            "max_replans": "max_replans", "seed": "seed", "nlu": "reader", "choose": "chooser", "fail": "failures",
            "inject": "faults", "sequential": "sequential", "robots": "robots"}
# The API's words for who answers "which one?": a question back, or the cheapest plan.
CHOOSE_WORDS = {"question": "ask", "nearest": "nearest"}


class NoSuchSession(NotFound):
    """No session has that id (it was closed, or never made)."""


class LiveFeed:
    """Messages for every connected viewer of one session, handed from the run's thread to each
    viewer's event loop; a viewer too slow to keep up loses its oldest messages, not the run. A viewer
    not on this machine is sent the run results without the server's paths (`visibility.message_for`)."""

    def __init__(self) -> None:
        self._viewers: dict[asyncio.Queue, tuple[asyncio.AbstractEventLoop, bool]] = {}
        self._lock = threading.Lock()

    def join(self, loopback: bool = True) -> asyncio.Queue:
        queue: asyncio.Queue = asyncio.Queue()
        with self._lock:
            self._viewers[queue] = (asyncio.get_running_loop(), loopback)
        return queue

    def leave(self, queue: asyncio.Queue) -> None:
        with self._lock:
            self._viewers.pop(queue, None)

    @property
    def viewers(self) -> int:
        return len(self._viewers)

    def publish(self, message: dict) -> None:
        with self._lock:
            viewers = list(self._viewers.items())
        texts: dict[bool, str] = {}
        for queue, (loop, loopback) in viewers:
            if loopback not in texts:
                texts[loopback] = json.dumps(message_for(message, loopback), default=str)
            try:
                loop.call_soon_threadsafe(_offer, queue, texts[loopback])
            except RuntimeError:  # that viewer's loop has closed
                self.leave(queue)

    def publish_end(self) -> None:
        """Tell every viewer the feed ends (the server is stopping)."""
        with self._lock:
            viewers = list(self._viewers.items())
        for queue, (loop, _) in viewers:
            try:
                loop.call_soon_threadsafe(queue.put_nowait, None)
            except RuntimeError:
                pass


def _offer(queue: asyncio.Queue, text: str) -> None:
    if queue.qsize() >= QUEUE_LIMIT:
        queue.get_nowait()
    queue.put_nowait(text)


class ServerSession(LiveSession):
    """A live session served over HTTP: its messages go to the pages watching, frames only while one does;
    the traces of its runs are kept by id, for `trace()`."""

    def __init__(self, config: RunConfig, scene=None, front_end: str = "serve") -> None:
        super().__init__(config, scene, front_end=front_end)
        self.feed = LiveFeed()
        self.traces: dict[str, str] = {}  # a trace's id: its path, for the session's runs in order
        self.listen(self.feed.publish)
        self.listen(self._keep_trace)
        self.show_camera_while(lambda: self.feed.viewers > 0)

    def describe(self) -> dict:
        return {**super().describe(), "viewers": self.feed.viewers}

    def trace(self, trace_id: str | None = None) -> tuple[str, list[dict]]:
        """A run's trace, the last one unless `trace_id` names another of this session's: its id and events."""
        if trace_id is None and self.traces:
            trace_id = next(reversed(self.traces))
        path = self.traces.get(trace_id) if trace_id is not None else None
        if path is None:
            raise NotFound(f"session {self.id} has no trace {trace_id!r}" if trace_id is not None
                           else f"session {self.id} has run no command with a trace yet")
        try:
            lines = Path(path).read_text(encoding="utf-8").splitlines()
        except OSError:
            raise NotFound(f"trace {trace_id!r} of session {self.id} is no longer kept") from None
        return trace_id, [json.loads(line) for line in lines if line.strip()]

    def _keep_trace(self, message: dict) -> None:
        path = (message.get("result") or {}).get("trace") if message.get("type") == MessageType.RUN_END else None
        if path:
            self.traces[file_id(path)] = path
            while len(self.traces) > TRACES_KEPT:
                self.traces.pop(next(iter(self.traces)))


class Sessions:
    """The server's sessions by id, with the scenes they are made from read once."""

    def __init__(self, defaults: RunConfig, limit: int = 16, front_end: str = "serve",
                 scene_rules: SceneRules = SceneRules()) -> None:
        self.defaults = defaults
        self.limit = limit
        self.front_end = front_end
        self.scene_rules = scene_rules
        self._sessions: dict[str, ServerSession] = {}
        self._scenes: dict[str, Any] = {}
        self._lock = threading.Lock()

    def config(self, **given) -> RunConfig:
        """The defaults with what a request gave, by the API's names (None: not given)."""
        chosen = {SETTINGS[key]: value for key, value in given.items() if key in SETTINGS and value is not None}
        if "chooser" in chosen:
            chosen["chooser"] = CHOOSE_WORDS[chosen["chooser"]]
        unknown = sorted(key for key in given if key not in SETTINGS)
        if unknown:
            raise UsageError(f"unknown session setting(s): {', '.join(unknown)}")
        return self.defaults.with_(**chosen)

    def requested(self, settings: dict) -> tuple[RunConfig, Any]:
        """The RunConfig and the scene of a request's settings (the API's names; None: not given): its scene a
        named one, a file under the scene folder, or `scene_toml`'s content (`scene.SceneRules`)."""
        settings = dict(settings)
        scene_toml, scene = settings.pop("scene_toml", None), settings.get("scene")
        if scene_toml is not None and scene is not None:
            raise UsageError("give scene (a scene's name) or scene_toml (a scene file's content), not both")
        config = self.config(**settings)
        if scene_toml is not None:
            return config, scene_from_toml(scene_toml)
        if scene is None:
            return config, self.scene(config.scene)
        if not self.scene_rules.is_named(scene):
            return config, self.scene_rules.load(scene)
        with self._lock:  # a named scene: read once
            if scene not in self._scenes:
                self._scenes[scene] = self.scene_rules.load(scene)
            return config, self._scenes[scene]

    def scene(self, name: str):
        """The scene of the server's own settings (a name, or a path its operator gave), read once."""
        from cogplan.world import load_scene

        with self._lock:
            if name not in self._scenes:
                self._scenes[name] = load_scene(name)
            return self._scenes[name]

    def open(self, config: RunConfig, scene=None) -> ServerSession:
        """A new session of `config`, in `scene` (else the scene `config` names, read once)."""
        if len(self._sessions) >= self.limit:
            raise UsageError(f"the server holds its limit of {self.limit} sessions; close one first "
                             "(DELETE /api/sessions/ID)")
        session = ServerSession(config, scene if scene is not None else self.scene(config.scene),
                                front_end=self.front_end)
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
