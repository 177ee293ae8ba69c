"""A real `cogplan serve` for tests: started in a subprocess on a free port, talked to over HTTP, stopped by SIGTERM."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import ssl
import subprocess
import time
import urllib.error
import urllib.request
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import pytest

from paths import COGPLAN

SERVER_START_S = 180.0  # a loaded 2-core machine takes tens of seconds to load spaCy and the planner
SERVER_STOP_S = 20.0


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def request(method: str, url: str, body: dict | None = None, timeout: float = 10.0, token: str | None = None,
            headers: dict | None = None, context: ssl.SSLContext | None = None) -> tuple[int, dict | None]:
    """One HTTP request with a JSON body (and `headers`: Host, Origin…); the status and the parsed JSON answer."""
    data = json.dumps(body).encode() if body is not None else None
    headers = {**({"Content-Type": "application/json"} if body is not None else {}), **(headers or {})}
    if token:
        headers["Authorization"] = f"Bearer {token}"
    try:
        with urllib.request.urlopen(urllib.request.Request(url, data, headers, method=method), timeout=timeout,
                                    context=context) as answer:
            status, text = answer.status, answer.read()
    except urllib.error.HTTPError as error:
        status, text = error.code, error.read()
    return status, json.loads(text) if text else None


@dataclass
class Served:
    """A running `cogplan serve`, its process and its output so far."""

    url: str
    process: subprocess.Popen
    log: Path
    context: ssl.SSLContext | None = None  # https: what trusts the server's certificate

    def request(self, method: str, path: str, body: dict | None = None, token: str | None = None,
                timeout: float = 10.0, headers: dict | None = None) -> tuple[int, dict | None]:
        return request(method, self.url + path, body, timeout, token, headers, self.context)

    def output(self) -> str:
        return self.log.read_text()


def wait_until(condition, what: str, limit_s: float = 60.0) -> None:
    deadline = time.monotonic() + limit_s
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"waited {limit_s:g} s for {what}")
        time.sleep(0.1)


@contextlib.contextmanager
def launched(folder: Path, *options: str, host: str = "127.0.0.1", cafile: Path | None = None,
             env: dict | None = None) -> Iterator[Served]:
    """`cogplan serve OPTIONS` on a free port, its runs recorded in FOLDER/runs; asked for at `host` (with
    --tls-cert among the options: over HTTPS, trusting `cafile`). At the end it must stop on SIGTERM (unless
    the test stopped it) with status 0, and its output must hold no traceback."""
    port = free_port()
    log_path = folder / "serve.log"
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(folder / "runs"), **(env or {})}
    with log_path.open("w") as log:
        process = subprocess.Popen([str(COGPLAN), "serve", "--port", str(port), *options], stdin=subprocess.DEVNULL,
                                   stdout=log, stderr=subprocess.STDOUT, env=env)
    tls = "--tls-cert" in options
    context = ssl.create_default_context(cafile=str(cafile) if cafile else None) if tls else None
    served = Served(f"{'https' if tls else 'http'}://{host}:{port}", process, log_path, context)
    deadline = time.monotonic() + SERVER_START_S
    while True:
        if process.poll() is not None:
            pytest.fail(f"cogplan serve exited with status {process.returncode} before answering:\n{served.output()}")
        try:
            if served.request("GET", "/api/health", timeout=2)[0] == 200:
                break
        except OSError:
            pass
        if time.monotonic() > deadline:
            process.kill()
            pytest.fail(f"cogplan serve did not answer /api/health within {SERVER_START_S:g} s:\n{served.output()}")
        time.sleep(0.2)
    yield served
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=SERVER_STOP_S)
        except subprocess.TimeoutExpired:
            process.kill()
            pytest.fail(f"cogplan serve did not stop within {SERVER_STOP_S:g} s of SIGTERM:\n{served.output()}")
    assert process.returncode == 0, f"cogplan serve exited with status {process.returncode}:\n{served.output()}"
    assert "Traceback" not in served.output(), served.output()
