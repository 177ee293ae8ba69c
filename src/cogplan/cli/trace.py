"""`cogplan trace FILE`: a run's trace as a timeline, or plotted."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cogplan.cli import options
from cogplan.errors import UsageError


def add_parser(commands) -> None:
    p = commands.add_parser("trace", help="show a run's trace as a timeline, or plot it")
    p.add_argument("file", metavar="FILE.jsonl", help="a trace written by cogplan run")
    p.add_argument("--plot", type=options.FILE_OUT, metavar="FILE.png",
                   help="draw the steps against simulated time, faults and replans marked")
    p.add_argument("--json", action="store_true", help="print the events as one JSON list")


def run(args: argparse.Namespace, out) -> int:
    from cogplan.trace import describe_trace, plot_trace, read_trace

    path = Path(args.file)
    if not path.is_file():
        raise UsageError(f"trace file {path} does not exist")
    events = read_trace(path)
    if not events:
        raise UsageError(f"{path} holds no trace events (is it a trace written by cogplan run?)")
    if args.plot:
        try:
            plot_trace(events, args.plot)
        except OSError as exc:
            raise UsageError(f"cannot write {args.plot}: {exc.strerror or exc}") from None
        print(f"wrote {args.plot}", file=sys.stderr)
    if args.json:
        print(json.dumps(events), file=out)
    elif not args.plot:
        print(describe_trace(events), file=out)
    return 0
