"""The executor replans from the observed state when a tree fails."""

import pytest

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.errors import ExecutionFailed, Unsolvable
from cogplan.goals import tidy_goals
from cogplan.planning import plan_for_goals
from cogplan.trees import execute_stages
from cogplan.world import parse_atom

STAGES = [(parse_atom("(holding red_cup)"),), (parse_atom("(on red_cup table)"),)]


def _run(kitchen, events=None, **backend_options):
    backend = SymbolicBackend(kitchen, ticks_per_action=1, **backend_options)
    report = execute_stages(
        STAGES, backend, lambda state, goals: plan_for_goals(kitchen, state, goals),
        retries=3, max_replans=2, on_event=(events.append if events is not None else None),
    )
    return report, backend


def test_stages_run_in_order_to_success(kitchen):
    report, _ = _run(kitchen)
    assert report.success and report.replans == 0
    assert report.executed == [
        "(navigate kitchen counter)", "(pick red_cup counter)", "(navigate counter table)", "(place red_cup table)"]
    assert parse_atom("(on red_cup table)") in report.final_state


def test_failure_past_the_retry_limit_is_recovered_by_replanning(kitchen):
    events = []
    report, backend = _run(kitchen, events, failures={"pick": 3})
    assert report.success and report.replans == 1
    assert backend.attempts["pick"] == 4
    assert [e.kind for e in events].count("replan") == 1
    assert len(report.plans) == 3


def test_too_many_failures_end_in_execution_failed_with_the_state_observed(kitchen):
    report, _ = _run(kitchen, failures={"pick": 100})
    assert not report.success
    assert isinstance(report.error, ExecutionFailed)
    assert report.replans == 2
    assert parse_atom("(on red_cup counter)") in report.final_state


def test_planning_errors_end_the_run(kitchen):
    backend = SymbolicBackend(kitchen)
    backend.state = kitchen.initial_state.with_changes(delete=[parse_atom("(in sponge sink)")])
    report = execute_stages([(parse_atom("(clean counter)"),)], backend,
                            lambda state, goals: plan_for_goals(kitchen, state, goals))
    assert not report.success and isinstance(report.error, Unsolvable)


def test_step_events_carry_the_tree_with_statuses(kitchen):
    events = []
    _run(kitchen, events)
    steps = [e for e in events if e.kind == "step"]
    assert len(steps) == 4
    assert "✓" in steps[1].tree_text and "(pick red_cup counter)" in steps[1].tree_text


def _tidy_run(kitchen, goals, **backend_options):
    from cogplan.goals import tidy_goals

    backend = SymbolicBackend(kitchen, ticks_per_action=0, **backend_options)
    report = execute_stages(
        [tuple(parse_atom(g) for g in goals)], backend, lambda state, gs: plan_for_goals(kitchen, state, gs),
        tidy=lambda state, gs: tidy_goals(kitchen, kitchen.initial_state, state, gs),
    )
    return report


def test_a_container_opened_on_the_way_is_closed_again(kitchen):
    report = _tidy_run(kitchen, ["(on apple table)"])
    assert report.success and report.tidied == ["(not (open fridge))"]
    assert parse_atom("(open fridge)") not in report.final_state
    assert parse_atom("(on apple table)") in report.final_state
    assert report.executed[-1] == "(close fridge)"


def test_tidying_a_step_says_it_cannot_do_is_put_off_to_the_end_then_left_with_a_note(kitchen):
    why = "the ball lies in the way of the fridge's door"
    backend = SymbolicBackend(kitchen, ticks_per_action=0, refusals={"close": why})
    stages = [(parse_atom("(holding apple)"),), (parse_atom("(on apple table)"),)]
    report = execute_stages(stages, backend, lambda state, gs: plan_for_goals(kitchen, state, gs),
                            tidy=lambda state, gs: tidy_goals(kitchen, kitchen.initial_state, state, gs))
    assert report.success and report.tidied == []
    assert parse_atom("(on apple table)") in report.final_state and parse_atom("(open fridge)") in report.final_state
    assert [note.split(":")[0] for note in report.notes] == ["put off to the end", "left as it is"]
    assert all(f"(close fridge) cannot be done: {why}" in note for note in report.notes), report.notes
    assert backend.attempts["close"] == 2  # once in the stage, once at the end: a repeat in the same state is not tried


