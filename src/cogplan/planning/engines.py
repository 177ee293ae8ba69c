"""Fast Downward as unified-planning runs it, reading each plan back without building a new PDDL grammar."""

from __future__ import annotations

import functools

from unified_planning.io import PDDLReader
from up_fast_downward import FastDownwardOptimalPDDLPlanner, FastDownwardPDDLPlanner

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
