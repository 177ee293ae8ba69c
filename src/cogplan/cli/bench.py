"""`cogplan bench WHAT`: the benchmarks, each a sub-command with only its own options, results as medians with the machine."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cogplan.cli import options
from cogplan.cli.output import progress, progress_bar
from cogplan.errors import UsageError

STAGES = {  # the stage benchmarks: name -> what it measures
    "language": "parsing and grounding the example commands",
    "planning": "parse + plan + validate each example command, per planner",
    "pybullet": "commands end to end on the physics: simulated time over wall time",
    "shell": "understanding, planning and compiling in one session",
    "all": "language, planning and pybullet",
}


def add_parser(commands) -> None:
    bench = commands.add_parser("bench", help="benchmark a stage and print medians")
    which = bench.add_subparsers(dest="bench", metavar="WHAT", parser_class=options.Parser, required=True)

    def repeats(p: argparse.ArgumentParser, default: int = 5) -> None:
        p.add_argument("--repeats", type=options.AT_LEAST_ONE, default=default,
                       help=f"repetitions per case (default: {default})")

    for name, what in STAGES.items():
        p = which.add_parser(name, help=what)
        repeats(p)
        options.scene_and_json(p)
    p = which.add_parser("scale", help="planning time against scene size, with and without pruning")
    repeats(p)
    p.add_argument("--plot", type=options.FILE_OUT, metavar="FILE.png", help="also plot the times to FILE.png")
    options.json_output(p)
    p = which.add_parser("plan", help="cogplan against the bare engines on the benchmark PDDL files")
    benchmark_files(p)
    p.add_argument("--engine", action="append", metavar="NAME",
                   help="an engine to compare, repeatable (default: pyperplan and fast-downward)")
    repeats(p, default=1)
    options.json_output(p)
    p = which.add_parser("optimal", help="--planner auto's plan lengths against expected.csv")
    benchmark_files(p)
    options.json_output(p)
    p = which.add_parser("faults", help="seeded episodes with faults injected, success with and without recovery")
    p.add_argument("--episodes", type=options.AT_LEAST_ONE, default=10, help="seeded episodes to run (default: 10)")
    options.injecting(p, "each episode")
    modes = p.add_mutually_exclusive_group()
    modes.add_argument("--no-recovery", action="store_true", help="one attempt per step, no recovery, no replans")
    modes.add_argument("--sweep", nargs="?", const="0.1,0.2,0.3,0.4", metavar="RATES",
                       help="the episodes at each overall fault rate of RATES (default 0.1,0.2,0.3,0.4: every kind "
                            "at that chance, then --inject's), with recovery and without")
    p.add_argument("--plot", metavar="FILE.png", default=None,
                   help="with --sweep: draw success against the rate, with recovery and without")
    p.add_argument("--seed", type=int, default=0, help="the first episode's seed, and with --generate the home's (default: 0)")
    p.add_argument("--workers", type=options.AT_LEAST_ONE, metavar="K",
                   help="worker processes to run the episodes in (default: min(2, cores)); with --cluster local: Ray's CPUs")
    p.add_argument("--cluster", metavar="ADDRESS", default=None,
                   help="each episode a Ray task: local, auto or ray://HOST:10001 (default: $COGPLAN_CLUSTER, "
                        "else worker processes); needs pip install 'cogplan[cluster]'")
    room = p.add_mutually_exclusive_group()
    room.add_argument("--scene", metavar="FILE|NAME",
                      help="run in this scene the every-skill commands that plan there (default: all of them on the kitchen)")
    room.add_argument("--generate", type=options.AT_LEAST_ONE, metavar="N",
                      help="run in the home `cogplan scene --generate N --seed S` makes (S is --seed, also the first "
                           "episode's) the every-skill commands that still plan there")
    room.add_argument("--alfred-task", metavar="ID",
                      help="run in the room of this ALFRED task (its id, or its scene file's stem) the task's own "
                           "descriptions that plan there")
    p.add_argument("--robots", type=options.AT_LEAST_ONE, default=1, metavar="N",
                   help="robots in the room, sharing each episode's work (default: 1)")
    p.add_argument("--tasks", metavar="TASKS.jsonl[.gz]",
                   help="with --alfred-task: the ALFRED task file (default: ../shared/alfred/train.jsonl.gz)")
    options.json_output(p)
    p = which.add_parser("startup", help="one-shot run and plan against a process that only loads spaCy's model")
    repeats(p)
    options.json_output(p)
    p = which.add_parser("parallel", help="commands with independent parts on PyBullet, overlapped and one step at a "
                         "time: success both ways and the makespan ratio")
    p.add_argument("--seed", type=int, default=1, help="the simulation's seed (default: 1)")
    p.add_argument("--group", action="append", default=[], choices=("kitchen-1", "kitchen-2", "home-2", "hub-3"),
                   help="run this group only; repeatable (default: all four: the kitchen with 1 and 2 robots, a "
                   "generated home with 2, the hub with 3 forklifts)")
    options.json_output(p)
    p = which.add_parser("temporal", help="a temporal engine's plan for bench parallel's commands against cogplan's "
                         "schedule of its deordered plan: plans found, planning times, makespans (needs pip install "
                         "'cogplan[temporal]')")
    p.add_argument("--engine", default="tamer", metavar="NAME",
                   help="the temporal engine: tamer (default), lpg-temporal or tamerlite")
    p.add_argument("--group", action="append", default=[], choices=("kitchen-1", "kitchen-2", "home-2", "hub-3"),
                   help="this group only; repeatable (default: kitchen-1 and kitchen-2)")
    p.add_argument("--limit", type=options.AT_LEAST_ONE, metavar="N", help="each group's first N commands only")
    p.add_argument("--timeout", type=float, default=60.0, help="the engine's limit per command, seconds (default: 60)")
    options.json_output(p)
    p = which.add_parser("memory", help="a household memory write (committed) and read, in a file of its own")
    p.add_argument("--writes", type=options.AT_LEAST_ONE, default=200, help="writes to time (default: 200)")
    options.json_output(p)
    p = which.add_parser("serve", help="a server under load, and one-shot commands sent to it")
    p.add_argument("--clients", type=options.AT_LEAST_ONE, default=4, help="clients at once, each its own session (default: 4)")
    p.add_argument("--commands", type=options.AT_LEAST_ONE, default=25, help="commands each client sends (default: 25)")
    p.add_argument("--server", metavar="URL", default=None,
                   help="load the server at URL (default: one started for the benchmark on loopback)")
    options.json_output(p)
    p = which.add_parser("ros2", help="the cogplan ros2 node against cogplan serve's HTTP API, clients at once, and "
                         "remote PyBullet performers against local skills (needs pip install 'cogplan[ros2]')")
    p.add_argument("--runs", type=options.AT_LEAST_ONE, default=20,
                   help="round trips of one command to each, taken in turns (default: 20)")
    p.add_argument("--clients", type=options.AT_LEAST_ONE, default=4, help="clients at once on the node (default: 4)")
    p.add_argument("--commands", type=options.AT_LEAST_ONE, default=25, help="commands each client sends (default: 25)")
    p.add_argument("--seed-runs", type=options.AT_LEAST_ONE, default=5,
                   help="runs of the seed command on PyBullet with remote performers and with local skills (default: 5)")
    options.json_output(p)


def benchmark_files(p: argparse.ArgumentParser) -> None:
    p.add_argument("--benchmarks", metavar="DIR",
                   help="IPC problems as <domain>/pNN.pddl with expected.csv (default: $COGPLAN_BENCHMARKS, "
                   "./benchmarks or ../shared/benchmarks); the domains' own problems are always run")
    p.add_argument("--limit", type=options.SECONDS, default=20.0, metavar="SECONDS",
                   help="time limit per run (default: 20)")


def run(args: argparse.Namespace, out) -> int:
    handler = {"faults": _faults, "serve": _serve, "ros2": _ros2, "plan": _engines, "optimal": _engines,
               "startup": _startup, "parallel": _parallel, "memory": _memory,
               "temporal": _temporal}.get(args.bench, _stages)
    return handler(args, out)


def _stages(args: argparse.Namespace, out) -> int:
    from cogplan.bench.stages import describe_results, run_benchmarks

    scene = None
    if args.bench != "scale":
        from cogplan.world import load_scene

        scene = load_scene(args.scene)
    results = run_benchmarks(args.bench, scene, repeats=args.repeats, progress=lambda m: progress(args, m))
    if args.bench == "scale":  # its points at the top: {"points": [...], "machine": ...}
        scale = results.pop("scale")
        results = {**results, **scale}
        if args.plot:
            from cogplan.bench.stages import plot_scale

            plot_scale(results, args.plot, results["machine"])
            results["plot"] = args.plot
    print(json.dumps(results) if args.json else describe_results(results), file=out)
    return 0


def _engines(args: argparse.Namespace, out) -> int:
    from cogplan.bench import engines as bench
    from cogplan.bench.machine import machine_description
    from cogplan.planning import available_planners
    from cogplan.world.scene import domain_folders

    folder = Path(args.benchmarks) if args.benchmarks else bench.default_benchmarks_dir()
    if args.benchmarks and not folder.is_dir():
        raise UsageError(f"benchmark folder {folder} does not exist")
    problems = bench.benchmark_problems(folder, domain_folders())
    if not problems:
        raise UsageError("no PDDL problems found: give --benchmarks DIR")
    if folder is None:
        progress(args, "no benchmark folder found (give --benchmarks DIR): the domains' own problems only")
    told = lambda message: progress(args, message)  # noqa: E731
    if args.bench == "plan":
        engines = args.engine or list(bench.ENGINES)
        for engine in engines:
            if engine not in bench.ENGINES or engine not in available_planners():
                raise UsageError(f"cannot compare {engine!r}: choose from {', '.join(bench.ENGINES)}", list(bench.ENGINES))
        result = bench.bench_engines(problems, engines, args.repeats, args.limit, told)
        describe = bench.describe_engines
    else:
        result = bench.bench_optimality(problems, bench.expected_lengths(folder), args.limit, told)
        describe = bench.describe_optimality
    result = {"machine": machine_description(), "benchmarks": None if folder is None else str(folder), **result}
    print(json.dumps(result) if args.json else describe(result), file=out)
    return 0


def _startup(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.startup import bench_startup, describe_startup

    result = {"machine": machine_description(),
              **bench_startup(args.repeats, progress=lambda message: progress(args, message))}
    print(json.dumps(result) if args.json else describe_startup(result), file=out)
    return 0


def _parallel(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.parallel import GROUPS, bench_parallel, describe_parallel

    groups = tuple(dict.fromkeys(args.group)) or GROUPS
    result = {"machine": machine_description(),
              **bench_parallel(groups, seed=args.seed, progress=lambda message: progress(args, message))}
    print(json.dumps(result) if args.json else describe_parallel(result), file=out)
    everything = all(group["succeeded"] == {"parallel": len(group["commands"]), "sequential": len(group["commands"])}
                     for group in result["groups"])
    return 0 if everything else 1


def _temporal(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.temporal import DEFAULT_GROUPS, bench_temporal, describe_temporal

    groups = tuple(dict.fromkeys(args.group)) or DEFAULT_GROUPS
    result = {"machine": machine_description(), **bench_temporal(
        args.engine, groups, args.timeout, args.limit, progress=lambda message: progress(args, message))}
    print(json.dumps(result) if args.json else describe_temporal(result), file=out)
    return 0


def _memory(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.memory import bench_memory, describe_memory

    result = {"machine": machine_description(), **bench_memory(args.writes, lambda message: progress(args, message))}
    print(json.dumps(result) if args.json else describe_memory(result), file=out)
    return 0


def _serve(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.serve import bench_serve, describe_serve_bench
    from cogplan.cli.remote import server_url
    from cogplan.client import token_from_environment

    summary = bench_serve(server_url(args), args.clients, args.commands,
                          token=token_from_environment(), progress=lambda m: progress(args, m))
    summary = {"machine": machine_description(), **summary}
    print(json.dumps(summary) if args.json else describe_serve_bench(summary), file=out)
    return 0 if summary["load"]["lost"] == 0 and summary["load"]["correct"] == summary["load"]["sent"] else 1


def _ros2(args: argparse.Namespace, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.ros2 import bench_ros2, describe_ros2_bench

    summary = bench_ros2(args.runs, args.clients, args.commands, args.seed_runs,
                         say=lambda message: print(f"cogplan bench ros2: {message}", file=sys.stderr, flush=True))
    summary = {"machine": machine_description(), **summary}
    print(json.dumps(summary) if args.json else describe_ros2_bench(summary), file=out)
    return 0 if summary["load"]["met"] and not any(summary[part]["wrong"] for part in ("round_trip", "remote_performers")) \
        else 1


def _faults(args: argparse.Namespace, out) -> int:
    from cogplan.alfred.evaluate import default_workers
    from cogplan.backends.pybullet.fault_kinds import parse_injections
    from cogplan.cluster import cluster_address, import_ray
    from cogplan.bench.rooms import bench_room
    from cogplan.world.layout import laid_out

    cluster = cluster_address(args.cluster)
    if cluster is not None:
        import_ray()  # a missing Ray is told before any work
    from cogplan.bench.faults import bench_faults, describe_fault_bench

    try:
        chances = parse_injections(args.inject)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.plot is not None and args.sweep is None:
        raise UsageError("--plot draws a sweep: give --sweep too")
    if args.tasks is not None and args.alfred_task is None:
        raise UsageError("--tasks is only for --alfred-task (see cogplan bench faults --help)")
    room = bench_room(args.scene, args.generate, args.seed, args.alfred_task, args.tasks)
    scene = room.scene
    laid_out(scene)  # a room the physics cannot lay out is a usage error now, not 10 failed episodes
    if args.sweep is not None:
        return _fault_sweep(args, out, room, cluster)
    bar = progress_bar() if not args.json and sys.stderr.isatty() else None
    summary = bench_faults(scene, chances, args.episodes, seed=args.seed, recovery=not args.no_recovery,
                           workers=args.workers or default_workers(), commands=room.commands, on_episode=bar,
                           cluster=cluster, tables=room.tables, room=room.to_json() if room.kind != "kitchen" else None,
                           robots=args.robots)
    if bar is not None:
        print(file=sys.stderr)
    if args.json:
        print(json.dumps({**summary, "success": True, "error": None}), file=out)
    else:
        print(describe_fault_bench(summary), file=out)
    if summary["interrupted"]:
        print("cogplan: interrupted; the summary holds the episodes that came back", file=sys.stderr)
        return 130
    return 0


def _fault_sweep(args: argparse.Namespace, out, room, cluster) -> int:
    from cogplan.alfred.evaluate import default_workers
    from cogplan.backends.pybullet.fault_kinds import parse_injections
    from cogplan.bench.faults import bench_faults
    from cogplan.bench.sweep import describe_sweep, parse_rates, plot_sweep, sweep_faults

    try:
        rates = parse_rates(args.sweep)
    except ValueError as exc:
        raise UsageError(str(exc)) from None

    def run(chances, recovery):
        return bench_faults(room.scene, chances, args.episodes, seed=args.seed, recovery=recovery,
                            workers=args.workers or default_workers(), commands=room.commands, cluster=cluster,
                            tables=room.tables, room=room.to_json() if room.kind != "kitchen" else None,
                            robots=args.robots)

    result = sweep_faults(run, lambda rate: parse_injections([f"all={rate}", *args.inject]), rates,
                          progress=lambda message: print(f"cogplan bench faults: {message}", file=sys.stderr))
    if args.plot is not None:
        result["plot"] = str(plot_sweep(result, args.plot))
    if args.json:
        print(json.dumps({**result, "scene": room.scene.name, "seed": args.seed, "success": True, "error": None}),
              file=out)
    else:
        print(describe_sweep(result), file=out)
        if args.plot is not None:
            print(f"plot written: {result['plot']}", file=out)
    if result["interrupted"]:
        print("cogplan: interrupted; the sweep holds the rates that came back", file=sys.stderr)
        return 130
    return 0
