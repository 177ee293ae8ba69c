from unified_planning.shortcuts import OneshotPlanner

from cogplan.planning import build_problem, load_pddl_problem, plan_for_goals, planning_environment
from cogplan.planning.engines import FastDownward, plan_reader
from cogplan.world import parse_atom

from paths import BENCHMARKS


def test_fast_downward_by_name_is_the_engine_that_keeps_one_plan_reader(kitchen):
    planning_environment()
    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    plan_reader.cache_clear()
    with OneshotPlanner(name="fast-downward") as engine:
        assert isinstance(engine, FastDownward)
        first = engine.solve(problem)
        second = engine.solve(problem)
    assert plan_reader.cache_info().misses == 1 and plan_reader.cache_info().hits == 1
    assert [str(step) for step in first.plan.actions] == [str(step) for step in second.plan.actions]
    assert first.plan.actions[-1].action.name == "place"


def test_plans_read_back_from_fast_downward_validate(kitchen):
    for planner in ("fast-downward", "fast-downward-opt"):
        result = plan_for_goals(kitchen, kitchen.initial_state, [parse_atom("(in apple sink)")], planner=planner)
        assert result.validation == "VALID"
        assert result.as_strings()[-1] == "(put-in apple sink)"


def test_the_optimal_engine_works_out_the_kind_of_the_problem_it_writes_once(kitchen, monkeypatch):
    from unified_planning.model import Problem

    problem = build_problem(kitchen, kitchen.initial_state, [parse_atom("(on red_cup table)")])
    problem.kind  # the built problem's own kind, worked out before counting
    counted = []
    original = Problem.kind.fget
    monkeypatch.setattr(Problem, "kind", property(lambda self: counted.append(self.name) or original(self)))
    with OneshotPlanner(name="fast-downward-opt") as engine:
        result = engine.solve(problem)
    assert result.status.name == "SOLVED_OPTIMALLY" and len(result.plan.actions) == 4
    assert len(counted) == 1  # the problem with the goal action, once


def test_pyperplan_starts_from_the_same_true_facts_without_walking_every_ground_fluent():
    from up_pyperplan.engine import EngineImpl

    from cogplan.planning.engines import Pyperplan

    problem = load_pddl_problem(BENCHMARKS / "satellite" / "domain.pddl", BENCHMARKS / "satellite" / "p01.pddl")
    def true_facts(engine, problem):
        engine.pyp_types = {}
        engine._convert_domain(problem)  # as the engine's own solve does first
        return [str(fact) for fact in engine._convert_initial_values(problem)]

    assert true_facts(Pyperplan(), problem) == true_facts(EngineImpl(), problem.clone())
    assert len(problem.explicit_initial_values) < len(problem.initial_values)  # it did skip the false ones
    with OneshotPlanner(name="pyperplan") as engine:
        assert isinstance(engine, Pyperplan)
