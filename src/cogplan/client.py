"""Talking to a running `cogplan serve` (for `--server URL`): the standard library only, so that a one-shot
command sent to a server starts in milliseconds instead of loading the language model and planner."""

from __future__ import annotations

import json
import os
import ssl
import stat
import urllib.error
import urllib.request
from dataclasses import dataclass

from cogplan.errors import CogplanError, UsageError

SERVER_ENV = "COGPLAN_SERVER"
TOKEN_ENV = "COGPLAN_TOKEN"
TOKEN_FILE_ENV = "COGPLAN_TOKEN_FILE"
CAFILE_ENV = "COGPLAN_CAFILE"


class ServerUnreachable(CogplanError):
    """No cogplan server answers at the address given."""

    kind = "server_unreachable"


class ServerUntrusted(CogplanError):
    """The server's TLS certificate could not be verified: it may not be the server meant."""

    kind = "server_untrusted"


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


def token_from_environment() -> str | None:
    """The token of $COGPLAN_TOKEN, else of the file $COGPLAN_TOKEN_FILE names; None when neither is set."""
    token = os.environ.get(TOKEN_ENV) or None
    if token is not None:
        return token
    path = os.environ.get(TOKEN_FILE_ENV) or None
    return read_token_file(path) if path is not None else None


def read_token_file(path: str) -> str:
    """The token a file holds (its first line), refusing a file others than its owner may read or write."""
    try:
        with open(path, encoding="utf-8") as handle:
            mode = os.fstat(handle.fileno()).st_mode
            text = handle.read()
    except OSError as exc:
        raise UsageError(f"{TOKEN_FILE_ENV}: cannot read the token file {path}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise UsageError(f"{TOKEN_FILE_ENV}: the token file {path} is not text") from None
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise UsageError(f"{TOKEN_FILE_ENV}: the token file {path} has mode {stat.S_IMODE(mode):04o}, so others "
                         f"than its owner may read it; make it private with chmod 600 {path}")
    token = text.strip().splitlines()[0].strip() if text.strip() else ""
    if not token:
        raise UsageError(f"{TOKEN_FILE_ENV}: the token file {path} is empty")
    return token


@dataclass(frozen=True)
class Client:
    url: str
    token: str | None = None
    timeout: float = 3600.0  # a command runs to its end before the answer comes
    cafile: str | None = None  # https: the certificate authority to trust (default: $COGPLAN_CAFILE, else the system's)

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
        token = self.token or token_from_environment()
        if token:
            request.add_header("Authorization", f"Bearer {token}")
        try:
            with urllib.request.urlopen(request, timeout=self.timeout, context=self._tls()) as response:
                text = response.read()
        except urllib.error.HTTPError as exc:
            raise _refusal(exc) from None
        except (urllib.error.URLError, ConnectionError, TimeoutError, ssl.SSLError) as exc:
            reason = getattr(exc, "reason", exc)
            if isinstance(reason, ssl.SSLCertVerificationError):
                raise ServerUntrusted(
                    f"the server at {self.url} is not trusted: its certificate could not be verified "
                    f"({reason.verify_message or reason}); give --cafile FILE (or {CAFILE_ENV}) with the certificate "
                    "of the authority that signed it, or the server's own certificate if it signed itself") from None
            raise ServerUnreachable(f"no cogplan server answers at {self.url} ({reason}); start one with "
                                    "`cogplan serve`, or leave out --server and COGPLAN_SERVER") from None
        return json.loads(text) if text else None

    def _tls(self) -> ssl.SSLContext | None:
        """https: a context verifying the server's certificate and name, against --cafile or the system's CAs."""
        if not self.url.startswith("https://"):
            return None
        cafile = self.cafile or os.environ.get(CAFILE_ENV) or None
        try:
            return ssl.create_default_context(cafile=cafile)
        except (OSError, ssl.SSLError) as exc:
            raise UsageError(f"--cafile {cafile}: cannot read certificates from it "
                             f"({getattr(exc, 'strerror', None) or exc})") from None


def _refusal(exc: urllib.error.HTTPError) -> ServerRefused:
    try:
        error = json.loads(exc.read() or b"{}").get("error") or {}
    except (ValueError, AttributeError):
        error = {}
    message = error.get("message") or f"the server answered {exc.code} {exc.reason}"
    return ServerRefused(f"the server refused: {message}", exc.code, error)
