"""The `cogplan` command line: parses arguments, calls the pipeline, prints, and decides exit statuses."""

from __future__ import annotations

import argparse
import contextlib
import errno
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from cogplan.errors import CogplanError, InternalError, UsageError, exit_status_for

DEFAULT_TIMEOUT_S = 60.0


class _Parser(argparse.ArgumentParser):
    """argparse that raises UsageError, so bad arguments get the same treatment as every error."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise UsageError(f"{message} (see {self.prog} --help)")


def _number(kind: type, minimum: float, what: str) -> Callable[[str], Any]:
    """An argparse type that reads a number no smaller than `minimum`."""
    def read(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {what}") from None
        if not math.isfinite(value) or value < minimum:
            raise argparse.ArgumentTypeError(f"{text} is not {what}")
        return value
    return read


def _output(kind: str, makes_folders: bool = False) -> Callable[[str], str]:
    """An argparse type for a file or folder cogplan will write: refused now if it cannot be, not after the work.

    The check writes for real (see _try_writing); `makes_folders` when the writer also makes missing folders above it.
    """
    def check(text: str) -> str:
        if not text.strip():
            raise argparse.ArgumentTypeError("an empty path cannot be written")
        try:
            _try_writing(Path(text), kind, makes_folders)
        except OSError as exc:
            where = f" ({exc.filename})" if exc.filename and str(exc.filename) != text else ""
            raise argparse.ArgumentTypeError(f"{text} cannot be written: {exc.strerror or exc}{where}") from None
        return text
    return check


def _try_writing(path: Path, kind: str, makes_folders: bool) -> None:
    """Make `path` as the writer will (with the folders above it that it makes), then remove what was made;
    OSError if it cannot be. What was there is kept: an existing file is opened to append, not changed, and an
    existing folder gets a temporary file. A "file or folder" is a file when its name has a suffix (run.gif)."""
    made: list[Path] = []
    try:
        missing = [folder for folder in reversed(path.absolute().parents) if not folder.exists()]
        if missing and not makes_folders:
            raise FileNotFoundError(errno.ENOENT, "its folder does not exist", str(missing[0]))
        for folder in missing:
            folder.mkdir()
            made.append(folder)
        if path.is_dir():
            if kind == "file":
                raise IsADirectoryError(errno.EISDIR, "it is a folder, not a file")
            tempfile.TemporaryFile(dir=path).close()
        elif path.exists():
            if kind == "folder":
                raise NotADirectoryError(errno.ENOTDIR, "it is a file, not a folder")
            open(path, "ab").close()
        elif kind == "file" or (kind == "file or folder" and path.suffix):
            open(path, "xb").close()
            made.append(path)
        else:
            path.mkdir()
            made.append(path)
    finally:
        for done in reversed(made):
            done.rmdir() if done.is_dir() else done.unlink()


_FILE_OUT = _output("file")
_FILE_OUT_MAKING_FOLDERS = _output("file", makes_folders=True)
_FOLDER_OUT = _output("folder", makes_folders=True)
_ANY_OUT = _output("file or folder", makes_folders=True)


_SECONDS = _number(float, 0.001, "a positive number of seconds")
_AT_LEAST_ONE = _number(int, 1, "a whole number of at least 1")
_NOT_NEGATIVE = _number(int, 0, "a whole number of at least 0")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="cogplan",
        description="Tell a robot what to do in plain English: command → PDDL goals → validated plan → "
        "behaviour tree → execution.",
        epilog='Example: cogplan run "Pick up the red cup and place it on the table"',
    )
    sub = parser.add_subparsers(dest="verb", metavar="COMMAND", parser_class=_Parser)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--scene", default="kitchen", help="scene name or .toml file (default: kitchen)")
        p.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    def planning(p: argparse.ArgumentParser, timeout: float = DEFAULT_TIMEOUT_S) -> None:
        p.add_argument("--planner", default="auto",
                       help="planning engine: auto (an optimal plan when an optimal search finishes within a few seconds, "
                            "else a satisficing one), or an engine such as pyperplan, fast-downward, fast-downward-opt "
                            "(default: auto)")
        p.add_argument("--timeout", type=_SECONDS, default=timeout, metavar="SECONDS", help=f"planning time limit per call (default: {timeout:g})")

    def reading(p: argparse.ArgumentParser) -> None:
        from cogplan.language import READERS

        p.add_argument("--nlu", choices=READERS, default=None,
                       help="who reads the command: spacy (the rules), llm (a language model at OPENAI_BASE_URL, "
                       "checked, the rules when it fails) or auto (the model only for what the rules refuse) "
                       "(default: $COGPLAN_NLU, else spacy)")

    def choosing(p: argparse.ArgumentParser, default: str = "ask") -> None:
        p.add_argument("--choose", default=default, choices=("ask", "nearest"),
                       help="an ambiguous reference: ask at a terminal, or take the candidate with the cheapest plan "
                       f"(default: {default})")

    def remote(p: argparse.ArgumentParser) -> None:
        p.add_argument("--server", metavar="URL", default=None,
                       help="send the work to a running `cogplan serve` at URL, e.g. http://127.0.0.1:8765 "
                       "(default: $COGPLAN_SERVER; none: work here)")
        p.add_argument("--token", default=None, help="the server's token, if it has one (default: $COGPLAN_TOKEN)")

    p = sub.add_parser("plan", help="show the parsed goal, the plan and the tree for a command")
    p.add_argument("command", help="the command, in quotes")
    common(p)
    planning(p)
    remote(p)
    p.add_argument("--pddl", type=_FOLDER_OUT, metavar="DIR", help="also write domain.pddl and problem.pddl of the first stage to DIR")
    choosing(p)
    reading(p)

    def executing(p: argparse.ArgumentParser, per: str) -> None:
        p.add_argument("--backend", default=None, choices=("pybullet", "symbolic"),
                       help="where to act (default: the scene's or the domain's, pybullet for the household)")
        p.add_argument("--retries", type=_AT_LEAST_ONE, default=3, help="attempts per step before recovery (default: 3)")
        p.add_argument("--max-replans", type=_NOT_NEGATIVE, default=3, help=f"replans allowed per {per} (default: 3)")
        p.add_argument("--fail", action="append", default=[], metavar="ACTION[=N]",
                       help=f"symbolic backend: make ACTION fail N times in the {per} (default 1); repeatable")
        p.add_argument("--gui", action="store_true", help="pybullet: open the simulator window")
        p.add_argument("--seed", type=int, default=0, help="pybullet: random seed (default: 0)")
        p.add_argument("--quiet", action="store_true", help=f"print only the account at the end of the {per}")

    p = sub.add_parser("run", help="plan, compile and execute a command, showing the tree as it runs")
    p.add_argument("command", help="the command, in quotes")
    common(p)
    planning(p)
    executing(p, "run")
    p.add_argument("--record", type=_ANY_OUT, metavar="FILE.gif|DIR", help="pybullet: record the run as a GIF or a folder of PNG frames")
    p.add_argument("--inject", action="append", default=[], metavar="FAULT=P",
                   help="pybullet: stage FAULT with probability P (default 1) in this seeded run; repeatable; faults: "
                   "grasp-slip, grasp-miss, object-moved, knocked-to-floor, door-closed, nav-blocked, perception-miss")
    p.add_argument("--trace", type=_FILE_OUT_MAKING_FOLDERS, metavar="FILE.jsonl", help="write the run's events there as they happen "
                   "(default: beside the run record)")
    p.add_argument("--view", action="store_true",
                   help="watch the run in the browser: serve the live page on loopback for this run and print its address")
    p.add_argument("--port", type=_NOT_NEGATIVE, default=None,
                   help="with --view: the page's port (default: 8765, else any free one)")
    remote(p)
    choosing(p)
    reading(p)

    p = sub.add_parser("trace", help="show a run's trace as a timeline, or plot it")
    p.add_argument("file", metavar="FILE.jsonl", help="a trace written by cogplan run")
    p.add_argument("--plot", type=_FILE_OUT, metavar="FILE.png", help="draw the steps against simulated time, faults and replans marked")
    p.add_argument("--json", action="store_true", help="print the events as one JSON list")

    p = sub.add_parser("shell", help="an interactive session: the world, the backend and what was said carry over")
    common(p)
    planning(p)
    executing(p, "command")
    reading(p)
    remote(p)
    p.set_defaults(record=None, inject=[])

    p = sub.add_parser("serve", help="a server holding the language model, planner and backends: sessions over HTTP "
                       "and a live page of each run at /")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default: 127.0.0.1, this machine only; any other needs --token)")
    p.add_argument("--port", type=_NOT_NEGATIVE, default=8765, help="port (default: 8765; 0: any free one)")
    p.add_argument("--scene", default="kitchen", help="the sessions' scene unless they name one (default: kitchen)")
    p.add_argument("--backend", default=None, choices=("pybullet", "symbolic"),
                   help="the sessions' backend unless they name one (default: the scene's or the domain's)")
    planning(p)
    reading(p)
    p.add_argument("--token", default=None,
                   help="clients must send 'Authorization: Bearer TOKEN' (default: $COGPLAN_TOKEN; needed off loopback)")
    p.add_argument("--max-sessions", type=_AT_LEAST_ONE, default=16, help="sessions open at once (default: 16)")
    p.add_argument("--max-body", type=_AT_LEAST_ONE, default=64 * 1024, metavar="BYTES",
                   help="largest request body accepted (default: 65536; larger: 413)")
    p.add_argument("--access-log", action="store_true", help="log every request")
    p.add_argument("--json", action="store_true", help="print the address as one JSON object once listening")

    p = sub.add_parser("tree", help="render the behaviour tree of a command")
    p.add_argument("command", help="the command, in quotes")
    common(p)
    planning(p)
    p.add_argument("--format", default="unicode", choices=("ascii", "unicode", "dot", "svg", "png", "btcpp"),
                   help="btcpp: BehaviorTree.CPP v4 XML, for Groot2 and robot stacks (default: unicode)")
    p.add_argument("-o", "--output", type=_FILE_OUT, metavar="FILE", help="write to FILE instead of standard output")
    reading(p)

    p = sub.add_parser("solve", help="plan any PDDL problem, validate and print the plan")
    p.add_argument("domain", help="DOMAIN.pddl")
    p.add_argument("problem", help="PROBLEM.pddl")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    planning(p)

    p = sub.add_parser("scene", help="show the scene's objects and facts")
    common(p)
    p.add_argument("--snapshot", type=_FILE_OUT_MAKING_FOLDERS, metavar="FILE.png", help="render the scene with the physics backend to a PNG")
    p.add_argument("--generate", type=_number(int, 7, "a whole number of at least 7"), metavar="N",
                   help="write a made-up household scene of N objects (the kitchen's, then more rooms) instead")
    p.add_argument("--layout", action="store_true",
                   help="write the scene laid out, every room, piece of furniture and item with its pose, to adjust by hand")
    p.add_argument("--seed", type=int, default=0,
                   help="with --generate: random seed; with --layout: the layout's seed (default: 0, or the scene's layout_seed)")
    p.add_argument("-o", "--output", type=_FILE_OUT, metavar="FILE",
                   help="with --generate or --layout: write the scene to FILE, not standard output")

    p = sub.add_parser("parse", help="explain how a command is understood: tokens, verb frames, grounding, goals")
    p.add_argument("command", help="the command, in quotes")
    common(p)
    reading(p)

    p = sub.add_parser("eval-language", help="measure language understanding on a corpus of commands")
    p.add_argument("files", nargs="+", metavar="FILE", help="corpus files (JSON lines)")
    common(p)

    p = sub.add_parser("bench", help="benchmark a stage and print medians")
    p.add_argument("what", choices=("language", "planning", "pybullet", "scale", "shell", "faults", "plan", "optimal",
                                     "serve", "all"),
                   help="scale: planning time against scene size, with and without pruning; shell: understanding, "
                   "planning and compiling in one session; plan: cogplan against the bare engines on the benchmark "
                   "PDDL files; optimal: --planner auto's plan lengths against expected.csv; serve: a server under "
                   "load and one-shot commands sent to it (none of these is part of all)")
    p.add_argument("--repeats", type=_AT_LEAST_ONE, default=None,
                   help="repetitions per case (default: 5; 1 for plan, whose median is over problems)")
    p.add_argument("--benchmarks", metavar="DIR",
                   help="plan, optimal: IPC problems as <domain>/pNN.pddl with expected.csv (default: $COGPLAN_BENCHMARKS, "
                   "./benchmarks or ../shared/benchmarks); the domains' own problems are always run")
    p.add_argument("--engine", action="append", metavar="NAME",
                   help="plan: an engine to compare, repeatable (default: pyperplan and fast-downward)")
    p.add_argument("--limit", type=_SECONDS, default=20.0, metavar="SECONDS",
                   help="plan, optimal: time limit per run (default: 20)")
    p.add_argument("--plot", type=_FILE_OUT, metavar="FILE.png", help="scale: also plot the times to FILE.png")
    p.add_argument("--episodes", type=_AT_LEAST_ONE, default=10, help="faults: seeded episodes to run (default: 10)")
    p.add_argument("--inject", action="append", default=[], metavar="FAULT=P", help="faults: as for run; repeatable")
    p.add_argument("--no-recovery", action="store_true", help="faults: one attempt per step, no recovery, no replans")
    p.add_argument("--seed", type=int, default=0, help="faults: the first episode's seed (default: 0)")
    p.add_argument("--workers", type=_AT_LEAST_ONE, metavar="K",
                   help="faults: worker processes to run the episodes in (default: min(2, cores)); "
                        "with --cluster local: Ray's CPUs")
    p.add_argument("--cluster", metavar="ADDRESS", default=None,
                   help="faults: each episode a Ray task: local, auto or ray://HOST:10001 (default: $COGPLAN_CLUSTER, "
                        "else worker processes); needs pip install 'cogplan[cluster]'")
    p.add_argument("--clients", type=_AT_LEAST_ONE, default=4, help="serve: clients at once, each its own session (default: 4)")
    p.add_argument("--commands", type=_AT_LEAST_ONE, default=25, help="serve: commands each client sends (default: 25)")
    p.add_argument("--server", metavar="URL", default=None,
                   help="serve: load the server at URL (default: one started for the benchmark on loopback)")
    common(p)

    alfred = sub.add_parser("alfred", help="ALFRED household tasks: import them as scenes, evaluate on them")
    tasks = alfred.add_subparsers(dest="alfred_verb", metavar="ACTION", parser_class=_Parser, required=True)
    p = tasks.add_parser("import", help="write one symbolic scene per task: DIR/<id with / as __>.toml")
    p.add_argument("tasks", metavar="TASKS.jsonl[.gz]")
    p.add_argument("--out", type=_FOLDER_OUT, required=True, metavar="DIR", help="folder for the scene files")
    p.add_argument("--limit", type=_AT_LEAST_ONE, metavar="N", help="only the first N tasks")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    p = tasks.add_parser("eval", help="understand, plan and run every description in its task's room")
    p.add_argument("tasks", metavar="TASKS.jsonl[.gz]")
    p.add_argument("--limit", type=_AT_LEAST_ONE, metavar="N", help="only the first N tasks")
    p.add_argument("--backend", choices=("symbolic", "pybullet"), default="symbolic",
                   help="symbolic (default), or pybullet: each room laid out and the task carried out in physics")
    p.add_argument("--seed", type=int, default=0, help="pybullet: the simulation's seed, and --sample's (default: 0)")
    p.add_argument("--sample", type=_AT_LEAST_ONE, metavar="N",
                   help="only about N descriptions, drawn with --seed evenly over the task types among those "
                        "the symbolic backend achieves")
    p.add_argument("--workers", type=_AT_LEAST_ONE, metavar="K",
                   help="worker processes (default: min(2, cores)); with --cluster local: Ray's CPUs (default: cores)")
    p.add_argument("--cluster", metavar="ADDRESS", default=None,
                   help="run each task as a Ray task: local (a Ray started here), auto, or ray://HOST:10001 "
                        "(default: $COGPLAN_CLUSTER, else worker processes); needs pip install 'cogplan[cluster]'")
    p.add_argument("--output", type=_FILE_OUT, metavar="RESULTS.jsonl", help="write one result line per description, as they come")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    planning(p, timeout=20.0)
    choosing(p, default="nearest")
    reading(p)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    wants_json = "--json" in argv
    with _stdout_for_results() as out:
        try:
            try:
                args = build_parser().parse_args(argv)
            except UsageError as error:
                if argv[:1] == ["run"]:  # keep what the user asked for, even when the line was wrong
                    from cogplan.records import record_run

                    record_run({"argv": argv, "command": next((a for a in argv[1:] if not a.startswith("-")), ""),
                                "success": False, "error": error.to_json()})
                raise
            if args.verb is None:
                build_parser().print_help(out)
                return 0
            handler = _HANDLERS[args.verb]
            return handler(args, out)
        except CogplanError as error:
            return _report_error(error, out, wants_json)
        except KeyboardInterrupt:
            print("cogplan: interrupted", file=sys.stderr)
            return 130
        except BrokenPipeError:  # the reader of standard output left; as a shell's SIGPIPE does
            return 141
        except Exception as exc:  # a bug in cogplan: say so in one line, keep the traceback for debugging
            if os.environ.get("COGPLAN_DEBUG"):
                raise
            error = InternalError(f"internal error: {type(exc).__name__}: {exc} (set COGPLAN_DEBUG=1 for the traceback)")
            return _report_error(error, out, wants_json)


@contextlib.contextmanager
def _stdout_for_results() -> Iterator[Any]:
    """Results go to the real stdout; anything native code prints to fd 1 goes to stderr instead."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no usable fd 1 (embedded use): print as usual
        yield sys.stdout
        return
    out = os.fdopen(saved, "w", buffering=1)
    os.dup2(2, 1)
    python_stdout, sys.stdout = sys.stdout, out
    try:
        yield out
    finally:
        try:
            out.flush()
        except BrokenPipeError:  # the reader left (`cogplan scene | head`): nothing more to say
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, out.fileno())
            os.close(devnull)
        sys.stdout = python_stdout
        os.dup2(out.fileno(), 1)
        out.close()


