"""Batch evaluation: every description of every task understood, planned and run on a backend.

Each task's scene is written from the task without its ``goal`` and ``id`` (scenes.py), in a
worker process; each distinct description of the task is run there with cogplan's pipeline,
an ambiguous reference answered by the chooser `choose` names (``nearest``: the cheapest
plan; ``ask``: none, so it is an ``ambiguous_reference`` error). The parent scores each
result with the task's goal (goals.py) when it has one, appends it to the results file as
it comes, and sums the results up per task type. On the ``pybullet`` backend each room is laid
out (world/layout.py) and the task carried out in physics, `seed` seeding each run's simulation;
the final state scored is the one the physics shows.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib.metadata
import json
import multiprocessing
import os
import platform
import statistics
import tempfile
import time
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Mapping, Sequence

from cogplan.alfred.goals import TASK_TYPES, achieved, achieved_strict
from cogplan.alfred.scenes import catalog_path, load_catalog, scene_tables, scene_text
from cogplan.cluster import LOCAL
from cogplan.errors import CogplanError, InternalError, UsageError

CHOOSE_MODES = ("ask", "nearest")
DEFAULT_TIMEOUT_S = 20.0  # per planning call, so that one slow description does not stall the run


@dataclass(frozen=True)
class EvalOptions:
    planner: str = "auto"
    timeout: float = DEFAULT_TIMEOUT_S
    choose: str = "nearest"
    retries: int = 3
    max_replans: int = 3
    nlu: str = "spacy"  # the reader (cogplan.session.understand): spacy, llm or auto
    backend: str = "symbolic"  # or pybullet: the task carried out in physics
    seed: int = 0  # the physics' seed (item start jitter, faults)


def default_workers() -> int:
    return max(1, min(2, multiprocessing.cpu_count()))


def distinct(descriptions: Iterable[str]) -> list[str]:
    """A task's descriptions without repeats, in their order (a repeat is scored once)."""
    return list(dict.fromkeys(descriptions))


# --- in a worker -----------------------------------------------------------------------------


def run_task(job: Mapping[str, Any], options: EvalOptions) -> list[dict]:
    """The result of each description of one task (a job holds the task without goal and id)."""
    from cogplan.world import load_scene

    with tempfile.TemporaryDirectory(prefix="cogplan-alfred-") as folder:
        path = Path(folder) / f"task{job['index']}.toml"
        try:
            path.write_text(scene_text(scene_tables(job["task"], load_catalog(), name=path.stem)))
            scene = load_scene(path)
        except CogplanError as error:
            return [_failed(job, text, error) for text in job["descriptions"]]
        return [run_description(job, text, scene, options) for text in job["descriptions"]]


def run_description(job: Mapping[str, Any], text: str, scene, options: EvalOptions) -> dict:
    from cogplan.session import RunConfig, run_once
    from cogplan.session.choosing import nearest_chooser

    started = time.monotonic()
    chooser = nearest_chooser(text, scene, options.planner, options.timeout) if options.choose == "nearest" else None
    config = RunConfig(backend=options.backend, planner=options.planner, timeout=options.timeout,
                       retries=options.retries, max_replans=options.max_replans, seed=options.seed, reader=options.nlu,
                       keep_records=False)  # the results file is the record
    try:
        outcome = run_once(text, config, scene, choose=chooser, front_end="alfred")
    except CogplanError as error:  # the session could not be made (a room the physics cannot lay out)
        return _failed(job, text, error, chooser, started)
    if not outcome.understood or isinstance(outcome.error, InternalError):
        return _failed(job, text, outcome.error, chooser, started)
    report = outcome.report
    ran = report.final_state is not None and (bool(report.executed) or report.error is None)
    return {
        "index": job["index"],
        "description": text,
        "success": bool(report.success),
        "goals": outcome.understanding.goals.as_strings(),
        "plan": list(report.executed),
        "plans": list(report.plans),
        "steps": list(report.steps),  # every step begun and what became of it, up to the end or the stop
        "final_state": report.final_state.sorted_strings() if ran else [],
        "error": _error_json(report.error),
        "chosen": [choice.to_json() for choice in chooser.choices] if chooser else [],
        "replans": report.replans,
        "wall_time_s": round(time.monotonic() - started, 3),
        "backend": options.backend,
        **{k: outcome.figures[k] for k in ("sim_time_s", "physics_wall_time_s") if k in outcome.figures},
        **outcome.understanding.reader_fields(),
    }


