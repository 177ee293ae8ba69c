"""The outermost layer of `cogplan serve`: the Host and Origin checks, the token, the body size limit, the
access log, and a last catch so that no traceback ever reaches a client (or the server's output)."""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
from dataclasses import dataclass, field
from urllib.parse import parse_qsl, urlencode

from cogplan.server.hosts import STATE_CHANGING, HostPolicy
from cogplan.server.visibility import is_loopback_client

log = logging.getLogger("cogplan.serve")

MAX_BODY_BYTES = 64 * 1024  # a command, a session's settings: far less than this
SHOWN_HEADER_CHARS = 80  # of a refused Host or Origin, in the log


@dataclass(frozen=True)
class ApiLimits:
    token: str | None = None  # when set, every /api/ request but /api/health needs it (Bearer, or ?token= for pages)
    max_body_bytes: int = MAX_BODY_BYTES
    hosts: HostPolicy = field(default_factory=HostPolicy)
    access_log: bool = False  # a line per request on the cogplan.serve logger (a token in the query string hidden)


class Guard:
    """The server's ASGI app: `app` (FastAPI) behind the checks of `limits`, in the order a request meets them:
    Host, Origin (state-changing requests and WebSocket handshakes), token, body size."""

    def __init__(self, app, limits: ApiLimits) -> None:
        self.app, self.limits = app, limits
        self._token_digest = _digest(limits.token.encode()) if limits.token else None

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        status = {"code": None}

        async def watched_send(message) -> None:
            if message["type"] in ("http.response.start", "websocket.http.response.start"):
                status["code"] = message["status"]
            elif message["type"] == "websocket.accept":
                status["code"] = 101
            elif message["type"] == "websocket.close" and status["code"] is None:
                status["code"] = 403
            await send(message)

        try:
            await self._checked(scope, receive, watched_send, status)
        finally:
            if self.limits.access_log:
                log.info('%s "%s %s" %s', _client(scope), _method(scope), _shown_path(scope), status["code"] or "-")

    async def _checked(self, scope, receive, send, status) -> None:
        headers = _headers(scope)
        refusal = self._refusal(scope, headers)
        if refusal is not None:
            code, kind, message, why = refusal
            log.warning("refused %s %s from %s: %s", _method(scope), scope.get("path", ""), _client(scope), why)
            if scope["type"] == "websocket" and kind == "unauthorized":
                await send({"type": "websocket.close", "code": 4401, "reason": "a token is needed"})
                return
            return await _refuse(scope, send, code, kind, message)
        if scope["type"] == "http":
            replayed = await self._whole_body(scope, receive, send)
            if replayed is None:
                return
            receive = replayed
        try:
            await self.app(scope, receive, send)
        except Exception as exc:  # a bug: one line in the server's log, a JSON error to the client
            log.error("internal error on %s %s: %s: %s", _method(scope), scope.get("path", ""), type(exc).__name__, exc)
            if scope["type"] == "http" and status["code"] is None:
                detail = f": {exc}" if is_loopback_client(scope) else " (the server's log says more)"
                await send_json(send, 500, "internal", f"internal error: {type(exc).__name__}{detail}")

    def _refusal(self, scope, headers: dict[bytes, bytes]) -> tuple[int, str, str, str] | None:
        """(status, kind, message to the client, reason for the log) of a request refused; None when it may go on."""
        hosts = self.limits.hosts
        host = headers.get(b"host", b"").decode("latin-1") or None
        arrived_at = (scope.get("server") or (None,))[0]
        if not hosts.accepts_host(host, arrived_at):
            return (421, "host_not_allowed",
                    "this server does not answer to the host this request names (its Host header); ask for it by "
                    "its address, or start it with --allowed-host NAME to answer to NAME",
                    f"Host {_shown(host)} is not a name this server answers to")
        origin = headers.get(b"origin", b"").decode("latin-1") or None
        if origin is not None and (scope["type"] == "websocket" or scope.get("method") in STATE_CHANGING) \
                and not hosts.accepts_origin(origin, host, scope.get("scheme")):
            return (403, "origin_not_allowed",
                    "a web page of another site may not drive this server; start it with --allowed-origin ORIGIN "
                    "to let that site's pages in",
                    f"Origin {_shown(origin)} is not one of this server's pages")
        path = scope.get("path", "")
        if self._token_digest and path.startswith("/api/") and path != "/api/health" \
                and not self._authorised(scope, headers):
            return (401, "unauthorized",
                    "this server needs its token: Authorization: Bearer TOKEN (or ?token=TOKEN)",
                    "no token, or not the server's")
        return None

    def _authorised(self, scope, headers: dict[bytes, bytes]) -> bool:
        """Whether the request carries the token: compared as digests, in constant time whatever its length."""
        given = []
        authorization = headers.get(b"authorization", b"")
        if authorization.startswith(b"Bearer "):
            given.append(authorization[len(b"Bearer "):])
        given += [value.encode() for name, value in _query(scope) if name == "token"]
        matches = [hmac.compare_digest(_digest(token), self._token_digest) for token in given]
        return any(matches)

    async def _whole_body(self, scope, receive, send):
        """The request's body read up to the limit, handed on as one message; None when refused."""
        limit = self.limits.max_body_bytes
        declared = _headers(scope).get(b"content-length")
        too_large = f"the request body is over the server's limit of {limit} bytes"
        if declared is not None and declared.isdigit() and int(declared) > limit:
            await send_json(send, 413, "too_large", too_large)
            return None
        body, more = b"", True
        while more:
            message = await receive()
            if message["type"] == "http.disconnect":
                return None
            body += message.get("body", b"")
            more = message.get("more_body", False)
            if len(body) > limit:
                await send_json(send, 413, "too_large", too_large)
                return None
        handed = False

        async def replay():
            nonlocal handed
            if not handed:
                handed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        return replay