def _report_error(error: CogplanError, out, wants_json: bool, extra: dict | None = None) -> int:
    print(f"cogplan: {error.message}", file=sys.stderr)
    if error.candidates and error.kind in ("ambiguous_reference", "unknown_object"):
        print("  candidates: " + ", ".join(error.candidates), file=sys.stderr)
    if error.reader_note:
        print(f"cogplan: note: {error.reader_note}", file=sys.stderr)
    if wants_json:
        payload = dict(extra or {})
        if error.reader_note:
            payload.update(reader="spacy", reader_note=error.reader_note)
        payload.setdefault("success", False)
        payload["error"] = error.to_json()
        print(json.dumps(payload), file=out)
    return exit_status_for(error)


# --- handlers -------------------------------------------------------------------------------


def _interactive_chooser(args) -> Callable | None:
    if args.json or not sys.stdin.isatty():
        return None

    def choose(question: str, candidates: Sequence[str], descriptions: Sequence[str]) -> str:
        print(question, file=sys.stderr)
        for number, text in enumerate(descriptions, start=1):
            print(f"  {number}) {text}", file=sys.stderr)
        while True:
            answer = input(f"choose 1-{len(candidates)}: ").strip()
            if answer.isdigit() and 1 <= int(answer) <= len(candidates):
                return candidates[int(answer) - 1]
            if answer in candidates:
                return answer
            print(f"  please answer with a number from 1 to {len(candidates)}", file=sys.stderr)

    return choose


