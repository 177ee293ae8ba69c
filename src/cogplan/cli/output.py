"""What the command line prints besides results: errors with their exit statuses, progress, questions to the
person at the terminal, and a run's events as they happen."""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from typing import Any, Callable, Iterator, Sequence

from cogplan.errors import EXIT_STATUS, CogplanError, exit_status_for
from cogplan.events import Event, EventKind

NAMED_CANDIDATES = ("ambiguous_reference", "unknown_object")  # kinds whose candidates a person is shown


def report_error(error: CogplanError, out, wants_json: bool, extra: dict | None = None) -> int:
    """Say what went wrong on stderr (and as JSON on `out`, with `extra`); the exit status of its kind."""
    print(f"cogplan: {error.message}", file=sys.stderr)
    if error.candidates and error.kind in NAMED_CANDIDATES:
        print("  candidates: " + ", ".join(error.candidates), file=sys.stderr)
    if error.reader_note:
        print(f"cogplan: note: {error.reader_note}", file=sys.stderr)
    if wants_json:
        payload = dict(extra or {})
        if error.reader_note:
            payload.update(reader="spacy", reader_note=error.reader_note)
        payload.setdefault("success", False)
        payload["error"] = error.to_json()
        print(json.dumps(payload), file=out)
    return exit_status_for(error)


def report_error_json(error: dict) -> int:
    """An error a server gave (its JSON): said on stderr; the exit status of its kind."""
    print(f"cogplan: {error['message']}", file=sys.stderr)
    if error.get("candidates") and error["kind"] in NAMED_CANDIDATES:
        print("  candidates: " + ", ".join(error["candidates"]), file=sys.stderr)
    return EXIT_STATUS.get(error["kind"], 1)


def progress(args: argparse.Namespace, message: str) -> None:
    """A line of progress on stderr, for a person at a terminal (never in --json mode)."""
    if not getattr(args, "json", False) and sys.stderr.isatty():
        print(f"cogplan: {message}", file=sys.stderr)


def progress_bar(width: int = 30) -> Callable[[Any, int, int], None]:
    """A bar on stderr, redrawn as each of `total` results comes (`show(result, done, total)`)."""
    started = time.monotonic()

    def show(result: Any, done: int, total: int) -> None:
        filled = width * done // max(total, 1)
        elapsed = time.monotonic() - started
        print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {elapsed:5.0f} s", end="", file=sys.stderr,
              flush=True)

    return show


def interactive_chooser(args: argparse.Namespace) -> Callable | None:
    """Who answers "which one?": the person at the terminal (not in --json mode), else nobody (a question back)."""
    if getattr(args, "json", False) or not sys.stdin.isatty() or getattr(args, "choose", "ask") != "ask":
        return None

    def choose(question: str, candidates: Sequence[str], descriptions: Sequence[str]) -> str:
        print(question, file=sys.stderr)
        for number, text in enumerate(descriptions, start=1):
            print(f"  {number}) {text}", file=sys.stderr)
        while True:
            answer = input(f"choose 1-{len(candidates)}: ").strip()
            if answer.isdigit() and 1 <= int(answer) <= len(candidates):
                return candidates[int(answer) - 1]
            if answer in candidates:
                return answer
            print(f"  please answer with a number from 1 to {len(candidates)}", file=sys.stderr)

    return choose


def tell_reader(understanding) -> None:
    """On stderr, for a person: that the model read the command, or why its goals were not used."""
    if understanding is None:
        return
    if understanding.reader == "llm":
        print("cogplan: the goals are the language model's, checked against the domain and the room", file=sys.stderr)
    if understanding.reader_note:
        print(f"cogplan: note: {understanding.reader_note}", file=sys.stderr)


def event_printer(out) -> Callable[[Event], None]:
    """What `cogplan run` and the shell print as a run goes: each plan, what the action is doing, each step
    ended with the tree, each replan."""
    def show(event: Event) -> None:
        if event.kind is EventKind.PLAN:
            print(f"\n== stage {event.stage + 1}: {event.message}", file=out)
        elif event.kind is EventKind.FEEDBACK:
            print(f"   … {event.message}", file=out)
        elif event.kind is EventKind.STEP:
            print(f"\n-- {event.message}", file=out)
            print(event.tree_text, file=out)
        elif event.kind is EventKind.REPLAN:
            print(f"\n!! {event.message}", file=out)
    return show


@contextlib.contextmanager
def stdout_for_results() -> Iterator[Any]:
    """Results go to the real stdout; anything native code prints to fd 1 goes to stderr instead."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no usable fd 1 (embedded use): print as usual
        yield sys.stdout
        return
    out = os.fdopen(saved, "w", buffering=1)
    os.dup2(2, 1)
    python_stdout, sys.stdout = sys.stdout, out
    try:
        yield out
    finally:
        try:
            out.flush()
        except BrokenPipeError:  # the reader left (`cogplan scene | head`): nothing more to say
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, out.fileno())
            os.close(devnull)
        sys.stdout = python_stdout
        os.dup2(out.fileno(), 1)
        out.close()
