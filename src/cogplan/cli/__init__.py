"""The `cogplan` command line: one module per command, each with `add_parser(commands)` and `run(args, out)`.

This package only reads arguments, prints and decides exit statuses: the work is the session's
(`cogplan.session`) and the layers below it. It may import any part of cogplan; nothing imports it.
Each command module imports only argparse-level names at the top, so `cogplan --help` and usage
errors load nothing heavy; what a command needs is imported when it runs.
"""

from __future__ import annotations

import atexit
import functools
import gc
import importlib
import os
import sys
from typing import Sequence

from cogplan.errors import CogplanError, InternalError, UsageError

# The commands in the order `cogplan --help` lists them, each the module of that name here.
COMMANDS = ("plan", "run", "trace", "shell", "serve", "ros2", "perform", "tree", "solve", "scene", "parse", "eval_language",
            "bench", "alfred", "memory")


def build_parser():
    from cogplan.cli.options import Parser, note_option_homes

    parser = Parser(
        prog="cogplan",
        description="Tell a robot what to do in plain English: command → PDDL goals → validated plan → "
        "behaviour tree → execution.",
        epilog='Example: cogplan run "Pick up the red cup and place it on the table"',
    )
    commands = parser.add_subparsers(dest="verb", metavar="COMMAND", parser_class=Parser)
    for name in COMMANDS:
        module = importlib.import_module(f"cogplan.cli.{name}")
        module.add_parser(commands)
        commands.choices[name.replace("_", "-")].set_defaults(handler=module.run)
    note_option_homes(parser)
    return parser


@functools.cache
def _exit_without_collecting() -> None:
    """Freeze what is alive once every other exit handler has run (atexit runs the first registered last).

    Python's last collections at exit walk every object a command loaded (spaCy's, unified-planning's),
    a tenth of a one-shot command; the process is ending, so its memory goes with it unwalked.
    """
    atexit.register(gc.freeze)


def main(argv: Sequence[str] | None = None) -> int:
    """Run `cogplan ARGV…`; the exit status (0, or the status of the error's kind)."""
    from cogplan.cli.output import report_error, stdout_for_results

    _exit_without_collecting()
    argv = list(sys.argv[1:] if argv is None else argv)
    wants_json = "--json" in argv
    with stdout_for_results() as out:
        try:
            try:
                args = build_parser().parse_args(argv)
            except UsageError as error:
                if argv[:1] == ["run"]:  # keep what the user asked for, even when the line was wrong
                    from cogplan.records import record_run

                    record_run({"argv": argv, "command": next((a for a in argv[1:] if not a.startswith("-")), ""),
                                "success": False, "error": error.to_json()})
                raise
            if args.verb is None:
                build_parser().print_help(out)
                return 0
            args.argv = argv
            return args.handler(args, out)
        except CogplanError as error:
            return report_error(error, out, wants_json)
        except KeyboardInterrupt:
            print("cogplan: interrupted", file=sys.stderr)
            return 130
        except BrokenPipeError:  # the reader of standard output left; as a shell's SIGPIPE does
            return 141
        except Exception as exc:  # a bug in cogplan: say so in one line, keep the traceback for debugging
            if os.environ.get("COGPLAN_DEBUG"):
                raise
            error = InternalError(f"internal error: {type(exc).__name__}: {exc} (set COGPLAN_DEBUG=1 for the traceback)")
            return report_error(error, out, wants_json)


if __name__ == "__main__":
    raise SystemExit(main())