def _chooser(args, scene) -> Callable | None:
    if getattr(args, "choose", "ask") == "nearest":
        from cogplan.choosing import nearest_chooser

        return nearest_chooser(args.command, scene, args.planner, args.timeout)
    return _interactive_chooser(args)


def _nlu(args) -> str:
    """The reader --nlu names, else COGPLAN_NLU's, else spacy."""
    from cogplan.language.readers.llm import reader_from_environment

    return args.nlu or reader_from_environment()


def _tell_reader(understanding) -> None:
    """On stderr, for a person: that the model read the command, or why its goals were not used."""
    if understanding.reader == "llm":
        print("cogplan: the goals are the language model's, checked against the domain and the room", file=sys.stderr)
    if understanding.reader_note:
        print(f"cogplan: note: {understanding.reader_note}", file=sys.stderr)


def _load_scene(args):
    from cogplan.world import load_scene

    return load_scene(args.scene)


def handle_plan(args, out) -> int:
    if _server_url(args):  # before importing the pipeline: a served command does not pay for it
        return _remote(args, out, "plan")
    from cogplan.pipeline import describe_plan, plan_command, plan_payload, unfinished_payload
    from cogplan.planning import build_problem, write_pddl

    scene = _load_scene(args)
    base = unfinished_payload(args.command)
    try:
        _progress(args, f"planning with {args.planner} (limit {args.timeout:g} s)...")
        result = plan_command(args.command, scene, args.planner, args.timeout, choose=_chooser(args, scene),
                              nlu=_nlu(args))
    except CogplanError as error:
        return _report_error(error, out, args.json, base)
    _tell_reader(result.understanding)
    payload = plan_payload(result)
    if args.pddl:
        first_goals = result.understanding.goals.cumulative()[0] if result.understanding.goals.stages else ()
        try:
            written = write_pddl(build_problem(scene, scene.initial_state, first_goals), Path(args.pddl))
        except OSError as exc:  # checked before planning (_FOLDER_OUT); this is the folder changing since
            raise UsageError(f"cannot write the PDDL to {args.pddl}: {exc.strerror or exc}") from None
        payload["pddl"] = [str(p) for p in written]
    print(json.dumps(payload) if args.json else describe_plan(payload, args.planner), file=out)
    return 0


