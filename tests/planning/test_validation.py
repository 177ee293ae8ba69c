"""Unified-planning's validator, as the planning layer asks it."""

import pytest

from cogplan.world import parse_atom


def goals(*texts):
    return [parse_atom(t) for t in texts]


def test_a_plan_that_skips_a_step_is_refused_by_unified_plannings_validator(kitchen):
    from unified_planning.plans import ActionInstance, SequentialPlan

    from cogplan.errors import PlannerError
    from cogplan.planning import build_problem, validate_plan
    from cogplan.planning.built import finished

    problem = finished(build_problem(kitchen, kitchen.initial_state, goals("(on red_cup table)")))

    def step(name, *args):
        return ActionInstance(problem.action(name), tuple(problem.object(a) for a in args))

    whole = [step("navigate", "kitchen", "counter"), step("pick", "red_cup", "counter"),
             step("navigate", "counter", "table"), step("place", "red_cup", "table")]
    assert validate_plan(problem, SequentialPlan(whole), "test") == "VALID"
    with pytest.raises(PlannerError, match=r"does not validate \(INVALID\)"):
        validate_plan(problem, SequentialPlan(whole[:1] + whole[2:]), "test")  # placing what was never picked