def _digest(token: bytes) -> bytes:
    return hashlib.sha256(token).digest()


def _headers(scope) -> dict[bytes, bytes]:
    """The request's headers by lower-case name; a name sent twice keeps its first value."""
    found: dict[bytes, bytes] = {}
    for name, value in scope.get("headers", []):
        found.setdefault(name.lower(), value)
    return found


def _query(scope) -> list[tuple[str, str]]:
    return parse_qsl(scope.get("query_string", b"").decode("latin-1"), keep_blank_values=True)


def _method(scope) -> str:
    return scope.get("method", "WS") if scope["type"] == "http" else "WS"


def _client(scope) -> str:
    client = scope.get("client")
    return f"{client[0]}:{client[1]}" if client else "?"


def _shown(header: str | None) -> str:
    return "(none)" if header is None else repr(header[:SHOWN_HEADER_CHARS])


def _shown_path(scope) -> str:
    """The request's path and query for the log, with a token's value hidden."""
    query = _query(scope)
    if not query:
        return scope.get("path", "")
    hidden = [(name, "[hidden]" if name == "token" else value) for name, value in query]
    return f"{scope.get('path', '')}?{urlencode(hidden, safe='[]/')}"


async def _refuse(scope, send, status: int, kind: str, message: str) -> None:
    """The refusal as the error JSON; a WebSocket handshake's as an HTTP answer where the server can send one."""
    if scope["type"] == "http":
        return await send_json(send, status, kind, message)
    if "websocket.http.response" in scope.get("extensions", {}):
        return await send_json(send, status, kind, message, prefix="websocket.")
    await send({"type": "websocket.close", "code": 4000 + status, "reason": kind})


async def send_json(send, status: int, kind: str, message: str, prefix: str = "") -> None:
    """An error answer, `{"error": {"kind", "message"}}`, sent through ASGI `send`."""
    body = json.dumps({"error": {"kind": kind, "message": message}}).encode()
    await send({"type": f"{prefix}http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
    await send({"type": f"{prefix}http.response.body", "body": body})
