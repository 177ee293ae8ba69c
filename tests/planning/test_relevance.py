"""Relevance pruning: fewer objects, and every plan found in the pruned problem is valid in the full one."""

import pytest
from unified_planning.plans import ActionInstance, SequentialPlan
from unified_planning.shortcuts import PlanValidator

from cogplan.planning import build_problem, domain_shape, plan_for_goals, relevant_objects
from cogplan.world import parse_atom

GOALS = [
    ["(hot tomato)", "(on tomato table)"],
    ["(cold tomato)", "(in tomato bowl)"],
    ["(clean red_cup)", "(on red_cup counter)"],
    ["(in apple bowl)", "(on bowl table)"],
    ["(delivered apple)", "(delivered ball)"],
    ["(clean table)", "(in sponge sink)"],
    ["(sliced tomato)", "(in knife drawer)", "(not (open drawer))"],
    ["(switched-on lamp)"],
    ["(found blue_book)", "(on red_book sofa)"],
]


def validate_in_full(scene, state, goals, actions):
    problem = build_problem(scene, state, goals)
    plan = SequentialPlan([ActionInstance(problem.action(a.name), [problem.object(x) for x in a.args]) for a in actions])
    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        return validator.validate(problem, plan).status.name


@pytest.mark.parametrize("texts", GOALS, ids=lambda g: " ".join(g))
def test_pruned_plans_are_valid_in_the_full_problem(kitchen, texts):
    goals = [parse_atom(t) for t in texts]
    kept = relevant_objects(domain_shape(kitchen), kitchen, kitchen.initial_state, goals)
    assert len(kept) < len(kitchen.objects)
    result = plan_for_goals(kitchen, kitchen.initial_state, goals)
    assert {arg for action in result.actions for arg in action.args} <= kept | {"user"}
    assert validate_in_full(kitchen, kitchen.initial_state, goals, result.actions) == "VALID"


def test_pruning_keeps_what_a_goal_needs_and_drops_the_rest(kitchen):
    kept = relevant_objects(domain_shape(kitchen), kitchen, kitchen.initial_state, [parse_atom("(hot tomato)")])
    assert {"tomato", "microwave", "counter", "kitchen"} <= kept  # the item, the heater, its place, the robot's
    assert not {"fridge", "knife", "ball", "sofa", "lamp"} & kept
    sliced = relevant_objects(domain_shape(kitchen), kitchen, kitchen.initial_state, [parse_atom("(sliced tomato)")])
    assert {"knife", "drawer"} <= sliced  # the tool and what holds it


def test_what_the_robot_holds_is_kept_so_the_hand_can_be_freed(kitchen):
    holding = kitchen.initial_state.with_changes(
        add=[parse_atom("(holding ball)")], delete=[parse_atom("(on ball sofa)"), parse_atom("(hand-empty)")])
    goals = [parse_atom("(on red_cup table)")]
    assert "ball" in relevant_objects(domain_shape(kitchen), kitchen, holding, goals)
    result = plan_for_goals(kitchen, holding, goals)
    assert validate_in_full(kitchen, holding, goals, result.actions) == "VALID"


def test_a_pruned_problem_that_loses_the_way_is_planned_in_full(kitchen):
    # With the bowl in the fridge beside the apple, the apple goes into it only once the bowl
    # stands on some surface, and no kept object is one: the full problem has them all.
    state = kitchen.initial_state.with_changes(add=[parse_atom("(in bowl fridge)")], delete=[parse_atom("(on bowl counter)")])
    goals = [parse_atom("(in apple bowl)")]
    kept = relevant_objects(domain_shape(kitchen), kitchen, state, goals)
    assert not [name for name in kept if kitchen.is_a(name, "surface")]
    result = plan_for_goals(kitchen, state, goals)
    assert any(a.name == "put-in-vessel" for a in result.actions)
    assert validate_in_full(kitchen, state, goals, result.actions) == "VALID"
