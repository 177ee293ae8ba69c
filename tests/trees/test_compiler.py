"""Tick-by-tick behaviour of compiled trees: skip, preconditions, retry, recovery, non-blocking steps."""

import py_trees
from py_trees.common import Status

from cogplan.trees import compile_plan_to_tree
from cogplan.trees.behaviours import RunAction, TimeLimit
from cogplan.world import parse_atom


def _find(root, kind, name=None):
    return [n for n in root.iterate() if isinstance(n, kind) and (name is None or n.name == name)]


def test_plan_compiles_to_one_guarded_subtree_per_step(kitchen, plan_in):
    actions = plan_in("(on red_cup table)")
    root = compile_plan_to_tree(actions, recoverable=kitchen.domain.recovers)
    assert isinstance(root, py_trees.composites.Sequence) and root.memory
    assert [child.name for child in root.children] == [
        "1. (navigate kitchen counter)", "2. (pick red_cup counter)", "3. (navigate counter table)", "4. (place red_cup table)"]
    step = root.children[1]
    assert isinstance(step, py_trees.composites.Selector)
    assert step.children[0].name == "already done?"
    retry = _find(step, py_trees.decorators.Retry)[0]
    assert retry.num_failures == 3 and isinstance(retry.decorated, TimeLimit)
    assert isinstance(retry.decorated.decorated, RunAction) and retry.decorated.seconds > 0
    assert _find(step, py_trees.composites.Sequence, "recover")


def test_navigation_and_find_steps_have_no_recovery_branch(kitchen, plan_in):
    root = compile_plan_to_tree(plan_in("(found blue_book)"), recoverable=kitchen.domain.recovers)
    assert [c.name for c in root.children] == ["1. (navigate kitchen bookshelf)", "2. (find blue_book bookshelf)"]
    assert not _find(root, py_trees.composites.Sequence, "recover")


def test_which_steps_recover_is_the_domains_to_say(kitchen, plan_in):
    actions = plan_in("(holding red_cup)")
    assert not _find(compile_plan_to_tree(actions), py_trees.composites.Sequence, "recover")
    with_recovery = compile_plan_to_tree(actions, recoverable=kitchen.domain.recovers)
    assert len(_find(with_recovery, py_trees.composites.Sequence, "recover")) == 1


def test_step_whose_effects_hold_is_skipped_without_acting(kitchen, plan_in, ticking, at_counter):
    actions = plan_in("(holding red_cup)", state=at_counter)
    done = actions[0].apply(at_counter)
    tree, backend, tick = ticking(compile_plan_to_tree(actions), state=at_counter)
    backend.state = done
    from cogplan.trees.behaviours import STATE_KEY
    py_trees.blackboard.Blackboard.set(STATE_KEY, done)
    assert tick() is Status.SUCCESS
    assert backend.attempts == {}


def test_long_actions_return_running_across_ticks(plan_in, ticking, kitchen, at_counter):
    tree, backend, tick = ticking(compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), recoverable=kitchen.domain.recovers), state=at_counter, ticks_per_action=4)
    statuses = [tick() for _ in range(5)]
    assert statuses[:4] == [Status.RUNNING] * 4
    assert statuses[4] is Status.SUCCESS
    assert parse_atom("(holding red_cup)") in backend.state


def test_failed_preconditions_fail_the_step_without_starting_it(kitchen, plan_in, ticking, at_counter):
    tree, backend, tick = ticking(compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), recoverable=kitchen.domain.recovers), state=at_counter)
    moved = at_counter.with_changes(delete=[parse_atom("(on red_cup counter)")], add=[parse_atom("(on red_cup table)")])
    backend.state = moved
    from cogplan.trees.behaviours import STATE_KEY
    py_trees.blackboard.Blackboard.set(STATE_KEY, moved)
    assert tick() is Status.FAILURE
    assert backend.attempts == {}


def test_retry_decorator_absorbs_failures_below_its_limit(plan_in, ticking, kitchen, at_counter):
    root = compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), retries=3, recoverable=kitchen.domain.recovers)
    tree, backend, tick = ticking(root, state=at_counter, ticks_per_action=0, failures={"pick": 2})
    statuses = [tick() for _ in range(3)]
    assert statuses == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert backend.attempts["pick"] == 3


def test_recovery_runs_when_retries_are_used_up_and_the_step_fails(plan_in, ticking, kitchen, at_counter):
    root = compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), retries=2, recoverable=kitchen.domain.recovers)
    tree, backend, tick = ticking(root, state=at_counter, ticks_per_action=0, failures={"pick": 5})
    status = tick(10)
    assert status is Status.FAILURE
    assert backend.attempts["pick"] == 2
    recover = _find(root, py_trees.composites.Sequence, "recover")[0]
    assert recover.children[0].status is Status.SUCCESS  # back to a safe pose
    assert recover.children[1].status is Status.FAILURE  # but the cup is not held


def test_halting_a_running_tree_cancels_the_skill(plan_in, ticking, kitchen, at_counter):
    root = compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), recoverable=kitchen.domain.recovers)
    tree, backend, tick = ticking(root, state=at_counter, ticks_per_action=10)
    assert tick() is Status.RUNNING
    action = _find(root, RunAction)[0]
    skill = action.skill
    root.stop(Status.INVALID)
    assert skill.done is not None and action.skill is None
    assert parse_atom("(holding red_cup)") not in backend.state


def test_an_action_that_outlasts_its_time_limit_fails_and_is_cancelled():
    from cogplan.trees.behaviours import TimeLimit

    class Clock:  # a backend clock the test moves by hand
        sim_time_s = 0.0

    never_done = py_trees.behaviours.Running(name="never done")
    limit = TimeLimit("within 5 s", never_done, seconds=5.0)
    clock = Clock()
    limit.setup(backend=clock)
    limit.tick_once()
    assert limit.status is Status.RUNNING
    clock.sim_time_s = 4.0
    limit.tick_once()
    assert limit.status is Status.RUNNING
    clock.sim_time_s = 5.5
    limit.tick_once()
    assert limit.status is Status.FAILURE and limit.timed_out
    assert never_done.status is Status.INVALID  # pre-empted, so a real skill is cancelled
    assert "timed out" in limit.feedback_message
