"""The command line's options: argument types that refuse bad values as the line is read, the option groups
the commands share, and the `RunConfig` they describe."""

from __future__ import annotations

import argparse
import errno
import math
import tempfile
from pathlib import Path
from typing import Any, Callable

from cogplan.errors import UsageError
from cogplan.session.config import (
    CHOOSERS,
    DEFAULT_MAX_REPLANS,
    DEFAULT_PLANNER,
    DEFAULT_RETRIES,
    DEFAULT_SCENE,
    DEFAULT_TIMEOUT_S,
    RunConfig,
)


class Parser(argparse.ArgumentParser):
    """argparse that raises UsageError, so bad arguments get the same treatment as every error; an option
    given to a command that does not take it is told where it belongs (`homes`, filled by the root parser)."""

    homes: dict[str, list[str]] = {}

    def error(self, message: str) -> None:  # type: ignore[override]
        hint = ""
        if message.startswith("unrecognized arguments:"):
            belongs = [f"{option} is for {' and '.join(self.homes[option])}"
                       for option in message.split(":", 1)[1].split() if option in self.homes]
            hint = f"; {', '.join(belongs)}" if belongs else ""
        raise UsageError(f"{message}{hint} (see {self.prog} --help)")


def note_option_homes(root: argparse.ArgumentParser) -> None:
    """Record, for every option of every sub-command, the commands that take it (for Parser.error's hint)."""
    homes: dict[str, list[str]] = {}

    def walk(parser: argparse.ArgumentParser) -> None:
        for action in parser._actions:  # noqa: SLF001 - argparse keeps a parser's options here, and only here
            if isinstance(action, argparse._SubParsersAction):  # noqa: SLF001
                for child in dict.fromkeys(action.choices.values()):
                    walk(child)
            for option in action.option_strings:
                if option.startswith("--") and option != "--help":
                    homes.setdefault(option, []).append(parser.prog)
    walk(root)
    Parser.homes = homes


