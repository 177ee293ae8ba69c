import pytest

from cogplan.errors import PlanningTimeout, Unsolvable, UsageError
from cogplan.planning import plan_for_goals, solve_problem, load_pddl_problem
from cogplan.world import parse_atom

from paths import BENCHMARKS


def goals(*texts):
    return [parse_atom(t) for t in texts]


@pytest.mark.parametrize("planner", ["pyperplan", "fast-downward"])
def test_kitchen_plans_validate_and_reach_the_goal(kitchen, planner):
    result = plan_for_goals(kitchen, kitchen.initial_state, goals("(on red_cup table)"), planner=planner)
    assert result.validation == "VALID"
    assert result.as_strings() == [
        "(navigate kitchen counter)", "(pick red_cup counter)", "(navigate counter table)", "(place red_cup table)"]


def test_negative_goal_is_compiled_for_pyperplan_and_mapped_back(kitchen):
    result = plan_for_goals(kitchen, kitchen.initial_state, goals("(holding apple)", "(not (open fridge))"))
    state = kitchen.initial_state
    for action in result.actions:
        assert action.applicable(state), action
        state = action.apply(state)
    assert state.holds_all(goals("(holding apple)", "(not (open fridge))"))
    assert [a.name for a in result.actions[:2]] == ["navigate", "open"]


def test_goal_already_true_gives_an_empty_plan(kitchen):
    assert plan_for_goals(kitchen, kitchen.initial_state, goals("(on red_cup counter)")).actions == ()


def test_unreachable_goal_names_the_atom(kitchen):
    no_sponge = kitchen.initial_state.with_changes(delete=goals("(in sponge sink)"))
    with pytest.raises(Unsolvable) as caught:
        plan_for_goals(kitchen, no_sponge, goals("(clean table)", "(on red_cup table)"))
    assert caught.value.candidates == ("(clean table)",)
    assert "(clean table)" in caught.value.message


def test_unknown_planner_lists_installed_ones(kitchen):
    with pytest.raises(UsageError) as caught:
        plan_for_goals(kitchen, kitchen.initial_state, goals("(holding ball)"), planner="no-such-planner")
    assert "pyperplan" in caught.value.candidates and "fast-downward" in caught.value.candidates


def test_time_limit_holds_for_an_engine_without_one():
    problem = load_pddl_problem(BENCHMARKS / "depot" / "domain.pddl", BENCHMARKS / "depot" / "p04.pddl")
    with pytest.raises(PlanningTimeout):
        solve_problem(problem, "pyperplan", timeout=2)


def test_any_of_goal_takes_the_cheapest_option(kitchen):
    from cogplan.world import AnyOf

    # The blue cup stands on the table; the red one would need a trip to the counter first.
    goal = AnyOf(((parse_atom("(on red_cup table)"),), (parse_atom("(on blue_cup coffee_table)"),),
                  (parse_atom("(holding blue_cup)"),)))
    result = plan_for_goals(kitchen, kitchen.initial_state, [goal])
    assert result.as_strings() == ["(navigate kitchen table)", "(pick blue_cup table)"]
    state = kitchen.initial_state
    for action in result.actions:
        state = action.apply(state)
    assert state.holds(goal)


def test_any_of_goal_skips_options_that_cannot_be_reached(kitchen):
    from cogplan.world import AnyOf

    goal = AnyOf(((parse_atom("(sliced ball)"),), (parse_atom("(sliced tomato)"),)))  # a ball cannot be sliced
    result = plan_for_goals(kitchen, kitchen.initial_state, [goal])
    assert "(slice tomato counter knife)" in result.as_strings()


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


def test_within_plans_remembered_the_same_problem_is_planned_once(kitchen):
    from cogplan.planning.solver import plans_remembered

    wanted = goals("(on red_cup table)")
    with plans_remembered():
        first = plan_for_goals(kitchen, kitchen.initial_state, wanted)
        assert plan_for_goals(kitchen, kitchen.initial_state, wanted) is first
        moved = kitchen.initial_state
        for action in first.actions[:2]:
            moved = action.apply(moved)
        assert plan_for_goals(kitchen, moved, wanted) is not first  # another state is another problem
    assert plan_for_goals(kitchen, kitchen.initial_state, wanted) is not first  # forgotten after the block


def test_the_deadline_lands_even_when_the_alarm_first_strikes_inside_a_callback(capsys):
    import time
    import weakref

    from cogplan.planning.solver import deadline

    class Thing:
        pass

    started = time.monotonic()
    with pytest.raises(PlanningTimeout):
        with deadline(0.2):
            refs = []
            while time.monotonic() - started < 30:  # work whose callbacks swallow an exception raised in them
                thing = Thing()
                refs.append(weakref.ref(thing, lambda ref: sum(range(500))))
                del thing
                refs = refs[-100:]
    assert time.monotonic() - started < 10
    assert "OutOfTime" not in capsys.readouterr().err  # swallowed ones are not reported as errors


def test_the_deadline_holds_in_a_thread_other_than_the_main_one():
    import threading
    import time

    from cogplan.planning.solver import deadline

    outcome = {}

    def search_forever() -> None:
        started = time.monotonic()
        try:
            with deadline(0.2):
                while time.monotonic() - started < 30:
                    sum(range(1000))
        except PlanningTimeout:
            outcome["stopped_after"] = time.monotonic() - started
        with deadline(5):  # a block that ends in time raises nothing, then or later
            sum(range(1000))
        time.sleep(0.3)
        outcome["after"] = "fine"

    worker = threading.Thread(target=search_forever)
    worker.start()
    worker.join(timeout=30)
    assert 0.15 < outcome["stopped_after"] < 5 and outcome["after"] == "fine"


def test_sessions_in_threads_plan_at_once_without_disturbing_each_other(kitchen):
    import threading

    wanted = [goals("(on red_cup table)"), goals("(holding ball)"), goals("(on apple table)"), goals("(open fridge)")]
    expected = [plan_for_goals(kitchen, kitchen.initial_state, g).actions for g in wanted]
    found: dict[int, list] = {}
    errors: list[BaseException] = []

    def plan_each(index: int) -> None:
        try:
            found[index] = [plan_for_goals(kitchen, kitchen.initial_state, wanted[index]).actions for _ in range(5)]
        except BaseException as exc:  # what a thread raises fails the test below, with its reason
            errors.append(exc)

    threads = [threading.Thread(target=plan_each, args=(index,)) for index in range(len(wanted))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    assert errors == []
    assert all(found[index] == [expected[index]] * 5 for index in range(len(wanted)))


def test_a_plan_that_skips_a_step_is_refused_by_unified_plannings_validator(kitchen):
    from unified_planning.plans import ActionInstance, SequentialPlan

    from cogplan.errors import PlannerError
    from cogplan.planning.built import finished
    from cogplan.planning.problem import build_problem
    from cogplan.planning.solver import _validate

    problem = finished(build_problem(kitchen, kitchen.initial_state, goals("(on red_cup table)")))

    def step(name, *args):
        return ActionInstance(problem.action(name), tuple(problem.object(a) for a in args))

    whole = [step("navigate", "kitchen", "counter"), step("pick", "red_cup", "counter"),
             step("navigate", "counter", "table"), step("place", "red_cup", "table")]
    assert _validate(problem, SequentialPlan(whole), "test") == "VALID"
    with pytest.raises(PlannerError, match=r"does not validate \(INVALID\)"):
        _validate(problem, SequentialPlan(whole[:1] + whole[2:]), "test")  # placing what was never picked