def _failed(job, text: str, error: CogplanError, chooser=None, started: float | None = None) -> dict:
    return {
        "index": job["index"], "description": text, "success": False, "goals": [], "plan": [], "plans": [], "steps": [],
        "final_state": [], "error": _error_json(error), "chosen": [choice.to_json() for choice in chooser.choices] if chooser else [],
        "replans": 0, "wall_time_s": round(time.monotonic() - started, 3) if started else 0.0,
        "reader": "spacy", **({"reader_note": error.reader_note} if error.reader_note else {}),
    }


def _error_json(error: CogplanError | None) -> dict | None:
    if error is None:
        return None
    payload = error.to_json()
    return {"kind": payload["kind"], "message": payload["message"], **({"candidates": payload["candidates"]}
                                                                        if payload["candidates"] else {})}


def run_task_or_report(job: Mapping[str, Any], options: EvalOptions) -> list[dict]:
    """run_task's results; a bug that got past a description is each description's internal error."""
    try:
        return run_task(job, options)
    except KeyboardInterrupt:
        raise
    except BaseException as exc:  # noqa: BLE001 - SystemExit too: a library's sys.exit must not end the worker
        lost = InternalError(f"internal error: {type(exc).__name__}: {exc}")
        return [_failed(job, text, lost) for text in job["descriptions"]]


def run_cluster_task(payload: Mapping[str, Any]) -> list[dict]:
    """One task on a Ray worker: the payload holds the job, the options and the parent's domain fingerprint."""
    if payload["domain"] != domain_fingerprint():
        raise UsageError(f"the Ray worker on {platform.node()} reads other household domain files than this "
                         "machine: install the same cogplan on every node, and set COGPLAN_DOMAINS alike or nowhere")
    return run_task_or_report(payload["job"], payload["options"])


