"""Compiles a plan into a py_trees behaviour tree: one guarded, retried, recoverable subtree per step.

Each step ``(pick red_cup counter)`` becomes::

    ?  (pick red_cup counter)                  Selector(memory): skip when already done
    ├─ effects hold?                           AtomsHold(effects)
    └─ →  do                                   Sequence(memory)
       ├─ preconditions hold?                  AtomsHold(preconditions)
       └─ ?  act or recover                    Selector(memory)
          ├─ retry ×N → within T s → RunAction RetryWhileHopeful(num_failures=N), TimeLimit(T)
          └─ →  recover                        (actions the domain marks `recover`)
             ├─ Recover                        back to a safe pose
             └─ effects hold?                  succeeded after all?

and the root runs the steps in order, with memory. The skip is decided when the step begins: with
memory, an action under way is not cut short because its effects show before it has finished (the
cup rests on the table while the arm still draws back), which the state another robot's or an
appliance's step refreshes meanwhile would otherwise do. T, an attempt's limit in the backend's
(simulated) seconds, is sized to the action: `time_limit_for`.
"""

from __future__ import annotations

from typing import Callable, Mapping, Sequence

import py_trees
from py_trees.composites import Selector, Sequence as SequenceNode

from cogplan.trees.behaviours import AtomsHold, Recover, RetryWhileHopeful, RunAction, TimeLimit
from cogplan.world import GroundAction

DEFAULT_RETRIES = 3
# Simulated seconds one attempt of an action may take: a few times what it takes in the household
# scene, so a stuck skill is cut off while a long drive or a slow appliance is not.
TIME_LIMITS_S = {"navigate": 60.0, "find": 45.0, "find-inside": 45.0, "heat": 180.0, "cool": 240.0,
                 "rinse": 120.0, "clean": 120.0, "slice": 120.0}
DEFAULT_TIME_LIMIT_S = 90.0


def time_limit_for(action: GroundAction) -> float:
    return TIME_LIMITS_S.get(action.name, DEFAULT_TIME_LIMIT_S)
# Which actions get a recovery branch is the domain's to say (domain.toml's [actions] `recover`).
Recoverable = Callable[[str], bool]


def no_recovery(action_name: str) -> bool:
    return False


def compile_plan_to_tree(
    actions: Sequence[GroundAction],
    retries: int = DEFAULT_RETRIES,
    name: str = "plan",
    recoverable: Recoverable = no_recovery,
    parameters: Mapping[str, Sequence[str]] | None = None,
) -> py_trees.behaviour.Behaviour:
    """The tree for a plan; an empty plan is a tree that succeeds at once.

    `recoverable(action_name)` says which steps get a recovery branch, e.g. ``scene.domain.recovers``;
    `parameters` names each action's PDDL parameters (`cogplan.planning.action_parameters`), for exports.
    """
    parameters = parameters or {}
    if retries < 1:
        raise ValueError("retries must be at least 1")
    root = SequenceNode(name=name, memory=True)
    if not actions:
        root.add_child(py_trees.behaviours.Success(name="goal already holds"))
    for index, action in enumerate(actions, start=1):
        root.add_child(compile_step(action, index, retries, recoverable(action.name), parameters.get(action.name, ())))
    return root


def compile_step(
    action: GroundAction, index: int, retries: int = DEFAULT_RETRIES, recover: bool = False,
    parameters: Sequence[str] = (),
) -> py_trees.behaviour.Behaviour:
    """The subtree of one plan step (see the module docstring)."""
    label = f"{index}. {action}"
    limit = time_limit_for(action)
    run_action = RunAction(name=str(action), action=action, parameters=parameters)
    timed = TimeLimit(name=f"within {limit:g} s", child=run_action, seconds=limit)
    attempt = RetryWhileHopeful(name=f"retry ×{retries}", child=timed, num_failures=retries)
    if recover:
        recovery = SequenceNode(
            name="recover",
            memory=True,
            children=[Recover(name="back to a safe pose", action=action), AtomsHold("done after all?", action.effects)],
        )
        act: py_trees.behaviour.Behaviour = Selector(name="act or recover", memory=True, children=[attempt, recovery])
    else:
        act = attempt
    run = SequenceNode(
        name="do",
        memory=True,
        children=[AtomsHold("preconditions hold?", action.preconditions), act],
    )
    return PlanStep(label, action, index, children=[AtomsHold("already done?", action.effects), run])


class PlanStep(Selector):
    """One plan step's subtree (see the module docstring), knowing its action and its number in the plan."""

    def __init__(self, name: str, action: GroundAction, index: int, children: Sequence[py_trees.behaviour.Behaviour]):
        super().__init__(name=name, memory=True, children=list(children))
        self.action, self.index = action, index

    @property
    def skipped(self) -> bool:
        """It succeeded because its effects held already."""
        return self.status is py_trees.common.Status.SUCCESS and self.children[0].status is py_trees.common.Status.SUCCESS


def plan_steps(root: py_trees.behaviour.Behaviour) -> list[PlanStep]:
    """The steps of a compiled plan's tree, in the plan's order."""
    return sorted((node for node in root.iterate() if isinstance(node, PlanStep)), key=lambda step: step.index)
