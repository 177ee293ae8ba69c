"""Compiles a partially ordered plan into a parallel tree: every step a branch that waits for the steps before it.

A plan ``1 2 3 4`` whose step 4 needs only step 1 (an appliance's work after the robot started it)
becomes::

    ⇉  plan                                    ParallelSteps: every branch at once
    ├─ →  1. (switch-on microwave)             Sequence(memory)
    │  ├─ after: nothing                       WaitFor(steps before it)
    │  └─ ?  1. (switch-on microwave)          the step's own subtree (compiler.compile_step)
    ├─ →  4. (heat tomato microwave)
    │  ├─ after: 1                             RUNNING until step 1 has succeeded
    │  └─ ...
    ...

Each step keeps its skip-if-done check, precondition check, retries, time limit and recovery.
When a branch fails, the branches still waiting never start, those running finish their step,
and then the tree fails, for the executor to replan from what it observes.
"""

from __future__ import annotations

from typing import Iterator, Mapping, Sequence

import py_trees
from py_trees.common import ParallelPolicy, Status

from cogplan.trees.compiler import (
    DEFAULT_RETRIES,
    PlanStep,
    Recoverable,
    compile_plan_to_tree,
    compile_step,
    no_recovery,
)
from cogplan.world import GroundAction

Edge = tuple[int, int]  # (i, j): step i (0-based) must end before step j starts


class ParallelSteps(py_trees.composites.Parallel):
    """py_trees' Parallel (success on all), except that a failing branch does not cut its running siblings
    short: it stops the branches not yet begun (`halting`), lets those running end, and then fails."""

    def __init__(self, name: str, children: Sequence[py_trees.behaviour.Behaviour] = ()):
        super().__init__(name=name, policy=ParallelPolicy.SuccessOnAll(synchronise=True), children=list(children))
        self.halting = False

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status is not Status.RUNNING:
            for child in self.children:
                if child.status is not Status.INVALID:
                    child.stop(Status.INVALID)
            self.halting = False
            self.initialise()
        for child in self.children:
            if child.status not in (Status.SUCCESS, Status.FAILURE):  # each branch runs once
                yield from child.tick()
        statuses = [child.status for child in self.children]
        self.halting = self.halting or Status.FAILURE in statuses
        if Status.RUNNING in statuses:
            new_status = Status.RUNNING
        else:
            new_status = Status.FAILURE if self.halting else Status.SUCCESS
        self.current_child = self.children[-1] if self.children else None
        if new_status is not Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self


class WaitFor(py_trees.behaviour.Behaviour):
    """RUNNING until every step in `steps` has succeeded; FAILURE once one failed or the plan is halting."""

    def __init__(self, name: str, steps: Sequence[PlanStep], plan: ParallelSteps | None = None) -> None:
        super().__init__(name)
        self.steps = tuple(steps)
        self.plan = plan

    def update(self) -> Status:
        if (self.plan is not None and self.plan.halting) or any(s.status is Status.FAILURE for s in self.steps):
            self.feedback_message = "not begun: another step failed"
            return Status.FAILURE
        waiting = [step.index for step in self.steps if step.status is not Status.SUCCESS]
        if waiting:
            self.feedback_message = "waiting for " + ", ".join(map(str, waiting))
            return Status.RUNNING
        self.feedback_message = "ready"
        return Status.SUCCESS


def compile_parallel_plan(
    actions: Sequence[GroundAction],
    order: Sequence[Edge],
    retries: int = DEFAULT_RETRIES,
    name: str = "plan",
    recoverable: Recoverable = no_recovery,
    parameters: Mapping[str, Sequence[str]] | None = None,
    branch_order: Sequence[int] | None = None,
    waits_on: Mapping[int, Sequence[PlanStep]] | None = None,
) -> py_trees.behaviour.Behaviour:
    """The parallel tree of `actions` kept in `order`; an empty plan is a tree that succeeds at once.

    `order` must hold every edge the steps need, the robot's turn-taking included (`Schedule.robot_edges`).
    `branch_order` (0-based steps) is the order the branches are ticked in, by default the plan's; a
    step whose predecessors end in a tick then begins in that same tick when it comes after them.
    `waits_on` adds steps of trees still running (an earlier stage's appliance at work) that a step
    must wait for, by its 0-based number.
    """
    if retries < 1:
        raise ValueError("retries must be at least 1")
    branch_order = list(branch_order) if branch_order is not None else list(range(len(actions)))
    if not waits_on and is_chain(branch_order, order):  # nothing may overlap: the plain sequence says as much
        chained = [actions[step] for step in branch_order]
        return compile_plan_to_tree(chained, retries=retries, name=name, recoverable=recoverable, parameters=parameters)
    parameters = parameters or {}
    steps = [compile_step(action, index, retries, recoverable(action.name), parameters.get(action.name, ()))
             for index, action in enumerate(actions, start=1)]
    before: dict[int, list[int]] = {step: [] for step in range(len(actions))}
    for i, j in order:
        if not (0 <= i < len(actions) and 0 <= j < len(actions)) or i == j:
            raise ValueError(f"order edge {(i, j)} does not join two steps of a {len(actions)}-step plan")
        before[j].append(i)
    root = ParallelSteps(name=name)
    for step in branch_order:
        after = sorted(before[step])
        outside = list((waits_on or {}).get(step, ()))
        said = [str(i + 1) for i in after] + [f"{other.action} (running)" for other in outside]
        guard = WaitFor("after: " + (", ".join(said) or "nothing"), [steps[i] for i in after] + outside, root)
        root.add_child(py_trees.composites.Sequence(name=f"branch {step + 1}", memory=True,
                                                    children=[guard, steps[step]]))
    if len(root.children) != len(actions):
        raise ValueError("branch_order must name every step once")
    return root


def is_chain(steps: Sequence[int], order: Sequence[Edge]) -> bool:
    """Whether `order` puts every one of `steps` after the one listed before it: no two may run at once."""
    after: dict[int, set[int]] = {}
    for i, j in order:
        after.setdefault(i, set()).add(j)

    def reaches(start: int, goal: int) -> bool:
        seen, frontier = set(), [start]
        while frontier:
            node = frontier.pop()
            if node == goal:
                return True
            if node not in seen:
                seen.add(node)
                frontier.extend(after.get(node, ()))
        return False

    return all(reaches(a, b) for a, b in zip(steps, steps[1:]))
