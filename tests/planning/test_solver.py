"""Plans for a scene's goals: validated, reaching the goal, and an unreachable goal named."""

import pytest

from cogplan.errors import Unsolvable, UsageError
from cogplan.planning import plan_for_goals
from cogplan.world import parse_atom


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
