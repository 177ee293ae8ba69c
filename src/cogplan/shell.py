"""`cogplan shell`: a session that keeps the scene, the language model, the planner and the backend between commands.

A `Session` runs commands one after another on one backend (the PyBullet simulation too): each
is understood against the state the backend observes now, with the objects the command before
named for "it" and "that one", and leaves things as they were when it started. `interact` reads
commands from a terminal (line editing and history through `readline`) or one a line from a
pipe, prints each result (with `--json` the object `cogplan run --json` prints), records it as
`cogplan run` does, and answers the meta-commands in `META_COMMANDS`.
"""

from __future__ import annotations

import json
import os
import sys
import time
import uuid
from typing import Callable, Iterable, Iterator, TextIO

from cogplan.errors import CogplanError, Interrupted
from cogplan.pipeline import Chooser, CommandPlan, RunOutcome, execute_understanding, plan_command, understand
from cogplan.world import Scene, WorldState

META_COMMANDS = {
    ":state": "the facts that can change, as observed now",
    ":plan": "the last command's goals, plans and the steps carried out",
    ":tree": "the last command's behaviour tree, with the status of each node",
    ":reset": "start again from the scene: a new backend, nothing mentioned (the habits are kept)",
    ":habits": "the household's habits told so far (\"we keep the mugs in the cabinet\")",
    ":forget": "forget every habit, or those about a thing (:forget mugs)",
    ":help": "this list",
    ":quit": "end the session (also :exit, :q or Ctrl-D)",
}
_QUIT = (":quit", ":exit", ":q")
HISTORY_LENGTH = 1000
MENTIONS_KEPT = 20  # what earlier commands named, for pronouns: enough to reach back, not the whole session


class Session:
    """One backend and what was said, kept from one command to the next."""

    def __init__(
        self,
        scene: Scene,
        backend_name: str,
        planner: str = "auto",
        timeout: float = 60.0,
        retries: int = 3,
        max_replans: int = 3,
        backend_options: dict | None = None,
        choose: Chooser | None = None,
        nlu: str = "spacy",
    ) -> None:
        self.scene = scene
        self.nlu = nlu
        self.backend_name = backend_name
        self.planner, self.timeout, self.retries, self.max_replans = planner, timeout, retries, max_replans
        self.backend_options = dict(backend_options or {})
        self.choose = choose
        self.mentions: tuple = ()
        self.habits: tuple = ()  # cogplan.language.habits.Habit: where this household keeps things, as told
        self.last: RunOutcome | None = None
        self.last_tree = ""
        self.backend = self._new_backend()

    def _new_backend(self):
        from cogplan.backends import create_backend

        return create_backend(self.backend_name, self.scene, **self.backend_options)

    @property
    def state(self) -> WorldState:
        return self.backend.perceive_state()

    def warm_up(self) -> None:
        """Load the language model and the planning layer now rather than on the first command."""
        from cogplan.language import language_model
        from cogplan.planning import warm_up

        language_model()
        warm_up(self.scene)

    def run(self, command: str, on_event: Callable | None = None) -> RunOutcome:
        """Understand `command` against the observed state, then plan and execute it on the session's backend.

        Errors of understanding are raised; errors of planning and execution are in the report.
        Ctrl-C stops the command (its tree is stopped) and gives the report up to the stop, with an
        Interrupted error; before the command is understood, it raises Interrupted.
        """
        from cogplan.pipeline import _backend_figures
        from cogplan.trees import ExecutionInterrupted

        started = time.monotonic()
        found = self.state
        before = _backend_figures(self.backend)

        def watch(event) -> None:
            if event.tree_text:
                self.last_tree = event.tree_text
            if on_event is not None:
                on_event(event)

        try:
            understanding = understand(command, self.scene, found, choose=self.choose, mentions=self.mentions,
                                       nlu=self.nlu, habits=self.habits)
            self.mentions = (understanding.mentions or self.mentions)[-MENTIONS_KEPT:]
            self.habits = understanding.habits
            report = execute_understanding(understanding, self.scene, self.backend, self.planner, self.timeout,
                                           self.retries, self.max_replans, found, watch)
        except ExecutionInterrupted as stop:  # the report up to the stop: the steps done and the one stopped
            report = stop.report
            report.error = Interrupted(f"stopped {command!r}: {report.error.message}")
        except KeyboardInterrupt:  # while the command was being understood: nothing ran
            raise Interrupted(f"stopped {command!r} before it ran: nothing was done") from None
        after = _backend_figures(self.backend)
        extras = {key: round(after[key] - before.get(key, 0.0), 3) for key in after}
        self.last = RunOutcome(understanding, report, self.backend_name, time.monotonic() - started, extras)
        return self.last

    def plan(self, command: str) -> CommandPlan:
        """Understand and plan `command` from the observed state, without running it (for benchmarks)."""
        return plan_command(command, self.scene, self.planner, self.timeout, choose=self.choose,
                            state=self.state, mentions=self.mentions, nlu=self.nlu, habits=self.habits)

    def forget(self, what: str = "") -> tuple:
        """Drop the habits about `what` (all of them when empty); the habits forgotten."""
        from cogplan.language.habits import forget

        kept = forget(self.habits, what)
        dropped, self.habits = tuple(h for h in self.habits if h not in kept), kept
        return dropped

    def reset(self) -> None:
        """Back to the scene's start: a new backend, nothing mentioned, no last command (habits stay)."""
        self.backend.close()
        self.backend = self._new_backend()
        self.mentions, self.last, self.last_tree = (), None, ""

    def close(self) -> None:
        self.backend.close()


