"""Benchmarks cogplan's planning layer against the bare engines on the same PDDL files, and auto's plan lengths."""

from __future__ import annotations

import csv
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

from cogplan.errors import CogplanError, UsageError

ENGINES = ("pyperplan", "fast-downward")
LIMIT_S = 20.0
Progress = Callable[[str], None]


@dataclass(frozen=True)
class BenchProblem:
    """One PDDL problem with its domain file, named as `domain/problem`."""

    domain: str
    problem: str
    domain_file: Path
    problem_file: Path


def default_benchmarks_dir() -> Path | None:
    """$COGPLAN_BENCHMARKS, ./benchmarks or ../shared/benchmarks, whichever exists first."""
    candidates = [os.environ.get("COGPLAN_BENCHMARKS"), "benchmarks", "../shared/benchmarks"]
    for candidate in candidates:
        if candidate and (Path(candidate) / "expected.csv").is_file():
            return Path(candidate)
    return None


def benchmark_problems(benchmarks: Path | None, domains: Mapping[str, Path]) -> list[BenchProblem]:
    """Every `<domain>/pNN.pddl` under `benchmarks`, then every `problems/*.pddl` of the `domains`
    (name -> folder: `world.scene.domain_folders()`, $COGPLAN_DOMAINS' included)."""
    found: list[BenchProblem] = []
    if benchmarks is not None:
        for domain_file in sorted(Path(benchmarks).glob("*/domain.pddl")):
            for problem_file in sorted(domain_file.parent.glob("p*.pddl")):
                found.append(BenchProblem(domain_file.parent.name, problem_file.stem, domain_file, problem_file))
    for name, folder in sorted(domains.items()):
        for problem_file in sorted(Path(folder).glob("problems/*.pddl")):
            found.append(BenchProblem(name, problem_file.stem, Path(folder) / "domain.pddl", problem_file))
    return found


def expected_lengths(benchmarks: Path | None) -> dict[tuple[str, str], dict]:
    """expected.csv beside the benchmarks: Fast Downward's plan length and the optimal length per problem."""
    if benchmarks is None or not (Path(benchmarks) / "expected.csv").is_file():
        return {}
    with open(Path(benchmarks) / "expected.csv", newline="") as handle:
        return {(row["domain"], row["problem"]): row for row in csv.DictReader(handle)}


# --- cogplan against the bare engine --------------------------------------------------------


def read_problem(case: BenchProblem):
    """The problem as unified-planning's PDDLReader reads it, and the seconds that took."""
    from cogplan.planning import load_pddl_problem

    started = time.perf_counter()
    problem = load_pddl_problem(case.domain_file, case.problem_file)
    return problem, time.perf_counter() - started


def time_cogplan(case: BenchProblem, engine: str, limit: float, problem=None
                 ) -> tuple[float, int | None, str | None, float | None]:
    """Seconds from the problem in memory to a validated plan through cogplan (in this process), as when
    cogplan plans a command; its length, or why not; and the seconds of that the plan validator took.
    Reading the PDDL is timed apart (read_problem)."""
    from cogplan.planning import solve_problem

    problem = problem if problem is not None else read_problem(case)[0]
    started = time.perf_counter()
    try:
        result = solve_problem(problem, engine, limit, started=time.monotonic())
    except CogplanError as error:
        return time.perf_counter() - started, None, error.kind, None
    return time.perf_counter() - started, len(result.actions), None, result.validation_time_s


def time_direct(case: BenchProblem, engine: str, limit: float) -> tuple[float, int | None, str | None]:
    """Seconds for the engine alone on the same files, configured as unified-planning runs it."""
    if engine == "pyperplan":
        return _direct_pyperplan(case, limit)
    if engine == "fast-downward":
        return _direct_fast_downward(case, limit)
    raise UsageError(f"no direct run known for {engine!r}; benchmark one of {', '.join(ENGINES)}")