def handle_run(args, out) -> int:
    if _server_url(args):  # before importing the pipeline: a served command does not pay for it
        return _remote(args, out, "run")
    if args.view:
        return _run_with_view(args, out)
    from cogplan.pipeline import RunInterrupted, describe_run, run_command, run_payload, unfinished_payload
    from cogplan.records import record_run

    payload: dict = unfinished_payload(args.command)
    try:
        scene = _load_scene(args)
        args.backend = args.backend or scene.layout.get("backend") or scene.domain.default_backend
        _check_layout(scene, args.backend)
        options = _backend_options(args)
        printer = None if (args.json or args.quiet) else _event_printer(out)
        trace = _open_trace(args)
        payload["trace"] = str(trace.path)
        trace.write("run_start", command=args.command, scene=scene.name, backend=args.backend, seed=args.seed,
                    inject=options.get("faults", {}))

        def on_event(event) -> None:
            trace.event(event)
            if printer is not None:
                printer(event)

        _progress(args, f"running on the {args.backend} backend...")
        interrupted = False
        try:
            outcome = run_command(
                args.command, scene, args.backend, args.planner, args.timeout, args.retries, args.max_replans,
                backend_options=options, on_event=on_event, choose=_chooser(args, scene), nlu=_nlu(args),
            )
        except RunInterrupted as stop:  # the tree has stopped its running skill; the recording is saved
            trace.write("interrupted", message="interrupted by the operator (Ctrl-C)")
            outcome, interrupted = stop.outcome, True  # told and recorded below as a failed run is; exits 130
        except KeyboardInterrupt:  # before anything ran
            trace.write("interrupted", message="interrupted by the operator (Ctrl-C)")
            raise
        except CogplanError as error:
            trace.write("run_end", success=False, message=error.message)
            raise
        finally:
            if not trace.closed and "outcome" in locals() and not interrupted:
                report = outcome.report
                trace.write("run_end", success=report.success, replans=report.replans, retries=report.retries,
                            message=report.error.message if report.error else "")
            trace.close()
    except CogplanError as error:
        if error.reader_note:
            payload.update(reader="spacy", reader_note=error.reader_note)
        payload["record"] = _record(record_run, payload, error)
        return _report_error(error, out, args.json, payload)
    report = outcome.report
    _tell_reader(outcome.understanding)
    payload.update(run_payload(outcome))
    payload["record"] = _record(record_run, payload, report.error)
    if not args.json:
        print(describe_run(outcome), file=out)
        if "recording" in outcome.extras:
            print(f"Recording written to {outcome.extras['recording']}", file=out)
    if report.error is not None:
        return _report_error(report.error, out, args.json, payload)
    if args.json:
        print(json.dumps(payload), file=out)
    return 0


