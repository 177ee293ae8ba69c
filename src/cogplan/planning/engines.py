"""Fast Downward as unified-planning runs it, without rebuilding a PDDL grammar or a problem's kind per plan."""

from __future__ import annotations

import functools

from unified_planning.engines.pddl_planner import PDDLPlanner
from unified_planning.io import PDDLReader
from up_fast_downward import FastDownwardOptimalPDDLPlanner, FastDownwardPDDLPlanner
from up_fast_downward.utils import introduce_artificial_goal_action

from cogplan.planning.problem import finished

# Registered in the UP factory under the engines' own names (see planning_environment).
ENGINES = {"fast-downward": "FastDownward", "fast-downward-opt": "FastDownwardOptimal"}


@functools.lru_cache(maxsize=4)
def _plan_reader(environment) -> PDDLReader:
    # A PDDLReader builds its whole PDDL grammar when made, about 40 ms; reading a plan
    # string uses none of it, and the reader keeps no state between plans.
    return PDDLReader(environment)


class _OneReader:
    def _plan_from_str(self, problem, plan_str, get_item_named):
        return _plan_reader(problem.environment).parse_plan_string(problem, plan_str, get_item_named)


class FastDownward(_OneReader, FastDownwardPDDLPlanner):
    """UP's Fast Downward (LAMA by default)."""


class FastDownwardOptimal(_OneReader, FastDownwardOptimalPDDLPlanner):
    """UP's Fast Downward with A* and LM-cut."""

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        # As UP's engine does, the goal becomes the precondition of one last action; the problem
        # that makes is marked finished, or writing it as PDDL works out its kind five times.
        with_goal_action, _, _ = introduce_artificial_goal_action(problem)
        return PDDLPlanner._solve(self, finished(with_goal_action), heuristic, timeout, output_stream)
