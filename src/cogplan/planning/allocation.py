"""Sharing a command's work among robots: its goals in independent parts, each given to the robot that finishes it first.

One optimal plan for several robots is the shortest in steps, not in time: it may give every step
to one robot, or send two to crowd one place. So the goals are split into parts that share no item (putting the cup on the table
and the book on the sofa are two; the cup's heating and its being put away are one), largest part
first, and each part is planned for each robot in turn, the others kept out of it, from the state
the parts before leave; the robot that would finish it earliest, by the domain's durations, takes
it. The parts' plans, one after another, are one valid plan (each is planned from the state the
ones before leave, keeping their goals); the executor's partial order then runs the robots' steps
at once. A part no single robot can reach is planned with all of them, as is the whole command
when any part cannot be planned alone.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, Sequence

from cogplan.errors import PlanningTimeout, Unsolvable
from cogplan.planning.oneshot import PlanResult
from cogplan.world import AnyOf, Goal, GroundAction, Scene, WorldState

Planner = Callable[[WorldState, Sequence[Goal]], PlanResult]
Durations = Callable[[Sequence[GroundAction]], Sequence[float]]


def goal_parts(goals: Sequence[Goal], scene: Scene) -> list[list[Goal]]:
    """`goals` in parts that share no graspable item nor robot, in the order their first goal comes."""
    graspable = scene.domain.role("graspable", "item")
    keys = []
    for goal in goals:
        atoms = goal.atoms if isinstance(goal, AnyOf) else (goal,)
        keys.append({arg for atom in atoms for arg in atom.args
                     if arg in scene.robots or scene.is_a(arg, graspable)})
    parts: list[tuple[set[str], list[Goal]]] = []
    for goal, key in zip(goals, keys):
        joined = [part for part in parts if part[0] & key] if key else []
        merged_key, merged_goals = set(key), []
        for part in joined:
            merged_key |= part[0]
            merged_goals += part[1]
            parts.remove(part)
        parts.append((merged_key, [*merged_goals, goal]))
    return [goals_ for _, goals_ in sorted(parts, key=lambda part: min(goals.index(g) for g in part[1]))]


def shared_plan(scene: Scene, state: WorldState, goals: Sequence[Goal], plan: Planner, durations: Durations,
                robots: Sequence[str] | None = None) -> PlanResult:
    """A plan reaching `goals`, its parts shared among `robots` (the scene's by default)."""
    robots = tuple(robots or scene.robots)
    parts = goal_parts(goals, scene)
    if len(robots) < 2:
        return plan(_keeping(state, scene, robots), goals)
    try:
        return _allocated(scene, state, parts, plan, durations, robots)
    except (Unsolvable, PlanningTimeout):
        return plan(_keeping(state, scene, robots), goals)  # the parts need each other's robots: all at once


def _allocated(scene, state, parts, plan: Planner, durations: Durations, robots) -> PlanResult:
    busy = {robot: 0.0 for robot in robots}
    sized = sorted(parts, key=lambda part: -_estimate(plan, durations, scene, state, part, robots))
    actions: list[GroundAction] = []
    done: list[Goal] = []
    found: list[PlanResult] = []
    for part in sized:
        named = {arg for goal in part for atom in (goal.atoms if isinstance(goal, AnyOf) else (goal,))
                 for arg in atom.args if arg in robots}
        candidates = sorted(named) if named else robots
        best: tuple[float, str, PlanResult] | None = None
        for robot in candidates:
            try:
                result = plan(_keeping(state, scene, (robot,)), [*done, *part])
            except Unsolvable:
                continue
            finish = busy[robot] + sum(durations(result.actions))
            if best is None or finish < best[0]:
                best = (finish, robot, result)
        if best is None:
            raise Unsolvable(f"no one robot reaches {' '.join(map(str, part))}", [str(g) for g in part])
        finish, robot, result = best
        busy[robot] = finish
        for action in result.actions:
            state = action.apply(state)
        actions += result.actions
        done += part
        found.append(result)
    return replace(found[0], actions=tuple(actions), optimal=False,
                   planner=",".join(dict.fromkeys(result.planner for result in found)),
                   planning_time_s=sum(result.planning_time_s for result in found))


def _estimate(plan: Planner, durations: Durations, scene, state, part, robots) -> float:
    """How long the part takes the first robot able to do it alone (for the order parts are given out in)."""
    for robot in robots:
        try:
            return sum(durations(plan(_keeping(state, scene, (robot,)), part).actions))
        except Unsolvable:
            continue
    return 0.0


def _keeping(state: WorldState, scene: Scene, robots: Sequence[str]) -> WorldState:
    """`state` with the other robots' facts left out: with nowhere to stand and no hand, they cannot act."""
    others = set(scene.robots) - set(robots)
    if not others:
        return state
    return state.with_changes(delete=[atom for atom in state.facts if set(atom.args) & others])


def plan_for_robots(scene: Scene, state: WorldState, goals: Sequence[Goal], planner: str, timeout: float,
                    robots: Sequence[str] | None = None) -> PlanResult:
    """`plan_for_goals`, with the work shared among the scene's robots (or `robots` of them) when it has several."""
    from cogplan.planning.scheduling import step_durations
    from cogplan.planning.solver import plan_for_goals

    if not scene.robots:
        return plan_for_goals(scene, state, goals, planner=planner, timeout=timeout)
    return shared_plan(scene, state, goals, lambda s, g: plan_for_goals(scene, s, g, planner=planner, timeout=timeout),
                       lambda actions: step_durations(actions, scene), robots)
