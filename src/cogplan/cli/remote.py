"""`--server URL`: `plan`, `run` and `shell` sent to a running `cogplan serve`, with the same output and exit
status as doing the work here (the standard library only, so nothing heavy loads)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from cogplan.cli.output import report_error_json
from cogplan.errors import UsageError


def server_url(args: argparse.Namespace) -> str | None:
    """The server the work goes to: --server, else $COGPLAN_SERVER; None: work here."""
    from cogplan.client import server_address

    return server_address(getattr(args, "server", None))


def client_for(args: argparse.Namespace):
    from cogplan.client import Client

    refuse_local_options(args)
    return Client(server_url(args), args.token, cafile=getattr(args, "cafile", None))


def refuse_local_options(args: argparse.Namespace) -> None:
    for name, flag in (("gui", "--gui"), ("record", "--record"), ("trace", "--trace"), ("pddl", "--pddl"),
                       ("view", "--view")):
        if getattr(args, name, None):
            raise UsageError(f"{flag} works here, not on a server: leave out --server (and COGPLAN_SERVER)")
    if getattr(args, "memory", None) or getattr(args, "no_memory", False):
        raise UsageError("a server keeps the household memory it was started with (cogplan serve --memory PATH "
                         "or --no-memory): leave out --memory and --no-memory with --server")


def session_settings(args: argparse.Namespace) -> dict:
    """What a request to the server asks for, from the command line; what is not given is the server's default."""
    scene, scene_toml = args.scene, None
    if scene.endswith(".toml") and Path(scene).is_file():
        scene, scene_toml = None, scene_file_content(Path(scene))  # the server opens no file a request names
    settings = {"scene": scene, "scene_toml": scene_toml, "planner": args.planner, "timeout": args.timeout, "nlu": args.nlu,
                "choose": "nearest" if getattr(args, "choose", "ask") == "nearest" else None,
                "sequential": True if getattr(args, "sequential", False) else None,
                "robots": getattr(args, "robots", None)}
    if hasattr(args, "backend"):
        settings.update(backend=args.backend, retries=args.retries, max_replans=args.max_replans, seed=args.seed,
                        fail=args.fail or None, inject=getattr(args, "inject", None) or None)
    return {key: value for key, value in settings.items() if value is not None}


def scene_file_content(path: Path) -> str:
    """A scene file's TOML to send to a server, naming its domain: a file in a domain's scenes/ folder
    names it by where it is, which the server cannot see."""
    import tomllib

    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read scene file {path}: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        names_domain = "domain" in tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return text  # the server says what is wrong with it, as it would with the file
    folder = path.resolve().parent
    if not names_domain and folder.name == "scenes" and (folder.parent / "domain.pddl").is_file():
        return f"domain = {json.dumps(folder.parent.name)}\n" + text
    return text


def plan_or_run_remotely(args: argparse.Namespace, out, verb: str) -> int:
    """plan or run on the server at --server: the same output and exit status as doing it here."""
    client = client_for(args)
    body = {"command": args.command, **session_settings(args)}
    if verb == "plan":
        payload, account = client.post("/api/plan", body), None
    else:
        answer = client.post("/api/run", {**body, "account": True})
        payload, account = answer["result"], answer["account"]
    error = payload.get("error")
    if args.json:
        print(json.dumps(payload), file=out)
    elif verb == "plan" and error is None:
        from cogplan.session.presentation import describe_plan

        print(describe_plan(payload, args.planner), file=out)
    elif account and (error is None or payload.get("plan") or payload.get("plans")):
        print(account, file=out)
    return report_error_json(error) if error else 0