def handle_shell(args, out) -> int:
    from cogplan.pipeline import describe_run
    from cogplan.records import record_run
    from cogplan.shell import Session, interact

    if _server_url(args):
        from cogplan.client import Client
        from cogplan.shell import interact_remote

        _refuse_remote_options(args)
        client = Client(_server_url(args), args.token)
        return interact_remote(client, _session_settings(args), out, args.json)
    scene = _load_scene(args)
    args.backend = args.backend or scene.layout.get("backend") or scene.domain.default_backend
    _check_layout(scene, args.backend)
    _progress(args, f"starting the {args.backend} backend and loading the language model...")
    session = Session(scene, args.backend, args.planner, args.timeout, args.retries, args.max_replans,
                      _backend_options(args), choose=_interactive_chooser(args), nlu=_nlu(args))
    try:
        session.warm_up()
        on_event = None if (args.json or args.quiet) else _event_printer(out)

        def record(payload: dict) -> str | None:
            path = record_run({"argv": ["shell", payload["command"]], **payload})
            return str(path) if path else None

        return interact(session, out, args.json, on_event, describe=None if args.json else describe_run, record=record)
    finally:
        session.close()


def handle_serve(args, out) -> int:
    from cogplan.server.run import ServeConfig, Server
    from cogplan.server.sessions import SessionSpec

    token = args.token or os.environ.get("COGPLAN_TOKEN") or None
    defaults = SessionSpec(scene=args.scene, backend=args.backend, planner=args.planner, timeout=args.timeout,
                           nlu=_nlu(args))
    config = ServeConfig(host=args.host, port=args.port, token=token, defaults=defaults,
                         max_body_bytes=args.max_body, max_sessions=args.max_sessions, access_log=args.access_log)
    server = Server(config, record=_record_served)
    _progress(args, "loading the scene, the language model and the planner...")
    server.warm_up()
    print(f"cogplan serve: the live page at {server.url}/ and the API at {server.url}/docs; Ctrl-C stops",
          file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps({"url": server.url, "docs": server.url + "/docs", "token": bool(token)}), file=out, flush=True)
    server.run()
    print("cogplan serve: stopped", file=sys.stderr)
    return 0


def _record_served(payload: dict, verb: str = "serve") -> str | None:
    from cogplan.records import record_run

    path = record_run({"argv": [verb, payload.get("command", "")], **payload})
    return str(path) if path else None


def _record_viewed(payload: dict) -> str | None:
    return _record_served(payload, "run")


def _run_with_view(args, out) -> int:
    """`run --view`: the run in a session of a server on loopback, its live page's address printed first."""
    from cogplan.errors import Interrupted
    from cogplan.server.run import wait_for_a_viewer, watched_session
    from cogplan.server.sessions import SessionSpec

    if args.gui or args.record or args.trace:
        raise UsageError("--view shows the run in the browser: leave out --gui, --record and --trace")
    scene = _load_scene(args)
    backend = args.backend or scene.layout.get("backend") or scene.domain.default_backend
    spec = SessionSpec(scene=args.scene, backend=backend, planner=args.planner, timeout=args.timeout,
                       retries=args.retries, max_replans=args.max_replans, seed=args.seed, nlu=_nlu(args),
                       choose="nearest" if args.choose == "nearest" else "question", fail=tuple(args.fail),
                       inject=tuple(args.inject))
    with watched_session(spec, args.port, record=_record_viewed) as (server, session):
        page = f"{server.url}/?session={session.id}"
        print(f"cogplan: watch the run at {page}", file=sys.stderr, flush=True)
        wait_for_a_viewer(session)
        payload = session.run(args.command)
        print(json.dumps(payload) if args.json else session.showing.account, file=out, flush=True)
        if sys.stdin.isatty() and session.feed.viewers:
            print(f"cogplan: the page stays at {page}; Enter or Ctrl-C ends", file=sys.stderr, flush=True)
            with contextlib.suppress(EOFError, KeyboardInterrupt):
                input()
    error = payload.get("error")
    if error:
        print(f"cogplan: {error['message']}", file=sys.stderr)
        return 130 if error["kind"] == Interrupted.kind else _exit_status(error["kind"])
    return 0