def test_a_step_that_cannot_be_done_for_the_goal_itself_ends_the_run_plainly(kitchen):
    backend = SymbolicBackend(kitchen, ticks_per_action=0, refusals={"open": "the fridge's door is stuck"})
    report = execute_stages([(parse_atom("(on apple table)"),)], backend,
                            lambda state, gs: plan_for_goals(kitchen, state, gs))
    assert not report.success and report.error.kind == "execution_failed"
    assert report.error.message.startswith("(open fridge) cannot be done: the fridge's door is stuck")
    assert backend.attempts["open"] == 1


def test_a_tool_taken_goes_back_where_it_was(kitchen):
    report = _tidy_run(kitchen, ["(clean table)"])
    assert report.success and report.tidied == ["(in sponge sink)"]
    assert parse_atom("(in sponge sink)") in report.final_state and parse_atom("(clean table)") in report.final_state


def test_nothing_is_tidied_while_the_goal_keeps_the_hand_busy(kitchen):
    report = _tidy_run(kitchen, ["(holding apple)"])
    assert report.success and report.tidied == []
    assert parse_atom("(open fridge)") in report.final_state


def test_the_events_say_when_each_action_started_and_ended_and_what_was_retried(kitchen):
    events = []
    report, _ = _run(kitchen, events, failures={"pick": 1})
    assert report.success and report.retries == 1
    picks = [(e.kind, e.data.get("status")) for e in events
             if e.kind in ("action_start", "action_end", "retry") and e.data.get("action") == "(pick red_cup counter)"]
    assert picks == [("action_start", None), ("action_end", "failed"), ("retry", None), ("action_start", None),
                     ("action_end", "succeeded")]
    states = [e for e in events if e.kind == "state"]
    assert any("(holding red_cup)" in e.data["added"] for e in states)
    assert any("tried again" in text and "(pick red_cup counter)" in text for text in report.incidents)


def test_a_replan_is_told_in_plain_words(kitchen):
    report, _ = _run(kitchen, failures={"pick": 3})
    assert any(text.startswith("the robot replanned from what it saw") for text in report.incidents)
    assert not any("back to a safe pose" in text for text in report.incidents)  # no recovery branches here


def test_a_tidy_step_refused_after_the_goal_holds_leaves_the_command_done_saying_what_was_left(kitchen):
    why = "the fridge's door is held shut by a strap"
    report = _tidy_run(kitchen, ["(on apple table)"], refusals={"close": why})
    assert report.success and report.error is None
    assert parse_atom("(on apple table)") in report.final_state and parse_atom("(open fridge)") in report.final_state
    assert report.tidy_left == [{"goals": ["(not (open fridge))"], "why": f"(close fridge) cannot be done: {why}"}]
    assert any("tidying was given up" in text and "(not (open fridge))" in text for text in report.incidents)
    assert report.tidied == []


def test_replans_used_up_by_tidying_leave_the_command_done_and_the_goals_budget_untouched(kitchen):
    """Taking the apple out fails past its retries (a replan of the goals'); the close never works (tidying's)."""
    backend = SymbolicBackend(kitchen, ticks_per_action=0, failures={"take-out": 3, "close": 100})
    stages = [(parse_atom("(holding apple)"),), (parse_atom("(on apple table)"),)]
    report = execute_stages(stages, backend, lambda state, gs: plan_for_goals(kitchen, state, gs), retries=3,
                            max_replans=1, tidy=lambda state, gs: tidy_goals(kitchen, kitchen.initial_state, state, gs))
    assert report.success, report.error
    assert parse_atom("(on apple table)") in report.final_state and parse_atom("(open fridge)") in report.final_state
    # stage 2's tidying and the last tidying each used up their one replan: the goals' one went on taking the apple out
    assert report.replans == 3 and backend.attempts["take-out"] == 4
    assert [note.split(":")[0] for note in report.notes] == ["put off to the end", "left as it is"]
    [left] = report.tidy_left
    assert left["goals"] == ["(not (open fridge))"] and "tidy up failed after 1 replan(s)" in left["why"]


def test_tidying_is_planned_with_the_stage_it_follows(kitchen):
    """The fridge is shut in stage 2's own plan, once the hand is free, not in a plan of its own after it."""
    backend = SymbolicBackend(kitchen, ticks_per_action=0)
    stages = [(parse_atom("(holding apple)"),), (parse_atom("(on apple table)"),)]
    report = execute_stages(stages, backend, lambda state, gs: plan_for_goals(kitchen, state, gs),
                            tidy=lambda state, gs: tidy_goals(kitchen, kitchen.initial_state, state, gs))
    assert report.success and report.tidied == ["(not (open fridge))"] and report.tidy_left == []
    assert len(report.plans) == 2 and "(close fridge)" in report.plans[1]
    assert report.executed.index("(close fridge)") > report.executed.index("(place apple table)")