def _direct_pyperplan(case: BenchProblem, limit: float) -> tuple[float, int | None, str | None]:
    from pyperplan.planner import HEURISTICS, SEARCHES, search_plan

    from cogplan.errors import PlanningTimeout
    from cogplan.planning import deadline

    started = time.perf_counter()
    try:
        with deadline(limit):  # up-pyperplan's default: weighted A* with h_add
            plan = search_plan(str(case.domain_file), str(case.problem_file), SEARCHES["wastar"], HEURISTICS["hadd"])
    except PlanningTimeout:
        return time.perf_counter() - started, None, "timeout"
    except Exception as exc:  # pyperplan's parser refuses what it does not support
        return time.perf_counter() - started, None, f"error: {type(exc).__name__}"
    return time.perf_counter() - started, (None if plan is None else len(plan)), None if plan is not None else "unsolvable"


def _direct_fast_downward(case: BenchProblem, limit: float) -> tuple[float, int | None, str | None]:
    import importlib.resources

    driver = importlib.resources.files("up_fast_downward").joinpath("downward/fast-downward.py")
    with tempfile.TemporaryDirectory(prefix="cogplan-fd-") as scratch:
        plan_file = Path(scratch) / "plan"
        command = [sys.executable, str(driver), "--plan-file", str(plan_file), "--log-level", "info",
                   "--alias", "lama-first", str(case.domain_file.resolve()), str(case.problem_file.resolve())]
        started = time.perf_counter()
        child = subprocess.Popen(command, cwd=scratch, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                 start_new_session=True)
        try:
            child.wait(timeout=limit)
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGKILL)
            child.wait()
            return time.perf_counter() - started, None, "timeout"
        elapsed = time.perf_counter() - started
        if not plan_file.is_file():
            return elapsed, None, f"exit status {child.returncode}"
        steps = [line for line in plan_file.read_text().splitlines() if line.startswith("(")]
        return elapsed, len(steps), None


def bench_engines(problems: Sequence[BenchProblem], engines: Iterable[str] = ENGINES, repeats: int = 1,
                  limit: float = LIMIT_S, progress: Progress = lambda message: None) -> dict:
    """Each problem through cogplan and through the bare engine, alternating which goes first, in one run.

    A problem either side cannot solve within `limit` gets no ratio and is not repeated.
    """
    rows = []
    for number, case in enumerate(problems, start=1):
        for engine in engines:
            progress(f"[{number}/{len(problems)}] {case.domain}/{case.problem} with {engine}")
            ours: list[float] = []
            bare: list[float] = []
            checking: list[float] = []
            length = direct_length = note = None
            for repeat in range(repeats):
                problem, read_s = read_problem(case)  # a fresh problem each time: nothing carried over
                order = (time_cogplan, time_direct) if (repeat + number) % 2 == 0 else (time_direct, time_cogplan)
                for run in order:
                    if run is time_cogplan:
                        seconds, length, failure, validate_s = time_cogplan(case, engine, limit, problem)
                        ours.append(seconds)
                        checking.extend([validate_s] if validate_s is not None else [])
                        note = note or (failure and f"cogplan: {failure}")
                    else:
                        seconds, direct_length, failure = time_direct(case, engine, limit)
                        bare.append(seconds)
                        note = note or (failure and f"direct: {failure}")
                if length is None or direct_length is None:
                    break
            solved = length is not None and direct_length is not None
            cogplan_s, direct_s = statistics.median(ours), statistics.median(bare)
            rows.append({
                "domain": case.domain, "problem": case.problem, "engine": engine,
                "cogplan_s": round(cogplan_s, 4), "direct_s": round(direct_s, 4), "read_s": round(read_s, 4),
                "validate_s": round(statistics.median(checking), 4) if checking else None,
                "ratio": round(cogplan_s / direct_s, 3) if solved and direct_s > 0 else None,
                "cogplan_length": length, "direct_length": direct_length, "note": note,
            })
    ratios = [row["ratio"] for row in rows if row["ratio"] is not None]
    per_engine = {}
    for engine in engines:
        mine = [row["ratio"] for row in rows if row["engine"] == engine and row["ratio"] is not None]
        per_engine[engine] = round(statistics.median(mine), 3) if mine else None
    return {
        "what": "seconds to a plan: cogplan in-process from the problem in memory (checking, compiling, planning, "
                "validating) against the bare engine on the PDDL files (its own reading included); ratio = "
                "cogplan_s / direct_s; validate_s is the part of cogplan_s the plan validator took; read_s is "
                "unified-planning's PDDLReader on the same files, not in cogplan_s",
        "repeats": repeats, "limit_s": limit, "problems": rows,
        "median_ratio": round(statistics.median(ratios), 3) if ratios else None,
        "median_ratio_per_engine": per_engine, "compared": len(ratios),
    }


