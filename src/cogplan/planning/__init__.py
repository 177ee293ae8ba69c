"""Planning: builds unified-planning problems from world states and solves and validates them.

Names map one to one: a scene object is a UP object of the same name, an atom
``(on red_cup table)`` is the fluent ``on`` applied to those objects, and a plan step
comes back as a `GroundAction` with the action's conditions and effects substituted.
"""

from cogplan.planning.choices import expand_choices, settle_choices
from cogplan.planning.problem import build_problem, load_pddl_problem, write_pddl
from cogplan.planning.solver import (
    DEFAULT_PLANNER,
    PlanResult,
    action_parameters,
    available_planners,
    plan_for_goals,
    solve_problem,
)

__all__ = [
    "DEFAULT_PLANNER",
    "PlanResult",
    "action_parameters",
    "available_planners",
    "build_problem",
    "expand_choices",
    "load_pddl_problem",
    "plan_for_goals",
    "settle_choices",
    "solve_problem",
    "write_pddl",
]
