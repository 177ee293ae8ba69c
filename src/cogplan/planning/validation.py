"""Checks by unified-planning's own tools: a plan validated against its problem, and the goals no plan can reach."""

from __future__ import annotations

import logging
from typing import Sequence

from unified_planning.engines import CompilationKind, ValidationResultStatus
from unified_planning.model import Problem
from unified_planning.plans import SequentialPlan
from unified_planning.shortcuts import Compiler, PlanValidator

from cogplan.errors import PlannerError
from cogplan.planning.problem import goal_expression
from cogplan.world import Atom


def validate_plan(problem: Problem, plan: SequentialPlan, planner: str) -> str:
    """The validator's verdict on `plan` (``VALID``); a PlannerError naming `planner` when it refuses the plan."""
    with PlanValidator(name="sequential_plan_validator") as validator:
        validator.skip_checks = True  # it takes any sequential plan of a classical problem
        result = validator.validate(problem, plan)
    if result.status is not ValidationResultStatus.VALID:
        reason = getattr(result, "reason", None) or getattr(result, "inapplicable_action", None) or ""
        raise PlannerError(f"the plan from {planner} does not validate ({result.status.name}) {reason}".strip())
    return result.status.name


def unreachable_goals(problem: Problem, goals: Sequence[Atom]) -> list[Atom]:
    """Goal literals that no sequence of actions can make true, even ignoring deletes.

    Fast Downward's reachability grounder keeps only the actions reachable in the delete
    relaxation, so an atom no kept action adds (and the initial state lacks) is unreachable.
    """
    try:
        with Compiler(name="fast-downward-reachability-grounder") as grounder:
            grounded = grounder.compile(problem, CompilationKind.GROUNDING).problem
    except Exception as exc:  # without the grounder the planner's own verdict stands
        logging.getLogger(__name__).debug("reachability grounder unavailable: %s", exc)
        return []
    added: set[str] = set()
    deleted: set[str] = set()
    for action in grounded.actions:
        for effect in action.effects:
            (added if effect.value.is_true() else deleted).add(str(effect.fluent))
    initial = {str(fluent) for fluent, value in problem.initial_values.items() if value.is_true()}
    unreachable = []
    for atom in goals:
        key = str(goal_expression(problem, atom.positive))
        if atom.negated and key in initial and key not in deleted:
            unreachable.append(atom)
        elif not atom.negated and key not in initial and key not in added:
            unreachable.append(atom)
    return unreachable
