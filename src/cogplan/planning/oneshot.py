"""One engine's plan: the problem fitted to the engine, the engine run once within the time limit, its plan read back and validated."""

from __future__ import annotations

import contextlib
import functools
import io
import os
import signal
import time
import warnings
from dataclasses import dataclass

from unified_planning.engines import PlanGenerationResultStatus
from unified_planning.engines.results import POSITIVE_OUTCOMES
from unified_planning.model import Problem
from unified_planning.plans import ActionInstance, SequentialPlan
from unified_planning.shortcuts import OneshotPlanner

from cogplan.errors import PlannerError, PlanningTimeout, Unsolvable
from cogplan.planning.deadlines import deadline, in_child, scratch_directory
from cogplan.planning.fitting import fit_to_engine
from cogplan.planning.problem import ground_action
from cogplan.planning.validation import validate_plan
from cogplan.world import GroundAction

_UNSOLVABLE = (PlanGenerationResultStatus.UNSOLVABLE_PROVEN, PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY)
# Engines written in Python, which an alarm signal can stop mid-search (see answer_within).
_ALARM_STOPPABLE = frozenset({"pyperplan", "pyperplan-opt"})
# Engines unified-planning runs as a program of their own and kills at the time limit; they
# write scratch files (Fast Downward's output.sas) into the working directory.
_OWN_PROCESS = frozenset({"fast-downward", "fast-downward-opt"})


@dataclass(frozen=True)
class PlanResult:
    """A validated plan: its steps as ground actions, and how it was found."""

    actions: tuple[GroundAction, ...]
    planner: str
    status: str
    planning_time_s: float
    validation: str
    optimal: bool = False  # proven shortest by an optimal search
    validation_time_s: float = 0.0  # the plan validator's, after planning_time_s

    def as_strings(self) -> list[str]:
        return [str(action) for action in self.actions]


def solve_with(problem: Problem, planner: str, timeout: float, started: float, settings: dict | None = None
               ) -> PlanResult:
    """Engine `planner`'s plan, validated, within `timeout` seconds of `started` (a time.monotonic()
    reading); `settings` are the engine's own parameters."""
    engine_problem, back = fit_to_engine(problem, planner)
    remaining = max(timeout - (time.monotonic() - started), 0.1)  # compiling counts against the limit
    status, steps, log = answer_within(engine_problem, planner, remaining, settings or {})
    elapsed = time.monotonic() - started
    status_enum = PlanGenerationResultStatus[status] if status != "TIMEOUT" else PlanGenerationResultStatus.TIMEOUT
    if status_enum is PlanGenerationResultStatus.TIMEOUT:
        raise PlanningTimeout(f"{planner} found no plan within {timeout:g} s; raise --timeout or try --planner fast-downward")
    if status_enum in _UNSOLVABLE:
        raise Unsolvable(f"{planner} found that no plan reaches the goal")
    if status_enum not in POSITIVE_OUTCOMES:
        raise PlannerError(f"{planner} failed ({status}) without a plan{': ' + log if log else ''}")
    plan = SequentialPlan([
        ActionInstance(engine_problem.action(name), [engine_problem.object(arg) for arg in args]) for name, args in steps
    ])
    if back is not None:
        plan = plan.replace_action_instances(back)
    checked = time.monotonic()
    validation = validate_plan(problem, plan, planner)
    optimal = status_enum is PlanGenerationResultStatus.SOLVED_OPTIMALLY
    return PlanResult(tuple(ground_action(step) for step in plan.actions), planner, status,
                      elapsed, validation, optimal, time.monotonic() - checked)


def answer_within(problem: Problem, planner: str, timeout: float, settings: dict) -> tuple[str, list, str]:
    """The engine's answer as (status name, steps, log), or TIMEOUT once `timeout` seconds pass.

    Pure-Python engines run here, stopped at the limit by `deadline`, and engines that are
    programs of their own run here in a private working directory; a forked child would cost
    more than planning a pruned household problem. Anything else runs in a child process,
    killed at the limit.
    """
    try:
        if planner in _ALARM_STOPPABLE:
            with deadline(timeout), contextlib.redirect_stdout(io.StringIO()):  # stdout may be JSON
                return _engine_answer(problem, planner, timeout, settings)
        if planner in _OWN_PROCESS:
            with scratch_directory():
                return _engine_answer(problem, planner, timeout, settings)
        return in_child(functools.partial(_engine_answer, problem, planner, timeout, settings), timeout, planner)
    except PlanningTimeout:
        return "TIMEOUT", [], ""


def _engine_answer(problem: Problem, planner: str, timeout: float, settings: dict) -> tuple[str, list, str]:
    """Run the engine once: (status name, steps as (action, argument names), log); engine failures
    come back as INTERNAL_ERROR with the exception's text."""
    try:
        with OneshotPlanner(name=planner, params=settings or None) as engine:
            engine.skip_checks = True  # fit_to_engine brought the problem into the engine's kind
            try:
                with warnings.catch_warnings():
                    # Engines that ignore the limit say so; the caller stops them at the limit anyway.
                    warnings.simplefilter("ignore")
                    result = engine.solve(problem, timeout=timeout)
            except BaseException:
                _stop_engine_program(engine)  # Ctrl-C or the alarm: the engine's program must not run on
                raise
    except Exception as exc:  # reported to the caller as an engine failure
        return "INTERNAL_ERROR", [], f"{type(exc).__name__}: {exc}"
    steps = [] if result.plan is None else [
        (step.action.name, [arg.object().name for arg in step.actual_parameters]) for step in result.plan.actions
    ]
    log = "; ".join(message.message for message in result.log_messages or [])[:500]
    return result.status.name, steps, log


def _stop_engine_program(engine) -> None:
    """Kill the program an engine started (unified-planning keeps it as `_process`), with its own children."""
    process = getattr(engine, "_process", None)
    if process is not None and process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGKILL)  # it runs in a session of its own
        except (ProcessLookupError, PermissionError):
            process.kill()
        process.wait()
