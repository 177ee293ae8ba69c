"""`cogplan run "…"`: understand, plan and act, printing the tree as it runs and an account at the end."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys

from cogplan.cli import options
from cogplan.cli.output import event_printer, interactive_chooser, progress, report_error, tell_reader
from cogplan.errors import CogplanError, UsageError


def add_parser(commands) -> None:
    p = commands.add_parser("run", help="plan, compile and execute a command, showing the tree as it runs")
    p.add_argument("command", help="the command, in quotes")
    options.scene_and_json(p)
    options.planning(p)
    options.sequencing(p)
    options.executing(p, "run")
    p.add_argument("--record", type=options.ANY_OUT, metavar="FILE.gif|DIR",
                   help="pybullet: record the run as a GIF or a folder of PNG frames")
    options.injecting(p, "this seeded run")
    p.add_argument("--trace", type=options.FILE_OUT_MAKING_FOLDERS, metavar="FILE.jsonl",
                   help="write the run's events there as they happen (default: beside the run record)")
    p.add_argument("--view", action="store_true",
                   help="watch the run in the browser: serve the live page on loopback for this run and print its address")
    p.add_argument("--port", type=options.NOT_NEGATIVE, default=None,
                   help="with --view: the page's port (default: 8765, else any free one)")
    options.remote(p)
    options.choosing(p)
    options.reading(p)
    options.remembering(p)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.cli.remote import plan_or_run_remotely, server_url

    if server_url(args):  # before loading the pipeline: a served command does not pay for it
        return plan_or_run_remotely(args, out, "run")
    if args.view:
        return _run_with_view(args, out)
    from cogplan.session import RunInterrupted, Session
    from cogplan.session.presentation import unfinished_payload

    try:
        session = Session(options.config_from(args), choose=interactive_chooser(args), front_end="run")
    except CogplanError as error:  # the scene, the backend's options: still recorded, as every run is
        from cogplan.records import record_run

        payload = unfinished_payload(args.command, error)
        record = record_run({"argv": args.argv, **payload})
        return report_error(error, out, args.json, {**payload, **({"record": str(record)} if record else {})})
    progress(args, f"running on the {session.backend_name} backend...")
    try:
        result = session.run(args.command, None if (args.json or args.quiet) else event_printer(out), argv=args.argv,
                             last=True)
    except RunInterrupted as stop:  # the tree stopped its running skill; the recording is saved; exits 130
        result = stop.result
    finally:
        session.close()
    tell_reader(result.understanding)
    payload = result.to_json()
    if not args.json and result.understood:
        print(result.account(), file=out)
        if result.recording:
            print(f"Recording written to {result.recording}", file=out)
    if result.error is not None:
        return report_error(result.error, out, args.json, payload)
    if args.json:
        print(json.dumps(payload), file=out)
    return 0


def _run_with_view(args: argparse.Namespace, out) -> int:
    """`run --view`: the run in a session of a server on loopback, its live page's address printed first."""
    from cogplan.server.run import wait_for_a_viewer, watched_session

    if args.gui or args.record or args.trace:
        raise UsageError("--view shows the run in the browser: leave out --gui, --record and --trace")
    config = options.config_from(args, durable_trace=False)
    with watched_session(config, args.port) as (server, session):
        page = f"{server.url}/?session={session.id}"
        print(f"cogplan: watch the run at {page}", file=sys.stderr, flush=True)
        wait_for_a_viewer(session)
        result = session.run(args.command)
        print(json.dumps(result.to_json()) if args.json else result.account(), file=out, flush=True)
        if sys.stdin.isatty() and session.feed.viewers:
            print(f"cogplan: the page stays at {page}; Enter or Ctrl-C ends", file=sys.stderr, flush=True)
            with contextlib.suppress(EOFError, KeyboardInterrupt):
                input()
    return report_error(result.error, out, False) if result.error is not None else 0
