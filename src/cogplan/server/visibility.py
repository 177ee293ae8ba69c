"""What a client is shown of the server's own files: a run's trace, record and recording by path to a client
on this machine, by id (the file's name, no folders) to everyone; `GET /api/sessions/ID/trace` serves a trace."""

from __future__ import annotations

import ipaddress
from pathlib import Path

PATH_FIELDS = ("trace", "record", "recording")  # a run result's fields that name a file of the server


def is_loopback_client(scope) -> bool:
    """Whether the connection comes from this machine (its peer a loopback address); unknown peers are not."""
    client = scope.get("client")
    if not client:
        return False
    try:
        address = ipaddress.ip_address(client[0])
    except ValueError:
        return False
    mapped = getattr(address, "ipv4_mapped", None)
    return (mapped or address).is_loopback


def file_id(path: str) -> str:
    """The id of a server's file in answers: its name, without the folders it is in."""
    return Path(path).name


def result_for(result: dict | None, loopback: bool) -> dict | None:
    """A run result (`RunResult.to_json()`) as a client is shown it: each file's id beside its path, and
    the paths left out for a client that is not on this machine."""
    if result is None:
        return None
    shown = dict(result)
    for name in PATH_FIELDS:
        path = shown.pop(name, None) if not loopback else shown.get(name)
        if path:
            shown[f"{name}_id"] = file_id(path)
    return shown


def message_for(message: dict, loopback: bool) -> dict:
    """A live-feed message (hello, run_end) with its run result as `result_for` shows it."""
    if message.get("result") is None:
        return message
    return {**message, "result": result_for(message["result"], loopback)}
