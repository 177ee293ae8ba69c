"""Planning: builds unified-planning problems from world states, solves them with any installed engine and validates the plans.

Names map one to one: a scene object is a UP object of the same name, an atom
``(on red_cup table)`` is the fluent ``on`` applied to those objects, and a plan step
comes back as a `GroundAction` with the action's conditions and effects substituted.

The package may import `cogplan.world`, `cogplan.errors` and `cogplan.caching`, nothing else of cogplan; it is
the only one that imports unified_planning. `environment` comes first: it defers ConfigSpace
before unified-planning is imported.
"""

from cogplan.planning.environment import AUTO, available_planners, planning_environment  # first: see above
from cogplan.planning.blocking import Blocking, blocking_changes, place_predicates
from cogplan.planning.choices import expand_choices, settle_choices
from cogplan.planning.deadlines import deadline
from cogplan.planning.memo import plans_remembered
from cogplan.planning.oneshot import PlanResult
from cogplan.planning.problem import build_problem, load_pddl_problem, write_pddl
from cogplan.planning.relevance import domain_shape, relevant_objects
from cogplan.planning.solver import (
    DEFAULT_PLANNER,
    DEFAULT_TIMEOUT_S,
    action_parameters,
    plan_for_goals,
    solve_problem,
    warm_up,
)
from cogplan.planning.validation import unreachable_goals, validate_plan

__all__ = [
    "AUTO",
    "Blocking",
    "DEFAULT_PLANNER",
    "DEFAULT_TIMEOUT_S",
    "PlanResult",
    "action_parameters",
    "available_planners",
    "blocking_changes",
    "build_problem",
    "deadline",
    "domain_shape",
    "expand_choices",
    "load_pddl_problem",
    "place_predicates",
    "plan_for_goals",
    "planning_environment",
    "plans_remembered",
    "relevant_objects",
    "settle_choices",
    "solve_problem",
    "unreachable_goals",
    "validate_plan",
    "warm_up",
    "write_pddl",
]
