"""`cogplan shell`: commands one after another in one session, the world, the backend and what was said carried over.

Each line is run by the session (`cogplan.session.Session`), printed (with `--json` the object
`cogplan run --json` prints) and recorded as `cogplan run` records; lines starting with ":" are
the meta-commands of `META_COMMANDS`. With `--server URL` the session is one the server keeps.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Callable, Iterable, TextIO

from cogplan.cli import options
from cogplan.cli.output import event_printer, interactive_chooser, progress
from cogplan.cli.prompt import QUIT, command_lines

META_COMMANDS = {
    ":state": "the facts that can change, as observed now",
    ":plan": "the last command's goals, plans and the steps carried out",
    ":tree": "the last command's behaviour tree, with the status of each node",
    ":reset": "start again from the scene: a new backend, nothing mentioned (the habits are kept)",
    ":habits": "the household's habits (\"we keep the mugs in the cabinet\"), kept in its memory unless --no-memory",
    ":forget": "forget everything the household told, or what it told about a thing (:forget red cup)",
    ":help": "this list",
    ":quit": "end the session (also :exit, :q or Ctrl-D)",
}


def add_parser(commands) -> None:
    p = commands.add_parser("shell", help="an interactive session: the world, the backend and what was said carry over")
    options.scene_and_json(p)
    options.planning(p)
    options.sequencing(p)
    options.executing(p, "command")
    options.reading(p)
    options.remote(p)
    options.remembering(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.cli.remote import client_for, server_url, session_settings

    if server_url(args):
        return interact_remote(client_for(args), session_settings(args), out, args.json)
    from cogplan.session import Session

    session = Session(options.config_from(args, durable_trace=False), choose=interactive_chooser(args),
                      front_end="shell")
    try:
        progress(args, f"starting the {session.backend_name} backend and loading the language model...")
        session.warm_up()
        return interact(session, out, args.json, None if (args.json or args.quiet) else event_printer(out))
    finally:
        session.close()


def interact(session, out: TextIO, json_mode: bool = False, on_event: Callable | None = None,
             lines: Iterable[str] | None = None) -> int:
    """Read and run commands until the input ends or :quit; the exit status is 0.

    `lines` defaults to a terminal prompt when standard input is one, else to its lines."""
    from cogplan.session import RunInterrupted

    terminal, source = command_lines(lines)
    if terminal and not json_mode:
        print(f"cogplan shell: scene {session.scene.name}, {session.backend_name} backend; :help for help", file=out)
    for line in source:
        if line.startswith(":"):
            _meta(session, line, out, json_mode)
            continue
        try:
            result = session.run(line, on_event)
        except RunInterrupted as stop:  # Ctrl-C stops the command, not the session
            result = stop.result
        payload = result.to_json()
        if json_mode:
            print(json.dumps(payload), file=out, flush=True)
        elif result.understood:
            print(result.account(), file=out, flush=True)
        error = payload["error"]
        if error is not None and not json_mode:
            print(f"cogplan: {error['message']}", file=sys.stderr)
            if error.get("candidates"):
                print("  candidates: " + ", ".join(error["candidates"]), file=sys.stderr)
        if payload.get("reader_note") and not json_mode:
            print(f"cogplan: note: {payload['reader_note']}", file=sys.stderr)
    return 0


def _meta(session, line: str, out: TextIO, json_mode: bool) -> None:
    word = line.split()[0]
    last = session.last
    if word == ":help":
        result, text = {"commands": META_COMMANDS}, _help_text()
    elif word == ":state":
        static = set(session.scene.domain.static)
        facts = [str(a) for a in sorted(session.state, key=str) if a.predicate not in static]
        result, text = {"state": facts}, "\n".join(facts) + "\n(static facts left out)"
    elif word == ":plan":
        if last is None or last.understanding is None:
            result, text = {"plans": []}, "no command has run yet"
        else:
            report = last.report
            result = {"command": last.command, "goals": last.understanding.goals.as_strings(),
                      "plans": report.plans, "executed": report.executed}
            text = "\n".join([f"Command: {result['command']}",
                              *(f"  stage {n}: {' '.join(g)}" for n, g in enumerate(result["goals"], 1)),
                              *(f"  plan: {' '.join(p) or '(nothing to do)'}" for p in report.plans),
                              f"  carried out: {', '.join(report.executed) or 'nothing'}"])
    elif word == ":tree":
        result = {"tree": session.last_tree}
        text = session.last_tree or "no tree yet: no command has been planned"
    elif word == ":reset":
        session.reset()
        result, text = {"reset": True}, f"back to the start of scene {session.scene.name}"
    elif word in (":habits", ":forget"):
        if word == ":forget":
            session.forget(line[len(word):].strip())
        result, text = habits_result(word, [habit.to_json() for habit in session.habits])
    else:
        result, text = _unknown_meta(word), None
        if not json_mode:
            print(f"cogplan: {result['error']['message']}", file=sys.stderr)
    _print_meta(word, result, text, out, json_mode)


def _print_meta(word: str, result: dict, text: str | None, out: TextIO, json_mode: bool) -> None:
    if json_mode:
        print(json.dumps({"meta": word, **result}), file=out, flush=True)
    elif text is not None:
        print(text, file=out, flush=True)


def habits_result(word: str, habits: list[dict]) -> tuple[dict, str]:
    """`:habits` and `:forget`: the habits in force as JSON and as words."""
    text = "\n".join(habit["text"] for habit in habits)
    if word == ":forget":
        return {"habits": habits}, "forgotten; " + (text or "no habits known now")
    return {"habits": habits}, text or "no habits known (tell one: 'we keep the mugs in the cabinet')"


def _help_text() -> str:
    return "Say what the robot should do, or:\n" + "\n".join(f"  {k:8} {v}" for k, v in META_COMMANDS.items())


def _unknown_meta(word: str) -> dict:
    known = ", ".join([*META_COMMANDS, *QUIT[1:]])
    return {"success": False, "error": {"kind": "usage", "message": f"unknown meta-command {word}; known: {known}",
                                        "candidates": list(META_COMMANDS)}}


# --- a session on a server (`cogplan shell --server URL`) ----------------------------------------


def interact_remote(client, settings: dict, out: TextIO, json_mode: bool = False,
                    lines: Iterable[str] | None = None) -> int:
    """`interact` with the session kept by a `cogplan serve`: the same commands, meta-commands and output;
    the session is closed at the end. `client` is a cogplan.client.Client."""
    session = client.post("/api/sessions", settings)
    path = f"/api/sessions/{session['id']}"
    terminal, source = command_lines(lines)
    if terminal and not json_mode:
        print(f"cogplan shell: scene {session['scene']}, {session['backend']} backend, on {client.url} "
              f"(watch it at {client.url}/?session={session['id']}); :help for help", file=out)
    try:
        for line in source:
            if line.startswith(":"):
                _remote_meta(client, path, line, out, json_mode)
                continue
            answer = client.post(f"{path}/commands", {"command": line})
            if json_mode:
                print(json.dumps(answer), file=out, flush=True)
            else:
                last = client.get(f"{path}/last")
                print(last["account"] or "", file=out, flush=True)
                if answer.get("error"):
                    print(f"cogplan: {answer['error']['message']}", file=sys.stderr)
    finally:
        client.delete(path)
    return 0


def _remote_meta(client, path: str, line: str, out: TextIO, json_mode: bool) -> None:
    word = line.split()[0]
    if word == ":state":
        result = client.get(f"{path}/state")
        text = "\n".join(result["state"]) + "\n(static facts left out)"
    elif word == ":plan":
        last = client.get(f"{path}/last")
        result = {"command": last["command"], "plans": (last["plan"] or {}).get("plans", []),
                  "executed": (last["result"] or {}).get("plan", [])}
        text = (f"Command: {result['command']}\n" + "\n".join(f"  plan: {' '.join(p)}" for p in result["plans"])
                + f"\n  carried out: {', '.join(result['executed']) or 'nothing'}") if last["command"] else \
            "no command has run yet"
    elif word == ":tree":
        result = {"tree": client.get(f"{path}/tree")["text"]}
        text = result["tree"] or "no tree yet: no command has been planned"
    elif word == ":reset":
        client.post(f"{path}/reset", {})
        result, text = {"reset": True}, "back to the start of the scene"
    elif word == ":habits":
        result, text = habits_result(word, client.get(f"{path}/habits")["habits"])
    elif word == ":forget":
        result, text = habits_result(word, client.post(f"{path}/forget", {"what": line[len(word):].strip()})["habits"])
    elif word == ":help":
        result, text = {"commands": META_COMMANDS}, _help_text()
    else:
        result, text = _unknown_meta(word), None
        print(f"cogplan: {result['error']['message']}", file=sys.stderr)
    _print_meta(word, result, text, out, json_mode)
