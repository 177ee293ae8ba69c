"""`cogplan tree "…"`: the behaviour tree a command compiles into, as text, a picture or BehaviorTree.CPP XML."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cogplan.cli import options
from cogplan.cli.output import interactive_chooser, tell_reader
from cogplan.errors import UsageError


def add_parser(commands) -> None:
    p = commands.add_parser("tree", help="render the behaviour tree of a command")
    p.add_argument("command", help="the command, in quotes")
    options.scene_and_json(p)
    options.planning(p)
    p.add_argument("--format", default="unicode", choices=("ascii", "unicode", "dot", "svg", "png", "btcpp"),
                   help="btcpp: BehaviorTree.CPP v4 XML, for Groot2 and robot stacks (default: unicode)")
    p.add_argument("-o", "--output", type=options.FILE_OUT, metavar="FILE", help="write to FILE instead of standard output")
    options.reading(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.session import Session
    from cogplan.trees import render_tree

    result = Session(options.config_from(args), choose=interactive_chooser(args), front_end="tree").plan(args.command)
    tell_reader(result.understanding)
    rendered = render_tree(result.tree(), args.format)
    if args.output:
        path = Path(args.output)
        data = rendered if isinstance(rendered, bytes) else rendered.rstrip("\n") + "\n"
        try:
            path.write_bytes(data) if isinstance(data, bytes) else path.write_text(data)
        except OSError as exc:
            raise UsageError(f"cannot write {path}: {exc}") from exc
        print(f"wrote {path}", file=sys.stderr)
    elif isinstance(rendered, bytes):
        raise UsageError(f"--format {args.format} is a picture: name a file with -o FILE.{args.format}")
    else:
        print(rendered, file=out)
    return 0
