"""`cogplan parse "…"`: how a command is understood, reader by reader and pass by pass: tokens, verb frames, grounding, goals."""

from __future__ import annotations

import argparse
import json

from cogplan.cli import options
from cogplan.cli.output import interactive_chooser, report_error, tell_reader
from cogplan.errors import CogplanError


def add_parser(commands) -> None:
    p = commands.add_parser("parse", help="explain how a command is understood: readers, tokens, verb frames, grounding, goals")
    p.add_argument("command", help="the command, in quotes")
    options.scene_and_json(p)
    options.reading(p)
    options.remembering(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.session.household import known_to
    from cogplan.session.understanding import understand
    from cogplan.world import load_scene

    scene = load_scene(args.scene)
    try:
        understanding = understand(args.command, scene, choose=interactive_chooser(args), nlu=options.reader_of(args),
                                   **known_to(options.memory_of(args), scene))
    except CogplanError as error:  # the readers and passes up to the one that refused: where the reading went wrong
        if error.reading is None:
            raise
        if args.json:
            return report_error(error, out, True, {"text": args.command, **error.reading.trace_json()})
        print(f"command: {args.command}\n{error.reading.describe_trace()}", file=out)
        raise
    tell_reader(understanding)
    reading = understanding.reading
    if args.json:
        payload = reading.to_json()  # the parse, what each reader did, what each pass gave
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
    print(reading.describe(), file=out)
    print("Goal stages:", file=out)
    for number, stage in enumerate(understanding.goals.as_strings(), start=1):
        print(f"  {number}. {' '.join(stage)}", file=out)
    return 0