def number(kind: type, minimum: float, what: str) -> Callable[[str], Any]:
    """An argparse type that reads a number no smaller than `minimum`."""
    def read(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {what}") from None
        if not math.isfinite(value) or value < minimum:
            raise argparse.ArgumentTypeError(f"{text} is not {what}")
        return value
    return read


SECONDS = number(float, 0.001, "a positive number of seconds")
AT_LEAST_ONE = number(int, 1, "a whole number of at least 1")
NOT_NEGATIVE = number(int, 0, "a whole number of at least 0")


def output(kind: str, makes_folders: bool = False) -> Callable[[str], str]:
    """An argparse type for a file or folder cogplan will write: refused now if it cannot be, not after the work.

    The check writes for real (see try_writing); `makes_folders` when the writer also makes missing folders above it.
    """
    def check(text: str) -> str:
        if not text.strip():
            raise argparse.ArgumentTypeError("an empty path cannot be written")
        try:
            try_writing(Path(text), kind, makes_folders)
        except OSError as exc:
            where = f" ({exc.filename})" if exc.filename and str(exc.filename) != text else ""
            raise argparse.ArgumentTypeError(f"{text} cannot be written: {exc.strerror or exc}{where}") from None
        return text
    return check


def try_writing(path: Path, kind: str, makes_folders: bool) -> None:
    """Make `path` as the writer will (with the folders above it that it makes), then remove what was made;
    OSError if it cannot be. What was there is kept: an existing file is opened to append, not changed, and an
    existing folder gets a temporary file. A "file or folder" is a file when its name has a suffix (run.gif)."""
    made: list[Path] = []
    try:
        missing = [folder for folder in reversed(path.absolute().parents) if not folder.exists()]
        if missing and not makes_folders:
            raise FileNotFoundError(errno.ENOENT, "its folder does not exist", str(missing[0]))
        for folder in missing:
            folder.mkdir()
            made.append(folder)
        if path.is_dir():
            if kind == "file":
                raise IsADirectoryError(errno.EISDIR, "it is a folder, not a file")
            tempfile.TemporaryFile(dir=path).close()
        elif path.exists():
            if kind == "folder":
                raise NotADirectoryError(errno.ENOTDIR, "it is a file, not a folder")
            open(path, "ab").close()
        elif kind == "file" or (kind == "file or folder" and path.suffix):
            open(path, "xb").close()
            made.append(path)
        else:
            path.mkdir()
            made.append(path)
    finally:
        for done in reversed(made):
            done.rmdir() if done.is_dir() else done.unlink()


FILE_OUT = output("file")
FILE_OUT_MAKING_FOLDERS = output("file", makes_folders=True)
FOLDER_OUT = output("folder", makes_folders=True)
ANY_OUT = output("file or folder", makes_folders=True)


# --- option groups ---------------------------------------------------------------------------------


def scene_and_json(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scene", default=DEFAULT_SCENE, help=f"scene name or .toml file (default: {DEFAULT_SCENE})")
    json_output(p)


def json_output(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def planning(p: argparse.ArgumentParser, timeout: float = DEFAULT_TIMEOUT_S) -> None:
    p.add_argument("--planner", default=DEFAULT_PLANNER,
                   help="planning engine: auto (an optimal plan when an optimal search finishes within a few seconds, "
                        "else a satisficing one), or an engine such as pyperplan, fast-downward, fast-downward-opt "
                        f"(default: {DEFAULT_PLANNER})")
    p.add_argument("--timeout", type=SECONDS, default=timeout, metavar="SECONDS",
                   help=f"planning time limit per call (default: {timeout:g})")


def reading(p: argparse.ArgumentParser) -> None:
    from cogplan.language import READERS

    p.add_argument("--nlu", choices=READERS, default=None,
                   help="who reads the command: spacy (the rules), llm (a language model at OPENAI_BASE_URL, "
                   "checked, the rules when it fails) or auto (the model only for what the rules refuse) "
                   "(default: $COGPLAN_NLU, else spacy)")


def choosing(p: argparse.ArgumentParser, default: str = "ask") -> None:
    p.add_argument("--choose", default=default, choices=CHOOSERS,
                   help="an ambiguous reference: ask at a terminal, or take the candidate with the cheapest plan "
                   f"(default: {default})")


def remote(p: argparse.ArgumentParser) -> None:
    p.add_argument("--server", metavar="URL", default=None,
                   help="send the work to a running `cogplan serve` at URL, e.g. http://127.0.0.1:8765 "
                   "(default: $COGPLAN_SERVER; none: work here)")
    p.add_argument("--token", default=None, help="the server's token, if it has one (default: $COGPLAN_TOKEN, else "
                   "the file $COGPLAN_TOKEN_FILE names)")
    p.add_argument("--cafile", metavar="FILE", default=None,
                   help="https: trust the server's certificate if this certificate authority (PEM) signed it, or it "
                   "is this certificate (default: $COGPLAN_CAFILE, else the system's authorities)")


def remembering(p: argparse.ArgumentParser) -> None:
    """--memory and --no-memory: the household memory the command reads and writes."""
    group = p.add_mutually_exclusive_group()
    group.add_argument("--memory", metavar="PATH", default=None,
                       help="the household memory (habits, named places, preferences), an SQLite file shared by "
                       "every cogplan that names it (default: $COGPLAN_MEMORY, else memory.sqlite3 in "
                       "$XDG_STATE_HOME/cogplan)")
    group.add_argument("--no-memory", action="store_true",
                       help="a clean run: no household memory read or written (as $COGPLAN_MEMORY=off)")


def backend_choice(p: argparse.ArgumentParser, help: str) -> None:
    p.add_argument("--backend", default=None, choices=("pybullet", "symbolic"), help=help)


def executing(p: argparse.ArgumentParser, per: str) -> None:
    backend_choice(p, "where to act (default: the scene's or the domain's, pybullet for the household)")
    p.add_argument("--retries", type=AT_LEAST_ONE, default=DEFAULT_RETRIES,
                   help=f"attempts per step before recovery (default: {DEFAULT_RETRIES})")
    p.add_argument("--max-replans", type=NOT_NEGATIVE, default=DEFAULT_MAX_REPLANS,
                   help=f"replans allowed per {per} (default: {DEFAULT_MAX_REPLANS})")
    p.add_argument("--fail", action="append", default=[], metavar="ACTION[=N]",
                   help=f"symbolic backend: make ACTION fail N times in the {per} (default 1); repeatable")
    p.add_argument("--gui", action="store_true", help="pybullet: open the simulator window")
    p.add_argument("--seed", type=int, default=0, help="pybullet: random seed (default: 0)")
    p.add_argument("--quiet", action="store_true", help=f"print only the account at the end of the {per}")


def sequencing(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robots", type=AT_LEAST_ONE, default=None, metavar="N",
                   help="robots in the scene, sharing the work: robot1 is the scene's own, the others start where it "
                   "does or where the scene's [[robots]] tables say; their atoms name them, (holding robot2 apple) "
                   "(default: 1, or the scene's own count)")
    p.add_argument("--sequential", action="store_true",
                   help="one step at a time, even where the plan lets steps overlap (an appliance working while "
                   "the robot does something else); for comparison (default: overlap them)")


def injecting(p: argparse.ArgumentParser, what: str) -> None:
    from cogplan.backends.pybullet.fault_kinds import FAULT_KINDS, default_rates_text

    p.add_argument("--inject", action="append", default=[], metavar="FAULT=P",
                   help=f"pybullet: stage FAULT with probability P (default 1) in {what}; repeatable, a later one "
                   f"overriding; faults: {', '.join(FAULT_KINDS)}; 'all' arms every kind at its default rate "
                   f"({default_rates_text()}), 'all=P' every kind at P (e.g. --inject all --inject grasp-slip=0.5)")


def reader_of(args: argparse.Namespace) -> str:
    """The reader --nlu names, else COGPLAN_NLU's, else spacy."""
    from cogplan.language.readers.llm import reader_from_environment

    return getattr(args, "nlu", None) or reader_from_environment()


def config_from(args: argparse.Namespace, **fixed: Any) -> RunConfig:
    """The RunConfig the command line describes; `fixed` settles what this command decides itself."""
    given = {
        "scene": getattr(args, "scene", DEFAULT_SCENE), "backend": getattr(args, "backend", None),
        "planner": getattr(args, "planner", DEFAULT_PLANNER), "timeout": getattr(args, "timeout", DEFAULT_TIMEOUT_S),
        "retries": getattr(args, "retries", DEFAULT_RETRIES), "max_replans": getattr(args, "max_replans", DEFAULT_MAX_REPLANS),
        "seed": getattr(args, "seed", 0), "reader": reader_of(args), "chooser": getattr(args, "choose", "ask"),
        "failures": tuple(getattr(args, "fail", None) or ()), "faults": tuple(getattr(args, "inject", None) or ()),
        "gui": getattr(args, "gui", False), "recording": getattr(args, "record", None),
        "trace": getattr(args, "trace", None), "sequential": getattr(args, "sequential", False),
        "robots": getattr(args, "robots", None), "memory": memory_of(args),
    }
    return RunConfig(**{**given, **fixed})


def memory_of(args: argparse.Namespace) -> str | None:
    """The memory file a command with `remembering`'s options uses; none for a command without them."""
    if not hasattr(args, "no_memory"):
        return None
    from cogplan.memory.households import memory_path

    return memory_path(args.memory, args.no_memory)
