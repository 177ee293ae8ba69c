"""Talking to a running `cogplan serve` (for `--server URL`): the standard library only, so that a one-shot
command sent to a server starts in milliseconds instead of loading the language model and planner."""

from __future__ import annotations

import json
import os
import urllib.error
import urllib.request
from dataclasses import dataclass

from cogplan.errors import CogplanError, UsageError

SERVER_ENV = "COGPLAN_SERVER"
TOKEN_ENV = "COGPLAN_TOKEN"


class ServerUnreachable(CogplanError):
    """No cogplan server answers at the address given."""

    kind = "server_unreachable"


class ServerRefused(CogplanError):
    """The server answered the request with an error of its own (busy, unauthorised, bad request…)."""

    kind = "server_refused"

    def __init__(self, message: str, status: int, error: dict) -> None:
        super().__init__(message)
        self.status, self.error = status, error
        self.kind = error.get("kind", "server_refused")


def server_address(given: str | None) -> str | None:
    """--server's URL, else $COGPLAN_SERVER's; None when neither is set."""
    url = given or os.environ.get(SERVER_ENV) or None
    if url is None:
        return None
    if not url.startswith(("http://", "https://")):
        raise UsageError(f"--server takes a URL such as http://127.0.0.1:8765, not {url!r}")
    return url.rstrip("/")


@dataclass(frozen=True)
class Client:
    url: str
    token: str | None = None
    timeout: float = 3600.0  # a command runs to its end before the answer comes

    def get(self, path: str) -> dict:
        return self._send("GET", path, None)

    def post(self, path: str, body: dict) -> dict:
        return self._send("POST", path, body)

    def delete(self, path: str) -> None:
        self._send("DELETE", path, None)

    def _send(self, method: str, path: str, body: dict | None):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.url + path, data=data, method=method)
        request.add_header("Content-Type", "application/json")
        token = self.token or os.environ.get(TOKEN_ENV)
        if token:
            request.add_header("Authorization", f"Bearer {token}")
        try:
            with urllib.request.urlopen(request, timeout=self.timeout) as response:
                text = response.read()
        except urllib.error.HTTPError as exc:
            raise _refusal(exc) from None
        except (urllib.error.URLError, ConnectionError, TimeoutError) as exc:
            reason = getattr(exc, "reason", exc)
            raise ServerUnreachable(f"no cogplan server answers at {self.url} ({reason}); start one with "
                                    "`cogplan serve`, or leave out --server and COGPLAN_SERVER") from None
        return json.loads(text) if text else None


def _refusal(exc: urllib.error.HTTPError) -> ServerRefused:
    try:
        error = json.loads(exc.read() or b"{}").get("error") or {}
    except (ValueError, AttributeError):
        error = {}
    message = error.get("message") or f"the server answered {exc.code} {exc.reason}"
    return ServerRefused(f"the server refused: {message}", exc.code, error)
