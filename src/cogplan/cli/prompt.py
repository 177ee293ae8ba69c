"""The shell's lines: typed at a terminal prompt with readline's editing and a history kept across sessions,
or read from a pipe; stripped, without blank lines and comments, ending at :quit."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Iterable, Iterator

QUIT = (":quit", ":exit", ":q")
HISTORY_LENGTH = 1000
PROMPT = "cogplan> "


def command_lines(lines: Iterable[str] | None) -> tuple[bool, Iterator[str]]:
    """Whether the lines come from a terminal prompt, and the lines to act on: `lines`, else the prompt
    or standard input."""
    terminal = lines is None and sys.stdin.isatty()
    source = prompted_lines() if terminal else (lines if lines is not None else sys.stdin)

    def wanted() -> Iterator[str]:
        for raw in source:
            line = raw.strip()
            if not line and terminal:
                yield line  # typed at the prompt, an empty command is told it is one (`unparseable`)
                continue
            if not line or line.startswith("#"):  # in a script, blank lines and comments only separate commands
                continue
            if line in QUIT:
                return
            yield line

    return terminal, wanted()


def prompted_lines(prompt: str = PROMPT) -> Iterator[str]:
    """Lines typed at the terminal, with readline's editing and a history kept across sessions."""
    history = start_history()
    try:
        while True:
            try:
                yield read_line(prompt)
            except KeyboardInterrupt:  # at the prompt, Ctrl-C drops the line, as in Python's own shell
                print(file=sys.stderr)
            except EOFError:
                print(file=sys.stderr)
                return
    finally:
        save_history(history)


def read_line(prompt: str) -> str:
    """input() with readline: it edits only when sys.stdout is the process's fd 1, which the CLI has moved."""
    results, sys.stdout = sys.stdout, sys.__stdout__ or sys.stdout
    try:
        return input(prompt)
    finally:
        sys.stdout = results


def start_history() -> Path | None:
    """The history file, read into readline; None where there is no readline."""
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


def save_history(path: Path | None) -> None:
    if path is None:
        return
    import readline

    try:
        os.makedirs(path.parent, exist_ok=True)
        readline.write_history_file(path)
    except OSError:
        pass
