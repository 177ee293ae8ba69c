"""`cogplan solve DOMAIN PROBLEM`: any PDDL problem planned and the plan validated."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from cogplan.cli import options
from cogplan.cli.output import progress, report_error
from cogplan.errors import CogplanError


def add_parser(commands) -> None:
    p = commands.add_parser("solve", help="plan any PDDL problem, validate and print the plan")
    p.add_argument("domain", help="DOMAIN.pddl")
    p.add_argument("problem", help="PROBLEM.pddl")
    options.json_output(p)
    options.planning(p)


def run(args: argparse.Namespace, out) -> int:
    started = time.monotonic()  # reading the files counts against --timeout: the command ends in time
    from cogplan.planning import load_pddl_problem, solve_problem

    problem = load_pddl_problem(Path(args.domain), Path(args.problem))
    progress(args, f"solving with {args.planner} (limit {args.timeout:g} s)...")
    try:
        result = solve_problem(problem, args.planner, args.timeout, started=started)
    except CogplanError as error:
        return report_error(error, out, args.json, {"problem": args.problem, "plan": []})
    if args.json:
        print(json.dumps({
            "domain": args.domain, "problem": args.problem, "planner": result.planner, "status": result.status,
            "plan": result.as_strings(), "length": len(result.actions), "validation": result.validation,
            "optimal": result.optimal, "planning_time_s": round(result.planning_time_s, 3), "success": True, "error": None,
        }), file=out)
        return 0
    for step in result.as_strings():
        print(step, file=out)
    quality = "proven optimal" if result.optimal else "not proven optimal"
    print(f"; {len(result.actions)} steps, {result.planner}, {quality}, plan {result.validation} "
          f"({result.planning_time_s:.2f} s)", file=out)
    return 0
