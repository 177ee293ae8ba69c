"""Starting and stopping `cogplan serve`: the listening socket, uvicorn, and a clean stop on SIGTERM or Ctrl-C."""

from __future__ import annotations

import contextlib
import ipaddress
import logging
import socket
import sys
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, Iterator

import uvicorn

from cogplan.errors import UsageError
from cogplan.server.sessions import Sessions
from cogplan.session.config import RunConfig

DEFAULT_PORT = 8765
GRACE_S = 20  # after SIGTERM: how long running commands get to stop and connections to close
VIEW_WAIT_S = 10.0  # run --view: how long the run waits for the page to open before it starts anyway
DRAIN_S = 5.0  # stop(): how long viewers get to receive what was published before the server closes


@dataclass(frozen=True)
class ServeConfig:
    host: str = "127.0.0.1"
    port: int = DEFAULT_PORT
    token: str | None = None
    defaults: RunConfig = field(default_factory=lambda: RunConfig(durable_trace=False))
    max_body_bytes: int = 64 * 1024
    max_sessions: int = 16
    access_log: bool = False


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def check_config(config: ServeConfig) -> None:
    """Refuse, before anything starts, a server others could reach without a token."""
    if not is_loopback(config.host) and not config.token:
        raise UsageError(f"listening on {config.host} lets other machines drive the robot: give --token TOKEN "
                         "(or COGPLAN_TOKEN), which every client must send as 'Authorization: Bearer TOKEN'")
    if config.token is not None and len(config.token) < 8:
        raise UsageError("--token must be at least 8 characters")


def bind(host: str, port: int) -> socket.socket:
    """The listening socket, bound now so that a port in use is said at once (port 0: any free one)."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host.strip("[]"), port))
    except OSError as exc:
        sock.close()
        reason = "is in use (is a cogplan serve already running? choose another with --port)" \
            if exc.errno == 98 else f"cannot be listened on: {exc.strerror or exc}"
        raise UsageError(f"{host}:{port} {reason}") from None
    sock.listen(128)
    sock.set_inheritable(True)
    return sock


def address_of(sock: socket.socket) -> str:
    host, port = sock.getsockname()[:2]
    return f"http://{'[' + host + ']' if ':' in host else host}:{port}"


class Server:
    """The sessions, the app and uvicorn; `run()` serves until SIGTERM, Ctrl-C or `stop()`."""

    def __init__(self, config: ServeConfig, front_end: str = "serve") -> None:
        from cogplan.server.app import ApiLimits, create_app

        check_config(config)
        self.config = config
        self.sessions = Sessions(config.defaults, limit=config.max_sessions, front_end=front_end)
        self.sock = bind(config.host, config.port)
        self.url = address_of(self.sock)
        app = create_app(self.sessions, ApiLimits(config.token, config.max_body_bytes))
        uv_config = uvicorn.Config(app, log_level="warning", access_log=config.access_log, lifespan="off",
                                   timeout_graceful_shutdown=GRACE_S, ws="websockets-sansio")
        self._uvicorn = _Uvicorn(uv_config, on_exit=self._stopping)
        logging.getLogger("cogplan.serve").setLevel(logging.INFO)

    def warm_up(self) -> None:
        """Read the default scene and load the language model and the planner before the first command."""
        from cogplan.language import language_model
        from cogplan.planning import warm_up

        language_model()
        warm_up(self.sessions.scene(self.config.defaults.scene))

    def run(self) -> None:
        try:
            self._uvicorn.run(sockets=[self.sock])
        finally:
            self.sessions.close_all()  # each running command stopped, its trace and record closed
            self.sock.close()

    def start_in_background(self) -> threading.Thread:
        """Serve from another thread (for `cogplan run --view`); signals stay the main thread's."""
        thread = threading.Thread(target=self.run, name="cogplan-serve", daemon=True)
        thread.start()
        return thread

    def stop(self) -> None:
        """Stop from another thread: viewers first receive all that was published (the end of the run
        included) and are closed normally; only then does uvicorn shut down, closing what remains."""
        self._stopping()
        _wait_until(lambda: not any(session.feed.viewers for session in self.sessions.all()), DRAIN_S)
        self._uvicorn.should_exit = True

    def _stopping(self) -> None:
        stopped = self.sessions.cancel_all()
        for session in self.sessions.all():
            session.feed.publish_end()
        if stopped:
            print(f"cogplan serve: stopping {stopped} running command(s)", file=sys.stderr, flush=True)


class _Uvicorn(uvicorn.Server):
    """uvicorn's server, telling cogplan first when a signal asks it to stop, so that running commands
    end rather than keep their requests (and so the stop) waiting."""

    def __init__(self, config: uvicorn.Config, on_exit: Callable[[], None]) -> None:
        super().__init__(config)
        self._on_exit = on_exit

    def handle_exit(self, sig, frame) -> None:
        self._on_exit()
        super().handle_exit(sig, frame)
        self._captured_signals.clear()  # stopped as asked: exit 0, rather than die by the signal afterwards


@contextlib.contextmanager
def watched_session(config: RunConfig, port: int | None) -> Iterator[tuple[Server, object]]:
    """A server on loopback with one session for `cogplan run --view`, stopped on leaving.

    The server takes `port` when given, else DEFAULT_PORT, else any free port (another
    cogplan may hold the default). Yields (server, session).
    """
    try:
        server = Server(ServeConfig(port=DEFAULT_PORT if port is None else port, defaults=config), front_end="run")
    except UsageError:
        if port is not None:
            raise
        server = Server(ServeConfig(port=0, defaults=config), front_end="run")
    thread = server.start_in_background()
    try:
        yield server, server.sessions.open(config)
    finally:
        server.stop()
        thread.join(timeout=30)


def wait_for_a_viewer(session, seconds: float = VIEW_WAIT_S) -> bool:
    """Wait up to `seconds` for someone to open the session's page; whether someone did."""
    return _wait_until(lambda: session.feed.viewers > 0, seconds)


def _wait_until(done: Callable[[], bool], seconds: float, interval: float = 0.05) -> bool:
    """Poll `done` until it holds or `seconds` pass; whether it holds."""
    deadline = time.monotonic() + seconds
    while not done() and time.monotonic() < deadline:
        time.sleep(interval)
    return done()
