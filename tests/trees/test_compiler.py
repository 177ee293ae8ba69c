"""Tick-by-tick behaviour of compiled trees: skip, preconditions, retry, recovery, non-blocking steps."""

import py_trees
from py_trees.common import Status

from cogplan.trees import compile_plan_to_tree
from cogplan.trees.behaviours import RunAction
from cogplan.world import parse_atom


def _find(root, kind, name=None):
    return [n for n in root.iterate() if isinstance(n, kind) and (name is None or n.name == name)]


def test_plan_compiles_to_one_guarded_subtree_per_step(plan_in):
    actions = plan_in("(on red_cup table)")
    root = compile_plan_to_tree(actions)
    assert isinstance(root, py_trees.composites.Sequence) and root.memory
    assert [child.name for child in root.children] == ["1. (pick red_cup counter kitchen)", "2. (place red_cup table kitchen)"]
    step = root.children[0]
    assert isinstance(step, py_trees.composites.Selector)
    assert step.children[0].name == "already done?"
    retry = _find(step, py_trees.decorators.Retry)[0]
    assert retry.num_failures == 3 and isinstance(retry.decorated, RunAction)
    assert _find(step, py_trees.composites.Sequence, "recover")


def test_navigation_and_find_steps_have_no_recovery_branch(plan_in):
    root = compile_plan_to_tree(plan_in("(found blue_book)"))
    assert [c.name for c in root.children] == ["1. (navigate kitchen living_room)", "2. (find blue_book bookshelf living_room)"]
    assert not _find(root, py_trees.composites.Sequence, "recover")


def test_step_whose_effects_hold_is_skipped_without_acting(kitchen, plan_in, ticking):
    actions = plan_in("(holding red_cup)")
    done = actions[0].apply(kitchen.initial_state)
    tree, backend, tick = ticking(compile_plan_to_tree(actions))
    backend.state = done
    from cogplan.trees.behaviours import STATE_KEY
    py_trees.blackboard.Blackboard.set(STATE_KEY, done)
    assert tick() is Status.SUCCESS
    assert backend.attempts == {}


def test_long_actions_return_running_across_ticks(plan_in, ticking):
    tree, backend, tick = ticking(compile_plan_to_tree(plan_in("(holding red_cup)")), ticks_per_action=4)
    statuses = [tick() for _ in range(5)]
    assert statuses[:4] == [Status.RUNNING] * 4
    assert statuses[4] is Status.SUCCESS
    assert parse_atom("(holding red_cup)") in backend.state


def test_failed_preconditions_fail_the_step_without_starting_it(kitchen, plan_in, ticking):
    tree, backend, tick = ticking(compile_plan_to_tree(plan_in("(holding red_cup)")))
    moved = kitchen.initial_state.with_changes(delete=[parse_atom("(on red_cup counter)")], add=[parse_atom("(on red_cup table)")])
    backend.state = moved
    from cogplan.trees.behaviours import STATE_KEY
    py_trees.blackboard.Blackboard.set(STATE_KEY, moved)
    assert tick() is Status.FAILURE
    assert backend.attempts == {}


def test_retry_decorator_absorbs_failures_below_its_limit(plan_in, ticking):
    root = compile_plan_to_tree(plan_in("(holding red_cup)"), retries=3)
    tree, backend, tick = ticking(root, ticks_per_action=0, failures={"pick": 2})
    statuses = [tick() for _ in range(3)]
    assert statuses == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert backend.attempts["pick"] == 3


def test_recovery_runs_when_retries_are_used_up_and_the_step_fails(plan_in, ticking):
    root = compile_plan_to_tree(plan_in("(holding red_cup)"), retries=2)
    tree, backend, tick = ticking(root, ticks_per_action=0, failures={"pick": 5})
    status = tick(10)
    assert status is Status.FAILURE
    assert backend.attempts["pick"] == 2
    recover = _find(root, py_trees.composites.Sequence, "recover")[0]
    assert recover.children[0].status is Status.SUCCESS  # back to a safe pose
    assert recover.children[1].status is Status.FAILURE  # but the cup is not held


def test_halting_a_running_tree_cancels_the_skill(plan_in, ticking):
    root = compile_plan_to_tree(plan_in("(holding red_cup)"))
    tree, backend, tick = ticking(root, ticks_per_action=10)
    assert tick() is Status.RUNNING
    action = _find(root, RunAction)[0]
    skill = action.skill
    root.stop(Status.INVALID)
    assert skill.done is not None and action.skill is None
    assert parse_atom("(holding red_cup)") not in backend.state
