"""The `auto` planner: optimal engines first, within a budget, then a satisficing one with what is left of the limit."""

from __future__ import annotations

import dataclasses
import time

from unified_planning.model import Problem
from unified_planning.model.metrics import MinimizeSequentialPlanLength

from cogplan.errors import PlannerError, PlanningTimeout, UsageError
from cogplan.planning.built import finished
from cogplan.planning.environment import available_planners
from cogplan.planning.oneshot import PlanResult, solve_with

# `auto` tries optimal engines first, within OPTIMAL_BUDGET_S of the time limit (at most half
# of it): pyperplan's breadth-first search runs in this process and settles a pruned household
# problem in milliseconds (every step costs one, so the first plan it finds is a shortest; it
# measured faster there than pyperplan's A* with LM-cut, whose heuristic costs more per state
# than it saves), so it gets a short first try; Fast Downward's A* with LM-cut starts a
# separate program but searches far faster, and gets the rest of the budget. Then a
# satisficing engine has what is left of the limit.
# 8 s: Fast Downward's optimal search settles the mid-sized IPC problems (depot p03, p05) in about
# 5 s on a 2-core machine; a command's own problems take milliseconds.
OPTIMAL_BUDGET_S = 8.0
# (engine, its settings, seconds at most; None: the rest of the budget)
_OPTIMAL_PORTFOLIO = (("pyperplan-opt", {"search": "bfs"}, 0.5), ("fast-downward-opt", {}, None))
_SATISFICING_FALLBACK = ("fast-downward", "pyperplan")


def solve_auto(problem: Problem, timeout: float, started: float, optimal_budget: float = OPTIMAL_BUDGET_S
               ) -> PlanResult:
    """An optimal plan when an optimal engine proves one within `optimal_budget` seconds (and half
    of `timeout`), else a satisficing engine's; the limit runs from `started` (time.monotonic())."""
    installed = set(available_planners())
    measured = _with_length_metric(problem)  # without a metric, engines never report an optimal plan
    budget_ends = started + min(optimal_budget, timeout / 2)
    for engine, settings, cap in _OPTIMAL_PORTFOLIO:
        left = budget_ends - time.monotonic()
        if engine not in installed or left <= 0.05:
            continue
        try:
            result = solve_with(measured, engine, left if cap is None else min(left, cap), time.monotonic(), settings)
            return dataclasses.replace(result, planning_time_s=time.monotonic() - started)
        except (PlanningTimeout, PlannerError):
            continue  # the next engine, or a satisficing one, may still find a plan
    engine = next((name for name in _SATISFICING_FALLBACK if name in installed), None)
    if engine is None:
        raise UsageError(f"--planner auto needs one of {', '.join(_SATISFICING_FALLBACK)} installed")
    try:
        result = solve_with(measured, engine, timeout - (time.monotonic() - started), time.monotonic())
        return dataclasses.replace(result, planning_time_s=time.monotonic() - started)  # every attempt counts
    except PlanningTimeout:
        raise PlanningTimeout(f"no engine found a plan within {timeout:g} s; raise --timeout") from None


def _with_length_metric(problem: Problem) -> Problem:
    if problem.quality_metrics:
        return problem
    measured = problem.clone()
    measured.add_quality_metric(MinimizeSequentialPlanLength())
    return finished(measured)