# --- plan quality ---------------------------------------------------------------------------


def bench_optimality(problems: Sequence[BenchProblem], expected: dict, limit: float = LIMIT_S,
                     progress: Progress = lambda message: None) -> dict:
    """`--planner auto` on each problem: its plan length against expected.csv's optimal length."""
    from cogplan.planning import load_pddl_problem, solve_problem

    rows = []
    for number, case in enumerate(problems, start=1):
        progress(f"[{number}/{len(problems)}] {case.domain}/{case.problem} with auto")
        known = expected.get((case.domain, case.problem), {})
        optimal = known.get("optimal_length", "-")
        started = time.perf_counter()
        try:
            result = solve_problem(load_pddl_problem(case.domain_file, case.problem_file), "auto", limit)
            length, engine, proven, failure = len(result.actions), result.planner, result.optimal, None
        except CogplanError as error:
            length, engine, proven, failure = None, None, False, error.kind
        rows.append({
            "domain": case.domain, "problem": case.problem, "auto_length": length, "engine": engine,
            "proven_optimal": proven, "optimal_length": None if optimal in ("-", "") else int(optimal),
            "fd_plan_length": int(known["fd_plan_length"]) if known.get("fd_plan_length") else None,
            "seconds": round(time.perf_counter() - started, 3), "error": failure,
        })
    known_rows = [row for row in rows if row["optimal_length"] is not None]
    return {
        "what": "--planner auto against the optimal plan lengths of expected.csv",
        "limit_s": limit, "problems": rows,
        "with_known_optimum": len(known_rows),
        "optimal_where_known": sum(1 for row in known_rows if row["auto_length"] == row["optimal_length"]),
        "proven_optimal": sum(1 for row in rows if row["proven_optimal"]),
    }


def describe_engines(result: dict) -> str:
    lines = [f"{'problem':<22} {'engine':<14} {'cogplan s':>10} {'of it, validating':>17} {'direct s':>9} {'ratio':>6}  note"]
    for row in result["problems"]:
        ratio = "-" if row["ratio"] is None else f"{row['ratio']:.2f}"
        checking = "-" if row.get("validate_s") is None else f"{row['validate_s']:.3f}"
        lines.append(f"{row['domain'] + '/' + row['problem']:<22} {row['engine']:<14} {row['cogplan_s']:>10.3f} "
                     f"{checking:>17} {row['direct_s']:>9.3f} {ratio:>6}  {row['note'] or ''}")
    lines.append(f"median ratio: {result['median_ratio']} over {result['compared']} problem runs; "
                 f"per engine: {result['median_ratio_per_engine']}")
    return "\n".join(lines)


def describe_optimality(result: dict) -> str:
    lines = [f"{'problem':<22} {'auto':>5} {'optimal':>8} {'FD':>4}  engine"]
    for row in result["problems"]:
        def cell(value):
            return "-" if value is None else str(value)
        mark = " proven" if row["proven_optimal"] else ""
        lines.append(f"{row['domain'] + '/' + row['problem']:<22} {cell(row['auto_length']):>5} "
                     f"{cell(row['optimal_length']):>8} {cell(row['fd_plan_length']):>4}  {row['engine'] or row['error']}{mark}")
    lines.append(f"optimal where the optimum is known: {result['optimal_where_known']}/{result['with_known_optimum']}; "
                 f"proven optimal: {result['proven_optimal']}/{len(result['problems'])}")
    return "\n".join(lines)
