"""Goals for several robots: what the language reads with no robot named (`(holding apple)`) made goals of the scene's robots."""

from __future__ import annotations

from typing import Sequence

from cogplan.world import AnyOf, Atom, Goal, Scene


def robot_goals(goals: Sequence[Goal], scene: Scene, robots: Sequence[str] | None = None) -> list[Goal]:
    """Goals as the language reads them, with no robot named (`(holding apple)`), made goals of the scene's
    robots: each robot atom any of `robots` may meet, the same robot for all of one command's robot atoms."""
    robots = tuple(robots or scene.robots)
    own = set(scene.domain.robot)
    converted: list[Goal] = []
    for goal in goals:
        if isinstance(goal, AnyOf):
            if not any(atom.predicate in own for atom in goal.atoms):
                converted.append(goal)
                continue
            options = tuple(tuple(_for(atom, robot, own) for atom in option) for option in goal.options
                            for robot in robots)
            over = tuple(chosen | {robot} for chosen in (goal.over or (frozenset(),) * len(goal.options))
                         for robot in robots)
            converted.append(AnyOf(options, over))
        elif goal.predicate in own and not (goal.args and goal.args[0] in scene.robots):
            converted.append(_any_robot(goal, robots, own))
        else:
            converted.append(goal)
    return converted


def _any_robot(atom: Atom, robots: Sequence[str], own: set[str]) -> Goal:
    if len(robots) == 1:
        return _for(atom, robots[0], own)
    return AnyOf(tuple((_for(atom, robot, own),) for robot in robots), tuple(frozenset({robot}) for robot in robots))


def _for(atom: Atom, robot: str, own: set[str]) -> Atom:
    return Atom(atom.predicate, (robot, *atom.args), atom.negated) if atom.predicate in own else atom
