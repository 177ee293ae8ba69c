"""Parallel trees: every step a branch waiting for its predecessors; a failing branch lets running ones finish."""

import py_trees
from py_trees.common import Status

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.events import EventKind, StepStatus
from cogplan.planning.scheduling import plan_orderer
from cogplan.trees import execute_stages
from cogplan.trees.btcpp import read_btcpp_xml, to_btcpp_xml
from cogplan.trees.compiler import PlanStep
from cogplan.trees.parallel import ParallelSteps, WaitFor, compile_parallel_plan
from cogplan.world import parse_atom


def test_each_step_is_a_branch_guarded_by_the_steps_it_waits_for(plan_in):
    actions = plan_in("(hot tomato)")
    order = [(i, i + 1) for i in range(len(actions) - 2)] + [(len(actions) - 3, len(actions) - 1)]
    root = compile_parallel_plan(actions, order)
    assert isinstance(root, ParallelSteps) and len(root.children) == len(actions)
    for number, branch in enumerate(root.children, start=1):
        guard, step = branch.children
        assert isinstance(guard, WaitFor) and isinstance(step, PlanStep) and step.index == number
        assert [s.index - 1 for s in guard.steps] == sorted(i for i, j in order if j == number - 1)
    # the last two steps both wait only for the third from last: two branches that may run at once
    assert root.children[-1].children[0].steps == root.children[-2].children[0].steps


def test_the_xml_is_a_parallel_needing_every_branch_with_its_guards(plan_in):
    actions = plan_in("(hot tomato)")
    order = [(i, i + 1) for i in range(len(actions) - 2)] + [(len(actions) - 3, len(actions) - 1)]
    document = read_btcpp_xml(to_btcpp_xml(compile_parallel_plan(actions, order)))
    root = document.tree
    assert root.kind == "Parallel"
    assert root.attributes == {"success_count": str(len(actions)), "failure_count": "1"}
    guards = [branch.children[0] for branch in root.children]
    assert all(guard.kind == "WaitForSteps" for guard in guards)
    assert guards[-1].attributes["steps"] == str(actions[len(actions) - 3])
    assert "WaitForSteps" in document.models


def test_a_chain_compiles_to_the_plain_sequence(plan_in):
    actions = plan_in("(on red_cup table)")
    root = compile_parallel_plan(actions, [(i, i + 1) for i in range(len(actions) - 1)])
    assert isinstance(root, py_trees.composites.Sequence) and not isinstance(root, ParallelSteps)


def test_a_branch_failing_while_another_runs_lets_it_finish_then_the_command_replans(kitchen):
    """The microwave heats for 12 ticks; meanwhile picking the cup fails every attempt. Heating is not cut
    short: it ends succeeded, after the pick failed; the tree fails, and a replan reaches the goals."""
    state = kitchen.initial_state.with_changes(
        add=[parse_atom("(in tomato microwave)"), parse_atom("(robot-at microwave)")],
        delete=[parse_atom("(on tomato counter)"), parse_atom("(robot-at kitchen)")])
    backend = SymbolicBackend(kitchen, ticks_per_action=1, ticks_for={"heat": 12}, failures={"pick": 3})
    backend.state = state
    events = []
    from cogplan.planning import plan_for_goals

    goals = (parse_atom("(hot tomato)"), parse_atom("(holding red_cup)"))
    report = execute_stages([goals], backend, lambda s, g: plan_for_goals(kitchen, s, g), retries=3, max_replans=2,
                            on_event=events.append, orderer=plan_orderer(kitchen))
    assert report.success, report.error
    ends = [(e.data["action"], e.data["status"]) for e in events if e.kind is EventKind.ACTION_END]
    first_pick_failed = next(i for i, end in enumerate(ends) if end == ("(pick red_cup counter)", StepStatus.FAILED))
    heat_end = ends.index(("(heat tomato microwave)", StepStatus.SUCCEEDED))
    assert ends[:heat_end].count(("(pick red_cup counter)", StepStatus.FAILED)) == 3 and first_pick_failed < heat_end
    assert ("(heat tomato microwave)", StepStatus.CANCELLED) not in ends
    assert report.replans == 1 and parse_atom("(hot tomato)") in report.final_state


def test_waiting_branches_do_not_begin_once_one_failed(plan_in, ticking, kitchen):
    actions = plan_in("(on red_cup table)")
    root = compile_parallel_plan(actions, [(0, 1), (1, 2), (1, 3)])  # 3 and 4 wait for the pick
    _, backend, tick = ticking(root, failures={"pick": 9}, ticks_per_action=1)
    for _ in range(40):
        tick()
        if root.status is not Status.RUNNING:
            break
    assert root.status is Status.FAILURE and root.halting
    begun = [branch.children[1].status for branch in root.children]
    assert begun[0] is Status.SUCCESS and begun[1] is Status.FAILURE and begun[2:] == [Status.INVALID] * 2
