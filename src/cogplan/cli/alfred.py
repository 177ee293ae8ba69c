"""`cogplan alfred import|eval`: ALFRED's household tasks written as scenes, and every description run in its room."""

from __future__ import annotations

import argparse
import json
import sys

from cogplan.cli import options
from cogplan.cli.output import progress, progress_bar
from cogplan.errors import UsageError


def add_parser(commands) -> None:
    alfred = commands.add_parser("alfred", help="ALFRED household tasks: import them as scenes, evaluate on them")
    tasks = alfred.add_subparsers(dest="alfred_verb", metavar="ACTION", parser_class=options.Parser, required=True)
    p = tasks.add_parser("import", help="write one symbolic scene per task: DIR/<id with / as __>.toml")
    p.add_argument("tasks", metavar="TASKS.jsonl[.gz]")
    p.add_argument("--out", type=options.FOLDER_OUT, required=True, metavar="DIR", help="folder for the scene files")
    p.add_argument("--limit", type=options.AT_LEAST_ONE, metavar="N", help="only the first N tasks")
    options.json_output(p)
    p = tasks.add_parser("eval", help="understand, plan and run every description in its task's room")
    p.add_argument("tasks", metavar="TASKS.jsonl[.gz]")
    p.add_argument("--limit", type=options.AT_LEAST_ONE, metavar="N", help="only the first N tasks")
    p.add_argument("--backend", choices=("symbolic", "pybullet"), default="symbolic",
                   help="symbolic (default), or pybullet: each room laid out and the task carried out in physics")
    p.add_argument("--seed", type=int, default=0, help="pybullet: the simulation's seed, and --sample's (default: 0)")
    p.add_argument("--sample", type=options.AT_LEAST_ONE, metavar="N",
                   help="only about N descriptions, drawn with --seed evenly over the task types among those "
                        "the symbolic backend achieves")
    p.add_argument("--workers", type=options.AT_LEAST_ONE, metavar="K",
                   help="worker processes (default: min(2, cores)); with --cluster local: Ray's CPUs (default: cores)")
    p.add_argument("--cluster", metavar="ADDRESS", default=None,
                   help="run each task as a Ray task: local (a Ray started here), auto, or ray://HOST:10001 "
                        "(default: $COGPLAN_CLUSTER, else worker processes); needs pip install 'cogplan[cluster]'")
    p.add_argument("--output", type=options.FILE_OUT, metavar="RESULTS.jsonl",
                   help="write one result line per description, as they come")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    options.planning(p, timeout=20.0)
    options.choosing(p, default="nearest")
    options.reading(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.alfred.tasks import read_tasks

    tasks = read_tasks(args.tasks, args.limit)
    if not tasks:
        raise UsageError(f"task file {args.tasks} holds no tasks (one JSON object a line, as in ALFRED's README)")
    if args.alfred_verb == "import":
        from cogplan.alfred import write_scenes

        written = write_scenes(tasks, args.out, source=args.tasks)
        if args.json:
            print(json.dumps({"out": args.out, "scenes": [str(p) for p in written], "success": True, "error": None}),
                  file=out)
        else:
            print(f"wrote {len(written)} scene(s) to {args.out} (laid out automatically for --backend pybullet)", file=out)
        return 0
    from cogplan.alfred.evaluate import EvalOptions, check_options, describe_summary, evaluate, summarize
    from cogplan.cluster import cluster_address, import_ray

    evaluation = EvalOptions(planner=args.planner, timeout=args.timeout, choose=args.choose,
                             nlu=options.reader_of(args), backend=args.backend, seed=args.seed)
    check_options(evaluation)  # before drawing a sample, which runs the symbolic backend
    cluster = cluster_address(args.cluster)
    if cluster is not None:
        import_ray()  # a missing Ray is told before any work
    if args.sample:
        from cogplan.alfred.sample import sample_tasks

        progress(args, f"drawing {args.sample} descriptions the symbolic backend achieves (seed {args.seed})")
        tasks = sample_tasks(tasks, args.sample, args.seed, evaluation)
    bar = progress_bar() if not args.json and sys.stderr.isatty() else None
    done = evaluate(tasks, evaluation, workers=args.workers, output=args.output, on_result=bar, cluster=cluster)
    if bar is not None:
        print(file=sys.stderr)
    summary = {**summarize(done, evaluation), "output": args.output, "success": True, "error": None}
    if args.json:
        print(json.dumps(summary), file=out)
    else:
        print(describe_summary(summary), file=out)
        if args.output:
            print(f"results: {args.output}", file=out)
    return 0
