from unified_planning.io import PDDLReader

from cogplan.errors import InvalidGoal
from cogplan.planning import build_problem, write_pddl
from cogplan.planning.problem import ground_action
from cogplan.world import parse_atom

import pytest


def test_problem_holds_scene_objects_state_and_goal(kitchen):
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    names = {obj.name for obj in problem.all_objects}
    assert set(kitchen.objects) <= names
    on = problem.fluent("on")
    assert problem.initial_value(on(problem.object("red_cup"), problem.object("counter"))).is_true()
    assert problem.initial_value(on(problem.object("red_cup"), problem.object("table"))).is_false()
    assert [str(goal) for goal in problem.goals] == ["on(red_cup, table)"]


@pytest.mark.parametrize("goal, fragment", [
    ("(on table red_cup)", "wants a item"),
    ("(holding sofa)", "wants a item"),
    ("(levitating red_cup)", "predicate 'levitating'"),
    ("(on red_cup garage)", "object 'garage'"),
    ("(on red_cup)", "takes 2 argument"),
])
def test_goals_outside_the_domain_are_invalid(kitchen, goal, fragment):
    with pytest.raises(InvalidGoal, match=fragment):
        build_problem(kitchen, kitchen.initial_state, [parse_atom(goal)])


def test_written_pddl_reads_back_to_an_equivalent_problem(kitchen, tmp_path):
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(holding apple)")])
    domain_file, problem_file = write_pddl(problem, tmp_path)
    again = PDDLReader().parse_problem(str(domain_file), str(problem_file))
    # The writer renames an action that shares its name with a predicate (clean, open).
    assert len(again.actions) == len(problem.actions)
    assert {a.name.removesuffix("_0") for a in again.actions} == {a.name for a in problem.actions}
    assert len(again.all_objects) == len(problem.all_objects)
    assert len([v for v in again.initial_values.values() if v.is_true()]) == len(kitchen.initial_state)


def test_ground_action_substitutes_parameters(kitchen):
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(holding red_cup)")])
    from unified_planning.plans import ActionInstance

    instance = ActionInstance(problem.action("pick"), [problem.object(n) for n in ("red_cup", "counter")])
    action = ground_action(instance)
    assert str(action) == "(pick red_cup counter)"
    assert {str(a) for a in action.preconditions} == {"(on red_cup counter)", "(robot-at counter)", "(hand-empty)"}
    assert [str(a) for a in action.add_effects] == ["(holding red_cup)"]
    assert {str(a) for a in action.delete_effects} == {"(on red_cup counter)", "(hand-empty)"}


def test_any_of_goal_becomes_a_disjunction(kitchen):
    from cogplan.world import AnyOf

    goal = AnyOf(((parse_atom("(in red_cup sink)"),), (parse_atom("(in blue_cup sink)"),)))
    problem = build_problem(kitchen, kitchen.initial_state, [goal])
    assert [str(g) for g in problem.goals] == ["(in(red_cup, sink) or in(blue_cup, sink))"]


def test_a_pruned_problem_keeps_only_the_actions_its_objects_can_ground(kitchen):
    kept = {"red_cup", "table", "counter", "kitchen"}
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")], objects=kept,
                            actions={"navigate", "pick", "place", "heat", "open"})
    # heat needs an appliance and open a container: none is among the kept objects.
    assert sorted(action.name for action in problem.actions) == ["navigate", "pick", "place"]
    full = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    assert {"heat", "open"} <= {action.name for action in full.actions}
