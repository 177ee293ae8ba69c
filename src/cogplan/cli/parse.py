"""`cogplan parse "…"`: how a command is understood, pass by pass: tokens, verb frames, grounding, goals."""

from __future__ import annotations

import argparse
import json

from cogplan.cli import options
from cogplan.cli.output import interactive_chooser, report_error, tell_reader
from cogplan.errors import CogplanError


def add_parser(commands) -> None:
    p = commands.add_parser("parse", help="explain how a command is understood: tokens, verb frames, grounding, goals")
    p.add_argument("command", help="the command, in quotes")
    options.scene_and_json(p)
    options.reading(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.session.understanding import understand
    from cogplan.world import load_scene

    scene = load_scene(args.scene)
    try:
        understanding = understand(args.command, scene, choose=interactive_chooser(args), nlu=options.reader_of(args))
    except CogplanError as error:  # show the passes up to the one that refused, so one sees where the reading went wrong
        if not error.passes:
            raise
        if args.json:
            return report_error(error, out, True, {"text": args.command, "passes": [p.to_json() for p in error.passes]})
        from cogplan.language.trace import describe_passes

        print(f"command: {args.command}\n{describe_passes(error.passes)}", file=out)
        raise
    tell_reader(understanding)
    parsed = understanding.parsed
    if args.json:
        payload = parsed.to_json() if parsed is not None else {"text": args.command, "stages": [], "explanation": None}
        payload["goals"] = understanding.goals.as_strings()
        if understanding.answer is not None:
            payload["answer"] = understanding.answer.to_json()
        payload.update(understanding.reader_fields())
        print(json.dumps(payload), file=out)
        return 0
    if understanding.answer is not None:
        print(f"question: {args.command}\nanswer: {understanding.answer.text}\n"
              f"from: {' '.join(understanding.answer.facts) or 'nothing known'}", file=out)
        return 0
    if parsed is None and understanding.reader == "spacy":
        print(f"command: {args.command}\nread as a put-down shorthand: what is held goes where the robot is", file=out)
    else:
        print(parsed.describe() if parsed is not None else f"command: {args.command}\nread by the language model",
              file=out)
    print("Goal stages:", file=out)
    for number, stage in enumerate(understanding.goals.as_strings(), start=1):
        print(f"  {number}. {' '.join(stage)}", file=out)
    return 0