def _server_url(args) -> str | None:
    from cogplan.client import server_address

    return server_address(getattr(args, "server", None))


def _refuse_remote_options(args) -> None:
    for name, flag in (("gui", "--gui"), ("record", "--record"), ("trace", "--trace"), ("pddl", "--pddl"),
                       ("view", "--view")):
        if getattr(args, name, None):
            raise UsageError(f"{flag} works here, not on a server: leave out --server (and COGPLAN_SERVER)")


def _session_settings(args) -> dict:
    """What a request to the server asks for, from the command line; what is not given is the server's default."""
    scene = args.scene
    if scene.endswith(".toml") and Path(scene).is_file():
        scene = str(Path(scene).resolve())  # the server reads it (it runs on this machine, or shares its files)
    settings = {"scene": scene, "planner": args.planner, "timeout": args.timeout, "nlu": args.nlu,
                "choose": "nearest" if getattr(args, "choose", "ask") == "nearest" else None}
    if hasattr(args, "backend"):
        settings.update(backend=args.backend, retries=args.retries, max_replans=args.max_replans, seed=args.seed,
                        fail=args.fail or None, inject=getattr(args, "inject", None) or None)
    return {key: value for key, value in settings.items() if value is not None}


def _remote(args, out, verb: str) -> int:
    """plan or run on the server at --server: the same output and exit status as doing it here."""
    from cogplan.client import Client

    _refuse_remote_options(args)
    client = Client(_server_url(args), args.token)
    body = {"command": args.command, **_session_settings(args)}
    if verb == "plan":
        payload = client.post("/api/plan", body)
        account = None
    else:
        answer = client.post("/api/run", {**body, "account": True})
        payload, account = answer["result"], answer["account"]
    error = payload.get("error")
    if args.json:
        print(json.dumps(payload), file=out)
    elif verb == "plan" and error is None:
        from cogplan.pipeline import describe_plan

        print(describe_plan(payload, args.planner), file=out)
    elif account and (error is None or payload.get("plan") or payload.get("plans")):
        print(account, file=out)
    if error:
        print(f"cogplan: {error['message']}", file=sys.stderr)
        if error.get("candidates") and error["kind"] in ("ambiguous_reference", "unknown_object"):
            print("  candidates: " + ", ".join(error["candidates"]), file=sys.stderr)
        return _exit_status(error["kind"])
    return 0


def _exit_status(kind: str) -> int:
    from cogplan.errors import EXIT_STATUS

    return EXIT_STATUS.get(kind, 1)


def _check_layout(scene, backend: str) -> None:
    """A scene the physics must lay out first (an imported ALFRED room) is laid out before the run
    starts, so that a scene that cannot be is a usage error, not a failed run."""
    if backend == "pybullet":
        from cogplan.world.layout import laid_out

        laid_out(scene)


def _record(record_run, payload: dict, error: CogplanError | None) -> str | None:
    path = record_run({**payload, "error": error.to_json() if error else None})
    return str(path) if path else None


def _backend_options(args) -> dict:
    from cogplan.backends.options import backend_options

    return backend_options(args.backend, fail=args.fail, inject=getattr(args, "inject", None) or (), seed=args.seed,
                           gui=args.gui, record=args.record)


def _open_trace(args):
    """The run's trace: --trace FILE, else beside the run records (a folder that cannot be written: a usage error)."""
    from cogplan.records import trace_path
    from cogplan.trace import TraceWriter

    path = Path(args.trace) if args.trace else trace_path(args.command)
    try:
        return TraceWriter(path)
    except OSError as exc:
        raise UsageError(f"cannot write the trace {path}: {exc.strerror or exc}") from None


def handle_trace(args, out) -> int:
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


def _event_printer(out) -> Callable:
    def show(event) -> None:
        if event.kind == "plan":
            print(f"\n== stage {event.stage + 1}: {event.message}", file=out)
        elif event.kind == "feedback":
            print(f"   … {event.message}", file=out)
        elif event.kind == "step":
            print(f"\n-- {event.message}", file=out)
            print(event.tree_text, file=out)
        elif event.kind == "replan":
            print(f"\n!! {event.message}", file=out)
    return show


def handle_tree(args, out) -> int:
    from cogplan.pipeline import plan_command
    from cogplan.trees import render_tree

    scene = _load_scene(args)
    result = plan_command(args.command, scene, args.planner, args.timeout, choose=_interactive_chooser(args),
                          nlu=_nlu(args))
    _tell_reader(result.understanding)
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


def handle_solve(args, out) -> int:
    started = time.monotonic()  # reading the files counts against --timeout: the command ends in time
    from cogplan.planning import load_pddl_problem, solve_problem

    problem = load_pddl_problem(Path(args.domain), Path(args.problem))
    _progress(args, f"solving with {args.planner} (limit {args.timeout:g} s)...")
    try:
        result = solve_problem(problem, args.planner, args.timeout, started=started)
    except CogplanError as error:
        return _report_error(error, out, args.json, {"problem": args.problem, "plan": []})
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


