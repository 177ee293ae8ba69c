"""A chat-completions endpoint on loopback for the language-model reader's tests: it answers what a test scripts."""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Callable


def completion(content: str) -> bytes:
    """A chat-completions response body whose one choice says `content`."""
    return json.dumps({
        "id": "chatcmpl-loopback", "object": "chat.completion", "created": int(time.time()), "model": "loopback",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
    }).encode()


@dataclass
class Reply:
    """What the server sends: a status, a body, and how long it waits first."""

    body: bytes
    status: int = 200
    delay_s: float = 0.0


@dataclass
class ChatServer:
    """The server's address and what it was asked; set `reply` to what it answers next."""

    url: str
    # What it answers: a Reply, or a function of the request's JSON body giving one.
    reply: Reply | Callable[[dict], Reply] = field(default_factory=lambda: Reply(completion('{"goals": []}')))
    requests: list[dict] = field(default_factory=list)

    def answer(self, content: str, **options) -> None:
        self.reply = Reply(completion(content), **options)


def start_chat_server() -> tuple[ChatServer, ThreadingHTTPServer]:
    """A server on 127.0.0.1 at a free port, serving in a daemon thread until `shutdown()`."""
    state = ChatServer(url="")

    class Handler(BaseHTTPRequestHandler):
        def do_POST(self) -> None:  # noqa: N802 (http.server's name)
            length = int(self.headers.get("Content-Length", 0))
            body = json.loads(self.rfile.read(length) or b"{}")
            state.requests.append({"path": self.path, "body": body,
                                   "authorization": self.headers.get("Authorization", "")})
            reply = state.reply(body) if callable(state.reply) else state.reply
            if reply.delay_s:
                time.sleep(reply.delay_s)
            if self.path.rstrip("/") != "/v1/chat/completions":
                reply = Reply(b'{"error": {"message": "not found"}}', status=404)
            try:
                self.send_response(reply.status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(reply.body)))
                self.end_headers()
                self.wfile.write(reply.body)
            except (BrokenPipeError, ConnectionResetError):  # the client gave up waiting
                pass

        def log_message(self, *args) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    server.daemon_threads = True
    state.url = f"http://127.0.0.1:{server.server_address[1]}/v1"
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return state, server
