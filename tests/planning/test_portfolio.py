"""The auto planner: an optimal plan where one is proven in time, else a satisficing one."""

import pytest

from cogplan.errors import Unsolvable
from cogplan.planning import load_pddl_problem, plan_for_goals, solve_problem
from cogplan.world import parse_atom

from paths import BENCHMARKS


def goals(*texts):
    return [parse_atom(t) for t in texts]


def _benchmark(domain: str, problem: str):
    return load_pddl_problem(BENCHMARKS / domain / "domain.pddl", BENCHMARKS / domain / f"{problem}.pddl")


def test_auto_gives_the_optimal_plan_where_satisficing_search_does_not():
    # blocks p04: Fast Downward's LAMA finds 20 steps; the optimum is 16 (benchmarks/expected.csv).
    satisficing = solve_problem(_benchmark("blocks", "p04"), "fast-downward", timeout=60)
    best = solve_problem(_benchmark("blocks", "p04"), "auto", timeout=60)
    assert len(satisficing.actions) == 20 and not satisficing.optimal
    assert len(best.actions) == 16 and best.optimal and best.validation == "VALID"
    assert best.planner in ("pyperplan-opt", "fast-downward-opt")


def test_auto_falls_back_to_a_satisficing_plan_when_the_optimal_budget_is_spent():
    result = solve_problem(_benchmark("blocks", "p04"), "auto", timeout=60, optimal_budget=0.0)
    assert result.validation == "VALID" and not result.optimal
    assert result.planner in ("fast-downward", "pyperplan")


def test_auto_plans_the_kitchen_optimally_in_process(kitchen):
    result = plan_for_goals(kitchen, kitchen.initial_state, goals("(on red_cup table)"), planner="auto")
    assert result.optimal and result.planner == "pyperplan-opt"
    assert len(result.actions) == 4


def test_auto_names_an_unreachable_goal_as_a_single_engine_does(kitchen):
    no_sponge = kitchen.initial_state.with_changes(delete=goals("(in sponge sink)"))
    with pytest.raises(Unsolvable) as caught:
        plan_for_goals(kitchen, no_sponge, goals("(clean table)"), planner="auto")
    assert caught.value.candidates == ("(clean table)",)