def handle_scene(args, out) -> int:
    if args.generate is not None:
        return _generate_scene(args, out)
    scene = _load_scene(args)
    if args.layout:
        return _write_layout(scene, args, out)
    if args.snapshot:
        from cogplan.backends.pybullet import render_scene_snapshot

        render_scene_snapshot(scene, Path(args.snapshot))
        print(f"wrote {args.snapshot}", file=sys.stderr)
    if args.json:
        print(json.dumps({
            "scene": scene.name,
            "domain": str(scene.domain_path),
            "objects": {obj.name: {"type": obj.type, "noun": obj.noun, "colour": obj.colour, "room": obj.room,
                                   "names": list(obj.names)} for obj in scene.objects.values()},
            "facts": scene.initial_state.sorted_strings(),
        }), file=out)
        return 0
    print(f"Scene {scene.name}: {scene.layout.get('description', '')}", file=out)
    print(f"Domain: {scene.domain_path}", file=out)
    by_type: dict[str, list[str]] = {}
    for obj in scene.objects.values():
        label = obj.name + (f" ({obj.room})" if obj.room else "")
        by_type.setdefault(obj.type, []).append(label)
    for kind, names in by_type.items():
        print(f"  {kind + ':':11} {', '.join(names)}", file=out)
    print("Facts:", file=out)
    for fact in scene.initial_state.sorted_strings():
        print(f"  {fact}", file=out)
    return 0


def _write_scene_text(text: str, output: str | None, out) -> bool:
    """Write a scene file to `output`, or print it when there is none; whether a file was written."""
    if not output:
        print(text, end="", file=out)
        return False
    try:
        Path(output).write_text(text)
    except OSError as exc:
        raise UsageError(f"cannot write {output}: {exc.strerror}") from exc
    return True


def _write_layout(scene, args, out) -> int:
    """The scene with every pose spelled out, to standard output or -o FILE."""
    from cogplan.world.generate import scene_toml
    from cogplan.world.layout import laid_out

    text = scene_toml(laid_out(scene, seed=args.seed if args.seed else None).layout, "cogplan scene --layout")
    if not _write_scene_text(text, args.output, out):
        return 0
    print(json.dumps({"scene": scene.name, "output": args.output, "success": True, "error": None}) if args.json
          else f"wrote {args.output}", file=out)
    return 0


# The largest home `scene --generate` makes. On the 2-core machine of BENCHMARKS.md, `cogplan plan "put the red
# cup on the table"` takes 6 s in a generated home of 1,000 objects and 2 minutes in one of 10,000, and the
# physics lays out homes of up to about 300: a larger home could be written but no command planned in it.
MAX_GENERATED_OBJECTS = 10_000
GENERATE_PROGRESS_FROM = 2_000  # homes this large take a second or more: say what is being done


def _generate_scene(args, out) -> int:
    from cogplan.world import load_scene
    from cogplan.world.generate import generate_scene_tables, scene_toml

    if args.generate > MAX_GENERATED_OBJECTS:
        raise UsageError(
            f"--generate makes at most {MAX_GENERATED_OBJECTS:,} objects, not {args.generate:,}: planning a command "
            f"takes about 2 minutes among 10,000 (6 s among 1,000) and the physics lays out homes of about 300")
    say = (lambda message: _progress(args, message)) if args.generate >= GENERATE_PROGRESS_FROM else (lambda m: None)
    say(f"making a home of {args.generate:,} objects (seed {args.seed})...")
    text = scene_toml(generate_scene_tables(args.generate, args.seed))
    say(f"writing {args.output}..." if args.output else "printing it...")
    if not _write_scene_text(text, args.output, out):
        return 0
    say(f"reading {args.output} back...")
    scene = load_scene(args.output)  # what was written reads back as a scene
    if args.json:
        print(json.dumps({"scene": args.output, "objects": len(scene.objects), "seed": args.seed,
                          "backend": scene.layout.get("backend"), "success": True, "error": None}), file=out)
    else:
        print(f"wrote {args.output}: {len(scene.objects)} objects, seed {args.seed}; runs on --backend symbolic "
              "(its default) or pybullet (laid out automatically)", file=out)
    return 0


def handle_parse(args, out) -> int:
    from cogplan.pipeline import understand

    scene = _load_scene(args)
    try:
        understanding = understand(args.command, scene, choose=_interactive_chooser(args), nlu=_nlu(args))
    except CogplanError as error:  # show the readers and passes up to the one that refused, where the reading went wrong
        if error.reading is None:
            raise
        if args.json:
            return _report_error(error, out, True, {"text": args.command, **error.reading.trace_json()})
        print(f"command: {args.command}\n{error.reading.describe_trace()}", file=out)
        raise
    _tell_reader(understanding)
    if args.json:
        payload = understanding.reading.to_json()  # the parse, what each reader did, what each pass gave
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
    print(understanding.reading.describe(), file=out)
    print("Goal stages:", file=out)
    for number, stage in enumerate(understanding.goals.as_strings(), start=1):
        print(f"  {number}. {' '.join(stage)}", file=out)
    return 0


def handle_eval_language(args, out) -> int:
    from cogplan.corpus import evaluate_corpus

    scene = _load_scene(args)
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


def handle_bench(args, out) -> int:
    from cogplan.bench.stages import run_benchmarks

    if args.plot and args.what != "scale":
        raise UsageError("--plot draws the scale benchmark: cogplan bench scale --plot FILE.png")
    if args.what == "faults":
        return _bench_faults(args, out)
    if args.workers or args.cluster:
        raise UsageError("--workers and --cluster are for cogplan bench faults")
    if args.what == "serve":
        return _bench_serve(args, out)
    if args.server:
        raise UsageError("--server is for cogplan bench serve")
    if args.inject or args.no_recovery:
        raise UsageError("--inject and --no-recovery are for cogplan bench faults")
    if args.what in ("plan", "optimal"):
        return _bench_engines(args, out)
    if args.benchmarks or args.engine:
        raise UsageError("--benchmarks and --engine are for cogplan bench plan and bench optimal")
    results = run_benchmarks(args.what, _load_scene(args), repeats=args.repeats or 5,
                             progress=lambda m: _progress(args, m))
    if args.what == "scale":  # its points at the top: {"points": [...], "machine": ...}
        scale = results.pop("scale")
        results = {**results, **scale}
        if args.plot:
            from cogplan.bench.stages import plot_scale

            plot_scale(results, args.plot, results["machine"])
            results["plot"] = args.plot
    if args.json:
        print(json.dumps(results), file=out)
    else:
        from cogplan.bench.stages import describe_results

        print(describe_results(results), file=out)
    return 0