# --- the interactive loop -------------------------------------------------------------------


def interact(
    session: Session,
    out: TextIO,
    json_mode: bool = False,
    on_event: Callable | None = None,
    describe: Callable[[RunOutcome], str] | None = None,
    record: Callable[[dict], str | None] | None = None,
    lines: Iterable[str] | None = None,
) -> int:
    """Read and run commands until the input ends or :quit; the exit status is 0.

    `lines` defaults to a terminal prompt when standard input is one, else to its lines.
    """
    session_id = uuid.uuid4().hex[:12]
    terminal, source = _command_lines(lines)
    if terminal and not json_mode:
        print(f"cogplan shell: scene {session.scene.name}, {session.backend_name} backend; :help for help", file=out)
    for line in source:
        if line.startswith(":"):
            _meta(session, line, out, json_mode)
            continue
        payload, outcome = command_payload(session, line, on_event)
        payload["session"] = session_id
        if record is not None:
            payload["record"] = record(payload)
        error = payload["error"]
        if json_mode:
            print(json.dumps(payload), file=out, flush=True)
        elif outcome is not None and describe is not None:
            print(describe(outcome), file=out, flush=True)
        if error is not None and not json_mode:
            print(f"cogplan: {error['message']}", file=sys.stderr)
            if error.get("candidates"):
                print("  candidates: " + ", ".join(error["candidates"]), file=sys.stderr)
        if payload.get("reader_note") and not json_mode:
            print(f"cogplan: note: {payload['reader_note']}", file=sys.stderr)
    return 0


def command_payload(session: Session, line: str, on_event: Callable | None) -> tuple[dict, RunOutcome | None]:
    """One command line's result as `cogplan run --json` gives it, and its outcome unless it was not understood."""
    from cogplan.pipeline import run_payload, unfinished_payload

    try:
        outcome = session.run(line, on_event)
    except CogplanError as error:
        notes = {"reader": "spacy", "reader_note": error.reader_note} if error.reader_note else {}
        return unfinished_payload(line, error, final_state=session.state.sorted_strings(),
                                  backend=session.backend_name, **notes), None
    payload = run_payload(outcome)
    payload["error"] = outcome.report.error.to_json() if outcome.report.error is not None else None
    return payload, outcome


def _meta(session: Session, line: str, out: TextIO, json_mode: bool) -> None:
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
            result = {"command": last.understanding.command, "goals": last.understanding.goals.as_strings(),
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


def _command_lines(lines: Iterable[str] | None) -> tuple[bool, Iterator[str]]:
    """Whether the lines come from a terminal prompt, and the lines to act on: `lines`, else the prompt
    or standard input; stripped, without blank lines and comments, ending at :quit."""
    terminal = lines is None and sys.stdin.isatty()
    source = _prompted_lines() if terminal else (lines if lines is not None else sys.stdin)

    def wanted() -> Iterator[str]:
        for raw in source:
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            if line in _QUIT:
                return
            yield line

    return terminal, wanted()


def _help_text() -> str:
    return "Say what the robot should do, or:\n" + "\n".join(f"  {k:8} {v}" for k, v in META_COMMANDS.items())


def _unknown_meta(word: str) -> dict:
    known = ", ".join([*META_COMMANDS, *_QUIT[1:]])
    return {"success": False, "error": {"kind": "usage", "message": f"unknown meta-command {word}; known: {known}",
                                        "candidates": list(META_COMMANDS)}}


def _prompted_lines(prompt: str = "cogplan> ") -> Iterator[str]:
    """Lines typed at the terminal, with readline's editing and a history kept across sessions."""
    history = _start_history()
    try:
        while True:
            try:
                yield _read_line(prompt)
            except KeyboardInterrupt:  # at the prompt, Ctrl-C drops the line, as in Python's own shell
                print(file=sys.stderr)
            except EOFError:
                print(file=sys.stderr)
                return
    finally:
        _save_history(history)


def _read_line(prompt: str) -> str:
    """input() with readline: it edits only when sys.stdout is the process's fd 1, which the CLI has moved."""
    results, sys.stdout = sys.stdout, sys.__stdout__ or sys.stdout
    try:
        return input(prompt)
    finally:
        sys.stdout = results


def _start_history():
    try:
        import readline
    except ImportError:  # no line editing on this platform: plain input() still works
        return None
    from cogplan.records import state_directory

    path = state_directory() / "history"
    try:
        # Only a file that is there: after a failed read, GNU readline left Ctrl-C waiting for the next key.
        if path.is_file():
            readline.read_history_file(path)
    except OSError:
        pass
    readline.set_history_length(HISTORY_LENGTH)
    return path


def _save_history(path) -> None:
    if path is None:
        return
    import readline

    try:
        os.makedirs(path.parent, exist_ok=True)
        readline.write_history_file(path)
    except OSError:
        pass


# --- a session on a server (`cogplan shell --server URL`) ----------------------------------------


def interact_remote(client, settings: dict, out: TextIO, json_mode: bool = False,
                    lines: Iterable[str] | None = None) -> int:
    """`interact` with the session kept by a `cogplan serve`: the same commands, meta-commands and output;
    the session is closed at the end. `client` is a cogplan.client.Client."""
    session = client.post("/api/sessions", settings)
    path = f"/api/sessions/{session['id']}"
    terminal, source = _command_lines(lines)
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
    if json_mode:
        print(json.dumps({"meta": word, **result}), file=out, flush=True)
    elif text is not None:
        print(text, file=out, flush=True)
