"""`cogplan eval-language FILE…`: the language layer measured on corpora of commands with the goals each should give."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from cogplan.cli import options
from cogplan.errors import UsageError


def add_parser(commands) -> None:
    p = commands.add_parser("eval-language", help="measure language understanding on a corpus of commands")
    p.add_argument("files", nargs="+", metavar="FILE", help="corpus files (JSON lines)")
    options.scene_and_json(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.corpus import evaluate_corpus
    from cogplan.world import load_scene

    scene = load_scene(args.scene)
    reports = []
    for name in args.files:
        path = Path(name)
        if not path.is_file():
            raise UsageError(f"corpus file {path} does not exist")
        try:
            report = evaluate_corpus(path, scene)
        except UnicodeDecodeError as exc:
            raise UsageError(f"corpus file {path} is not UTF-8 text ({exc.reason} at byte {exc.start})") from exc
        if not report.results:
            raise UsageError(f"corpus file {path} holds no commands (one JSON object a line: command, goals or error)")
        reports.append(report)
    if args.json:
        print(json.dumps([report.to_json() for report in reports]), file=out)
    else:
        for report in reports:
            print(report.describe(), file=out)
    return 0
