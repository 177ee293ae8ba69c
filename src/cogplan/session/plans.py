"""Planning a whole command without running it: each stage from the state the one before leaves, tidying after."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

from cogplan.goals import left_as_commanded, tidy_goals
from cogplan.session.understanding import Chooser, Understanding, understand
from cogplan.world import Atom, GroundAction, Scene, WorldState

if TYPE_CHECKING:
    from cogplan.planning import PlanResult


@dataclass(frozen=True)
class CommandPlan:
    """The plan of every stage, found by planning each from the state the one before leaves."""

    understanding: Understanding
    stage_plans: tuple[PlanResult, ...]  # one per stage, the tidy stage last if any
    final_state: WorldState  # what the plan's effects predict, not an observation
    scene: Scene | None = None
    tidy: tuple[Atom, ...] = ()  # what the last stage undoes to leave things as found
    sequential: bool = False  # run one step at a time (`--sequential`), not overlapping where the plan lets them

    @property
    def actions(self) -> tuple[GroundAction, ...]:
        return tuple(action for plan in self.stage_plans for action in plan.actions)

    @property
    def order(self) -> tuple[tuple[int, int], ...]:
        """Which steps (indices into `actions`) must come before which: the plan's partial order, with an
        appliance's work going on into the next stage (`planning.scheduling.overlapped_order`)."""
        from cogplan.planning.ordering import staged_order
        from cogplan.planning.scheduling import overlapped_order

        stages = [plan.actions for plan in self.stage_plans]
        if self.scene is None:
            return staged_order(stages)
        return overlapped_order(stages, [self.scene.domain.needs_robot(action) for action in self.actions])

    def schedule(self):
        """When each step is expected to start and end (`planning.scheduling.Schedule`): the robot doing one
        step at a time and appliances working beside it, or everything in turn when `sequential`."""
        from cogplan.planning.scheduling import performers, schedule_plan, sequential_schedule, step_durations

        durations = step_durations(self.actions, self.scene) if self.scene is not None else (5.0,) * len(self.actions)
        if self.sequential or self.scene is None:
            return sequential_schedule(durations)
        return schedule_plan(durations, self.order, performers(self.actions, self.scene))

    @property
    def optimal(self) -> bool:
        """Every stage's plan proven shortest (the whole may still be longer than one plan for all stages)."""
        return all(plan.optimal for plan in self.stage_plans)

    def tree(self, retries: int | None = None):
        """The plan compiled into a behaviour tree (a py_trees root), as the executor would run it in one stage:
        parallel branches where steps may overlap, one step after another when `sequential`."""
        from cogplan.planning import action_parameters
        from cogplan.planning.scheduling import branch_layout
        from cogplan.trees import compile_plan_to_tree
        from cogplan.trees.compiler import DEFAULT_RETRIES, no_recovery
        from cogplan.trees.parallel import compile_parallel_plan

        recoverable = self.scene.domain.recovers if self.scene is not None else no_recovery
        parameters = action_parameters(self.scene) if self.scene is not None else None
        options = dict(retries=retries or DEFAULT_RETRIES, recoverable=recoverable, parameters=parameters)
        if self.sequential or self.scene is None or len(self.actions) < 2:
            return compile_plan_to_tree(self.actions, **options)
        edges, by_start, _ = branch_layout(self.actions, self.order, self.scene)
        return compile_parallel_plan(self.actions, edges, branch_order=by_start, **options)


def plan_command(
    command: str, scene: Scene, planner: str, timeout: float, choose: Chooser | None = None,
    state: WorldState | None = None, mentions: Sequence = (), nlu: str = "spacy", habits: Sequence = (),
) -> CommandPlan:
    """Understand `command` against `state` (the scene's initial state by default), then plan it."""
    found = scene.initial_state if state is None else state
    understanding = understand(command, scene, found, choose=choose, mentions=mentions, nlu=nlu, habits=habits)
    return plan_understanding(understanding, scene, found, planner, timeout)


def plan_understanding(understanding: Understanding, scene: Scene, found: WorldState, planner: str,
                       timeout: float) -> CommandPlan:
    """Plan every stage of an understood command from `found`, leaving things as they were there.

    Each later stage also undoes what the ones before left, and a last stage what the last left; a
    stage that cannot be planned with that tidying is planned without it.
    """
    from cogplan.errors import PlanningTimeout, Unsolvable
    from cogplan.planning import settle_choices
    from cogplan.planning.allocation import plan_for_robots

    named = left_as_commanded(understanding.goals.stages, scene)
    state = found
    plans = []
    tidied: list[Atom] = []
    stages = understanding.goals.cumulative()
    for index, goals in enumerate([*stages, stages[-1]] if stages else []):
        goals = settle_choices(goals, state, scene)
        tidy = () if index == 0 else tuple(
            a for a in tidy_goals(scene, found, state, goals, named) if a not in goals)
        if index == len(stages) and not tidy:
            break
        planning = understanding.constraints.planning_state(state) if understanding.constraints else state
        try:
            plan = plan_for_robots(scene, planning, goals + tidy, planner, timeout, understanding.robots(scene))
        except (Unsolvable, PlanningTimeout):
            if index == len(stages):
                break  # the last tidying cannot be planned: left undone
            if not tidy:
                raise
            plan, tidy = plan_for_robots(scene, planning, goals, planner, timeout, understanding.robots(scene)), ()
        for action in plan.actions:
            state = action.apply(state)
        plans.append(plan)
        tidied.extend(a for a in tidy if a not in tidied)
    return CommandPlan(understanding, tuple(plans), state, scene, tuple(tidied))