@functools.lru_cache(maxsize=1)
def domain_fingerprint() -> str:
    """A digest of cogplan's version and the household domain's files (its PDDL, words and catalogs) as found here."""
    digest = hashlib.sha256(importlib.metadata.version("cogplan").encode())
    for path in sorted(catalog_path().parent.glob("*.*")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


# --- in the parent ---------------------------------------------------------------------------


def make_jobs(tasks: Sequence[Mapping[str, Any]]) -> list[dict]:
    """What a worker is given of each task: its room and objects and its descriptions, no goal, no id."""
    jobs = []
    for index, task in enumerate(tasks):
        seen = {key: task[key] for key in ("room", "floorplan", "receptacles", "items") if key in task}
        jobs.append({"index": index, "task": seen, "descriptions": distinct(task["descriptions"])})
    return jobs


def _task_results(jobs: list[dict], options: EvalOptions, workers: int | None,
                  cluster: str | None = None) -> Iterator[list[dict]]:
    """Each task's results as soon as a worker finishes it; workers are ended when this ends. On a
    Ray `cluster` each task is a Ray task (`workers`: the CPUs of a ``local`` one, the cores by default)."""
    if cluster is not None:
        from cogplan.cluster import run_on_cluster

        payloads = [{"job": job, "options": options, "domain": domain_fingerprint()} for job in jobs]
        for _, batch in run_on_cluster(run_cluster_task, payloads, cluster, num_cpus=workers, lost=_lost):
            yield batch
        return
    workers = workers or default_workers()
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            yield run_task(job, options)
        return
    from cogplan.pool import run_specs

    payloads = [{"job": job, "options": options, "domain": domain_fingerprint()} for job in jobs]
    for _, batch in run_specs(run_cluster_task, payloads, workers, _lost):
        yield batch


def _lost(payload: Mapping[str, Any], reason: str) -> list[dict]:
    """Each description's internal error, for a task whose worker (a process, or a Ray worker) kept dying."""
    job = payload["job"]
    lost = InternalError(f"this task gave no result: {reason}")
    return [_failed(job, text, lost) for text in job["descriptions"]]


@dataclass
class EvalRun:
    results: list[dict]
    wall_time_s: float
    workers: int | None  # None: as many as the Ray cluster has CPUs
    tasks: int
    cluster: str | None = None  # the Ray cluster's address when the tasks ran on one


def check_options(options: EvalOptions) -> None:
    """A UsageError for options no run can take, before any work: an unknown chooser or reader, and on
    the physics a missing or malformed physical catalog (which every room's layout needs)."""
    from cogplan.language import READERS

    if options.choose not in CHOOSE_MODES:
        raise UsageError(f"--choose takes {' or '.join(CHOOSE_MODES)}, not {options.choose!r}")
    if options.nlu not in READERS:
        raise UsageError(f"--nlu takes {', '.join(READERS)}, not {options.nlu!r}")
    if options.backend == "pybullet":
        from cogplan.world.layout import load_catalog as load_physical_catalog

        load_catalog(), load_physical_catalog(catalog_path().parent)


def evaluate(
    tasks: Sequence[Mapping[str, Any]],
    options: EvalOptions = EvalOptions(),
    workers: int | None = None,
    output: str | Path | None = None,
    on_result: Callable[[dict, int, int], None] | None = None,
    cluster: str | None = None,
) -> EvalRun:
    """Run every distinct description of `tasks`; each result is scored and appended to `output` as it comes.

    `on_result(result, done, total)` is called after each description's result (for a progress bar).
    With `cluster` (cogplan.cluster's address: ``local``, ``auto``, ``ray://HOST:PORT``) each task is
    a Ray task; the results are the same as in local worker processes.
    """
    check_options(options)
    if cluster is None:
        workers = workers or default_workers()
    elif cluster == LOCAL:
        workers = workers or os.cpu_count()
    started = time.monotonic()
    jobs = make_jobs(tasks)
    total = sum(len(job["descriptions"]) for job in jobs)
    results: list[dict] = []
    sink = _open_output(output)
    try:
        # closing: on Ctrl-C the workers or Ray tasks are ended now, not when the traceback is let go
        with contextlib.closing(_task_results(jobs, options, workers, cluster)) as batches:
            for batch in batches:
                for raw in batch:
                    result = score_result(tasks[raw.pop("index")], raw)
                    results.append(result)
                    if sink is not None:
                        sink.write(json.dumps(result) + "\n")
                        sink.flush()
                    if on_result is not None:
                        on_result(result, len(results), total)
    finally:
        if sink is not None:
            sink.close()
    return EvalRun(results, time.monotonic() - started, workers, len(tasks), cluster)


def _open_output(output: str | Path | None):
    if output is None:
        return None
    try:
        return open(output, "w", encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"cannot write results to {output}: {exc.strerror}") from exc


def score_result(task: Mapping[str, Any], raw: dict) -> dict:
    """The result line: the task's id first, its type and the verdicts when the task has a goal."""
    result = {"id": task["id"], **raw}
    goal = task.get("goal")
    if goal is not None and goal.get("task_type") in TASK_TYPES:
        result["task_type"] = goal["task_type"]
        result["achieved"] = achieved(task, raw["final_state"])
        result["achieved_strict"] = result["achieved"] and achieved_strict(task, raw["final_state"])
    return result


# --- the summary -----------------------------------------------------------------------------


def summarize(run: EvalRun, options: EvalOptions = EvalOptions()) -> dict:
    """Share achieved per task type (lenient, strict), the count of each error kind, time and workers."""
    per_type: dict[str, dict] = {}
    errors: Counter = Counter()
    misses: Counter = Counter()
    readers: Counter = Counter()
    unscored = 0
    for result in run.results:
        readers[result.get("reader", "spacy")] += 1
        kind = (result.get("error") or {}).get("kind")
        if kind:
            errors[kind] += 1
        if "task_type" not in result:
            unscored += 1
            continue
        row = per_type.setdefault(result["task_type"], {"descriptions": 0, "achieved": 0, "strict": 0})
        row["descriptions"] += 1
        row["achieved"] += result["achieved"]
        row["strict"] += result["achieved_strict"]
        if not result["achieved"]:
            misses[kind or "wrong_goal"] += 1
    for row in per_type.values():
        row["lenient_share"] = round(row["achieved"] / row["descriptions"], 4)
        row["strict_share"] = round(row["strict"] / row["descriptions"], 4)
    scored = sum(row["descriptions"] for row in per_type.values())
    total = len(run.results)
    return {
        "tasks": run.tasks,
        "descriptions": total,
        "scored": scored,
        "unscored": unscored,
        "per_type": dict(sorted(per_type.items())),
        "lenient": round(sum(r["achieved"] for r in per_type.values()) / scored, 4) if scored else None,
        "strict": round(sum(r["strict"] for r in per_type.values()) / scored, 4) if scored else None,
        "succeeded": sum(bool(r.get("success")) for r in run.results),
        "errors": dict(errors.most_common()),
        "misses": dict(misses.most_common()),
        "nearest_choices": sum(bool(r.get("chosen")) for r in run.results),
        "readers": dict(readers.most_common()),
        "reader_notes": sum(bool(r.get("reader_note")) for r in run.results),
        "wall_time_s": round(run.wall_time_s, 1),
        "wall_time_per_description_s": round(statistics.median(r.get("wall_time_s", 0.0) for r in run.results), 2)
        if run.results else None,
        **_physics_figures(run.results),
        "workers": run.workers,
        "cluster": run.cluster,
        "options": asdict(options),
        "note": (f"{unscored} description(s) of tasks without a goal could not be scored" if unscored else None),
    }


def _physics_figures(results: Sequence[Mapping[str, Any]]) -> dict:
    """Simulated time and the median ratio of simulated to physics wall time, for physics runs."""
    timed = [r for r in results if r.get("physics_wall_time_s")]
    if not timed:
        return {}
    return {
        "sim_time_s": round(sum(r["sim_time_s"] for r in timed), 1),
        "physics_wall_time_s": round(sum(r["physics_wall_time_s"] for r in timed), 1),
        "median_physics_ratio": round(statistics.median(r["sim_time_s"] / r["physics_wall_time_s"] for r in timed), 1),
    }


def describe_summary(summary: Mapping[str, Any]) -> str:
    """The summary as a few lines of text, one row per task type."""
    lines = []
    for task_type, row in summary["per_type"].items():
        lines.append(f"  {task_type:36s} {row['achieved']:4d}/{row['descriptions']:<4d} "
                     f"{row['lenient_share']:6.1%}  strict {row['strict_share']:6.1%}")
    if summary["scored"]:
        lines.append(f"alfred: {summary['scored']} descriptions scored: {summary['lenient']:.1%} lenient, "
                     f"{summary['strict']:.1%} strict")
    if summary["note"]:
        lines.append(f"note: {summary['note']}")
    lines.append(f"cogplan reported success on {summary['succeeded']} of {summary['descriptions']} descriptions "
                 f"of {summary['tasks']} tasks; nearest chose for {summary['nearest_choices']}")
    lines.append("goals read by: " + (", ".join(f"{k} {n}" for k, n in summary["readers"].items()) or "none")
                 + (f"; the model's goals not used for {summary['reader_notes']}" if summary["reader_notes"] else ""))
    lines.append("errors by kind: " + (", ".join(f"{k} {n}" for k, n in summary["errors"].items()) or "none"))
    if summary["misses"]:
        lines.append("misses by kind: " + ", ".join(f"{k} {n}" for k, n in summary["misses"].items()))
    if summary.get("cluster"):
        cpus = f", {summary['workers']} CPU(s)" if summary["workers"] else ""
        lines.append(f"time: {summary['wall_time_s']:.1f} s on the Ray cluster {summary['cluster']}{cpus}")
    else:
        lines.append(f"time: {summary['wall_time_s']:.1f} s with {summary['workers']} worker(s)")
    if summary.get("median_physics_ratio"):
        lines.append(f"physics: {summary['sim_time_s']:.0f} s simulated in {summary['physics_wall_time_s']:.0f} s of "
                     f"stepping, median {summary['median_physics_ratio']}x real time")
    return "\n".join(lines)
