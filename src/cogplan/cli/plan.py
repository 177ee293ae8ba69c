"""`cogplan plan "…"`: the goals, the validated plan and its tree, without acting."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from cogplan.cli import options
from cogplan.cli.output import interactive_chooser, progress, report_error, tell_reader
from cogplan.errors import CogplanError, UsageError


def add_parser(commands) -> None:
    p = commands.add_parser("plan", help="show the parsed goal, the plan and the tree for a command")
    p.add_argument("command", help="the command, in quotes")
    options.scene_and_json(p)
    options.planning(p)
    options.sequencing(p)
    options.remote(p)
    p.add_argument("--pddl", type=options.FOLDER_OUT, metavar="DIR",
                   help="also write domain.pddl and problem.pddl of the first stage to DIR")
    options.choosing(p)
    options.reading(p)
    options.remembering(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.cli.remote import plan_or_run_remotely, server_url

    if server_url(args):  # before loading the pipeline: a served command does not pay for it
        return plan_or_run_remotely(args, out, "plan")
    from cogplan.planning import build_problem, write_pddl
    from cogplan.session import Session
    from cogplan.session.presentation import describe_plan, plan_payload, unfinished_payload

    session = Session(options.config_from(args), choose=interactive_chooser(args), front_end="plan",
                      acts=False)
    try:
        progress(args, f"planning with {args.planner} (limit {args.timeout:g} s)...")
        result = session.plan(args.command)
    except CogplanError as error:
        return report_error(error, out, args.json, unfinished_payload(args.command, order=[]))
    tell_reader(result.understanding)
    payload = plan_payload(result)
    if args.pddl:
        first_goals = result.understanding.goals.cumulative()[0] if result.understanding.goals.stages else ()
        try:
            written = write_pddl(build_problem(session.scene, session.scene.initial_state, first_goals), Path(args.pddl))
        except OSError as exc:  # checked before planning (options.FOLDER_OUT); this is the folder changing since
            raise UsageError(f"cannot write the PDDL to {args.pddl}: {exc.strerror or exc}") from None
        payload["pddl"] = [str(p) for p in written]
    print(json.dumps(payload) if args.json else describe_plan(payload, args.planner), file=out)
    return 0
