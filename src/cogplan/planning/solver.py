"""The planning layer's entry: a validated plan for a scene's goals (`plan_for_goals`), or for a problem (`solve_problem`)."""

from __future__ import annotations

import time
from typing import Sequence

from unified_planning.model import Problem

from cogplan.errors import Unsolvable, UsageError
from cogplan.planning.choices import cheapest, expand_choices
from cogplan.planning.environment import AUTO, PLANNING_LOCK, available_planners
from cogplan.planning.memo import remembered
from cogplan.planning.oneshot import PlanResult, solve_with
from cogplan.planning.portfolio import OPTIMAL_BUDGET_S, solve_auto
from cogplan.planning.problem import build_problem
from cogplan.planning.relevance import domain_shape, relevance
from cogplan.planning.validation import unreachable_goals
from cogplan.world import AnyOf, Goal, Scene, WorldState

DEFAULT_PLANNER = AUTO
DEFAULT_TIMEOUT_S = 60.0


def plan_for_goals(
    scene: Scene,
    state: WorldState,
    goals: Sequence[Goal],
    planner: str = DEFAULT_PLANNER,
    timeout: float = DEFAULT_TIMEOUT_S,
    prune: bool = True,
) -> PlanResult:
    """A validated plan reaching `goals` from `state` (see _plan_for_goals); remembered within plans_remembered()."""
    def plan() -> PlanResult:
        with PLANNING_LOCK:
            return _plan_for_goals(scene, state, goals, planner, timeout, prune)

    return remembered(scene, (state.facts, tuple(goals), planner, prune), plan)


def _plan_for_goals(
    scene: Scene, state: WorldState, goals: Sequence[Goal], planner: str, timeout: float, prune: bool
) -> PlanResult:
    """A validated plan reaching `goals` from `state`; names the goal atom that cannot be reached.

    With `prune`, objects that cannot matter to the goals are left out of the problem first
    (see relevance.py); the plan is valid in the full problem either way. An AnyOf goal ("a cup
    in the sink") is met by its cheapest option: each choice is planned and the shortest plan
    wins (the first in order on a tie), which measured faster than one optimal search over the
    disjunction; with too many choices the disjunction goes to the planner as it is.
    """
    if state.holds_all(goals):
        return PlanResult((), planner, "ALREADY_TRUE", 0.0, "VALID", optimal=True)
    if any(isinstance(goal, AnyOf) for goal in goals):
        choices = expand_choices(goals)
        if choices is not None:
            def plan(chosen, remaining: float) -> PlanResult:
                return plan_for_goals(scene, state, chosen, planner, remaining, prune)

            return cheapest(choices, plan, timeout, planner)
    return _solve_goals(scene, state, goals, planner, timeout, prune, time.monotonic())


def _solve_goals(scene: Scene, state: WorldState, goals: Sequence[Goal], planner: str, timeout: float, prune: bool,
                 started: float) -> PlanResult:
    """The goals planned in the pruned problem, else in the full one; an unreachable goal is named."""
    if prune:
        needed = relevance(domain_shape(scene), scene, state, goals)
        if len(needed.objects) < len(scene.objects) or len(needed.actions) < len(domain_shape(scene).actions):
            pruned = build_problem(scene, state, goals, objects=needed.objects, actions=needed.actions)
            try:
                return solve_problem(pruned, planner, timeout, started=started)
            except Unsolvable:
                pass  # the pruned problem lost a way the full one has: plan in full
    problem = build_problem(scene, state, goals)
    try:
        return solve_problem(problem, planner, timeout, started=started)
    except Unsolvable:
        # Both engines give up at once on a goal unreachable even ignoring deletes; name it.
        unreachable = unreachable_goals(problem, [g for g in goals if not isinstance(g, AnyOf)])
        if unreachable:
            names = " and ".join(map(str, unreachable))
            raise Unsolvable(f"no plan reaches {names} from the current state", [str(a) for a in unreachable]) from None
        together = " and ".join(map(str, state.unmet(goals)))
        raise Unsolvable(
            f"each goal can be reached alone, but not all at once: {together}", [str(a) for a in state.unmet(goals)]
        ) from None


def solve_problem(
    problem: Problem, planner: str = DEFAULT_PLANNER, timeout: float = DEFAULT_TIMEOUT_S, started: float | None = None,
    optimal_budget: float = OPTIMAL_BUDGET_S,
) -> PlanResult:
    """Solve with engine `planner` (or `auto`) within `timeout` seconds, then validate the plan.

    The limit runs from `started` (a time.monotonic() reading) when given, else from now.
    `auto` gives an optimal plan when an optimal engine proves one within `optimal_budget`
    seconds (and half the limit), else the plan of a satisficing engine; `optimal` says which.
    """
    if timeout <= 0:
        raise UsageError("the time limit must be positive")
    with PLANNING_LOCK:
        started = time.monotonic() if started is None else started
        if planner == AUTO:
            return solve_auto(problem, timeout, started, optimal_budget)
        return solve_with(problem, planner, timeout, started)


def action_parameters(scene: Scene) -> dict[str, tuple[str, ...]]:
    """Each action of the scene's domain and its PDDL parameter names, without the ``?``: ``pick`` → ``(o, s)``."""
    return {action.name: action.parameters for action in domain_shape(scene).actions}


def warm_up(scene: Scene) -> None:
    """Do now what the first plan for `scene` would do first: load unified-planning and the installed
    engines, and read the scene's domain."""
    domain_shape(scene)
    available_planners()
