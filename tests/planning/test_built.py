"""Built problems: their kind and initial values worked out once, as unified-planning would."""

from unified_planning.model import Problem

from cogplan.planning import build_problem
from cogplan.planning.built import every_initial_value
from cogplan.world import parse_atom


def test_a_built_problem_works_out_its_kind_once(kitchen):
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    assert problem.kind is problem.kind
    assert problem.kind.has_negative_conditions()


def test_every_initial_value_matches_unified_plannings_own_table(kitchen):
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    explicit = len(problem.explicit_initial_values)
    ours = every_initial_value(problem)
    theirs = dict(Problem.initial_values.fget(problem.clone()))
    assert list(ours.items()) == list(theirs.items())  # the same values, in the same order
    assert len(ours) > explicit  # the closed world's false facts are there
    assert len(problem.explicit_initial_values) == explicit  # and were not copied into the explicit ones