def _bench_engines(args, out) -> int:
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
        _progress(args, "no benchmark folder found (give --benchmarks DIR): the domains' own problems only")
    progress = lambda message: _progress(args, message)  # noqa: E731
    if args.what == "plan":
        engines = args.engine or list(bench.ENGINES)
        for engine in engines:
            if engine not in bench.ENGINES or engine not in available_planners():
                raise UsageError(f"cannot compare {engine!r}: choose from {', '.join(bench.ENGINES)}", list(bench.ENGINES))
        result = bench.bench_engines(problems, engines, args.repeats or 1, args.limit, progress)
        describe = bench.describe_engines
    else:
        if args.engine:
            raise UsageError("--engine is for cogplan bench plan; bench optimal runs --planner auto")
        result = bench.bench_optimality(problems, bench.expected_lengths(folder), args.limit, progress)
        describe = bench.describe_optimality
    result = {"machine": machine_description(), "benchmarks": None if folder is None else str(folder), **result}
    print(json.dumps(result) if args.json else describe(result), file=out)
    return 0


def _bench_serve(args, out) -> int:
    from cogplan.bench.machine import machine_description
    from cogplan.bench.serve import bench_serve, describe_serve_bench

    summary = bench_serve(_server_url(args), args.clients, args.commands,
                          token=os.environ.get("COGPLAN_TOKEN"), progress=lambda m: _progress(args, m))
    summary = {"machine": machine_description(), **summary}
    print(json.dumps(summary) if args.json else describe_serve_bench(summary), file=out)
    return 0 if summary["load"]["lost"] == 0 and summary["load"]["correct"] == summary["load"]["sent"] else 1


def _bench_faults(args, out) -> int:
    from cogplan.alfred.evaluate import default_workers
    from cogplan.cluster import cluster_address, import_ray

    cluster = cluster_address(args.cluster)
    if cluster is not None:
        import_ray()  # a missing Ray is told before any work
    from cogplan.backends.pybullet.faults import parse_injections
    from cogplan.bench.faults import bench_faults, describe_fault_bench

    try:
        chances = parse_injections(args.inject)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    scene = _load_scene(args)
    _check_layout(scene, "pybullet")
    bar = _progress_bar() if not args.json and sys.stderr.isatty() else None
    summary = bench_faults(scene, chances, args.episodes, seed=args.seed, recovery=not args.no_recovery,
                           workers=args.workers or default_workers(), on_episode=bar, cluster=cluster)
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


def _progress(args, message: str) -> None:
    if not getattr(args, "json", False) and sys.stderr.isatty():
        print(f"cogplan: {message}", file=sys.stderr)


def handle_alfred(args, out) -> int:
    from cogplan.alfred.tasks import read_tasks

    tasks = read_tasks(args.tasks, args.limit)
    if not tasks:
        raise UsageError(f"task file {args.tasks} holds no tasks (one JSON object a line, as in ALFRED's README)")
    if args.alfred_verb == "import":
        from cogplan.alfred import write_scenes

        written = write_scenes(tasks, args.out, source=args.tasks)
        if args.json:
            print(json.dumps({"out": args.out, "scenes": [str(p) for p in written], "success": True, "error": None}), file=out)
        else:
            print(f"wrote {len(written)} scene(s) to {args.out} (laid out automatically for --backend pybullet)", file=out)
        return 0
    from cogplan.alfred.evaluate import EvalOptions, check_options, describe_summary, evaluate, summarize
    from cogplan.cluster import cluster_address, import_ray

    options = EvalOptions(planner=args.planner, timeout=args.timeout, choose=args.choose, nlu=_nlu(args),
                          backend=args.backend, seed=args.seed)
    check_options(options)  # before drawing a sample, which runs the symbolic backend
    cluster = cluster_address(args.cluster)
    if cluster is not None:
        import_ray()  # a missing Ray is told before any work
    if args.sample:
        from cogplan.alfred.sample import sample_tasks

        _progress(args, f"drawing {args.sample} descriptions the symbolic backend achieves (seed {args.seed})")
        tasks = sample_tasks(tasks, args.sample, args.seed, options)
    bar = _progress_bar() if not args.json and sys.stderr.isatty() else None
    run = evaluate(tasks, options, workers=args.workers, output=args.output, on_result=bar, cluster=cluster)
    if bar is not None:
        print(file=sys.stderr)
    summary = {**summarize(run, options), "output": args.output, "success": True, "error": None}
    if args.json:
        print(json.dumps(summary), file=out)
    else:
        print(describe_summary(summary), file=out)
        if args.output:
            print(f"results: {args.output}", file=out)
    return 0


def _progress_bar(width: int = 30) -> Callable:
    started = time.monotonic()

    def show(result: dict, done: int, total: int) -> None:
        filled = width * done // max(total, 1)
        elapsed = time.monotonic() - started
        print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {elapsed:5.0f} s", end="", file=sys.stderr, flush=True)

    return show


_HANDLERS = {
    "plan": handle_plan,
    "run": handle_run,
    "trace": handle_trace,
    "shell": handle_shell,
    "serve": handle_serve,
    "tree": handle_tree,
    "solve": handle_solve,
    "scene": handle_scene,
    "parse": handle_parse,
    "eval-language": handle_eval_language,
    "bench": handle_bench,
    "alfred": handle_alfred,
}


if __name__ == "__main__":
    raise SystemExit(main())
