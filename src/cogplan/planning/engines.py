"""The installed engines as unified-planning runs them, without the work a plan does not need.

Each class here is UP's own engine with one step made cheaper and the same answer: Fast
Downward reads its plan back without building a PDDL grammar, and its optimal variant writes
its problem without working out the kind five times; pyperplan takes the true facts from the
facts that were set, instead of from the value of every ground fluent, and tries its operators
in name order, so that its plan does not hang on the hash seed.
"""

from __future__ import annotations

import functools

from unified_planning.engines.pddl_planner import PDDLPlanner
from unified_planning.io import PDDLReader
from up_fast_downward import FastDownwardOptimalPDDLPlanner, FastDownwardPDDLPlanner
from up_fast_downward.utils import introduce_artificial_goal_action
from up_pyperplan.engine import EngineImpl as PyperplanEngine
from up_pyperplan.engine import OptEngineImpl as PyperplanOptimalEngine

from cogplan.planning.built import finished

# Registered in the UP factory under the engines' own names (see planning_environment).
ENGINES = {"fast-downward": "FastDownward", "fast-downward-opt": "FastDownwardOptimal",
           "pyperplan": "Pyperplan", "pyperplan-opt": "PyperplanOptimal"}


@functools.lru_cache(maxsize=4)
def plan_reader(environment) -> PDDLReader:
    """The one PDDLReader of `environment` that reads the engines' plans back.

    A PDDLReader builds its whole PDDL grammar when made, about 40 ms; reading a plan string
    uses none of it, and the reader keeps no state between plans.
    """
    return PDDLReader(environment)


class _OneReader:
    def _plan_from_str(self, problem, plan_str, get_item_named):
        return plan_reader(problem.environment).parse_plan_string(problem, plan_str, get_item_named)


class FastDownward(_OneReader, FastDownwardPDDLPlanner):
    """UP's Fast Downward (LAMA by default)."""


class FastDownwardOptimal(_OneReader, FastDownwardOptimalPDDLPlanner):
    """UP's Fast Downward with A* and LM-cut."""

    def _solve(self, problem, heuristic=None, timeout=None, output_stream=None):
        # As UP's engine does, the goal becomes the precondition of one last action; the problem
        # that makes is marked finished, or writing it as PDDL works out its kind five times.
        with_goal_action, _, _ = introduce_artificial_goal_action(problem)
        return PDDLPlanner._solve(self, finished(with_goal_action), heuristic, timeout, output_stream)


class _TrueFactsSet:
    def _convert_initial_values(self, problem):
        # pyperplan's initial state is the list of true facts. When no fluent is true by default
        # (PDDL's closed world) those are among the explicit values; UP's conversion walks the
        # value of every ground fluent to find them, thousands in a satellite problem.
        if any(not default.is_false() for default in problem.fluents_defaults.values()):
            return super()._convert_initial_values(problem)
        return super()._convert_initial_values(_ExplicitValues(problem))


class _ExplicitValues:
    """A problem seen through its explicit initial values alone (see _TrueFactsSet)."""

    def __init__(self, problem):
        self.initial_values = problem.explicit_initial_values


class _OperatorsByName:
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        # pyperplan grounds its operators in the order of sets of object names, which follows
        # the process's hash seed; a search tries them in that order, so of two plans of one
        # length the one found would differ from process to process. In name order, not.
        self._search = _operators_by_name(self._search)
        if self._heuristic is not None:
            self._heuristic = _operators_by_name(self._heuristic)


def _operators_by_name(step):
    @functools.wraps(step)
    def on_sorted_task(task, *args):
        task.operators.sort(key=lambda operator: operator.name)
        return step(task, *args)

    return on_sorted_task


class Pyperplan(_OperatorsByName, _TrueFactsSet, PyperplanEngine):
    """UP's pyperplan (weighted A* with h_add)."""


class PyperplanOptimal(_OperatorsByName, _TrueFactsSet, PyperplanOptimalEngine):
    """UP's pyperplan with A* and LM-cut."""
