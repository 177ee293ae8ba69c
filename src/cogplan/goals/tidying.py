"""Leaving things as found: what to close, switch off and put back along with a command's goals."""

from __future__ import annotations

from typing import Iterable, Sequence

from cogplan.world import AnyOf, Atom, Goal, Scene, WorldState, goal_objects
from cogplan.world.slots import goal_slots


def tidy_goals(
    scene: Scene, initial: WorldState, now: WorldState, goals: Sequence[Goal], named: Iterable[str] | None = None
) -> tuple[Atom, ...]:
    """What leaving things as found asks for, from state `now`, along with `goals` (the domain's [tidy]).

    Containers and appliances opened or switched on since `initial` are closed and switched
    off, and tools taken go back where they were, unless `named` (by default the objects the
    goals name) holds them; nothing while the goals keep the slot the tidying needs (the hand)
    busy. Asked before each later stage as well as at the end, so that a tool is put back
    rather than disposed of on the way.
    """
    rules = scene.domain.tidy
    if rules.needs_free and any((rules.needs_free,) in goal_slots(goal, scene) for goal in goals):
        return ()
    named = set(goal_objects(goals) if named is None else named)
    final = now
    wanted: list[Atom] = []
    places = _only_put_into(goals, scene)
    for predicate in rules.undo:
        for atom in final.matching(predicate):
            if atom not in initial and not (set(atom.args) & (named - places)):
                wanted.append(atom.negate())
    for tool_predicate in rules.tools:
        for tool in sorted({atom.args[0] for atom in initial.matching(tool_predicate)} - named):
            start = [a for p in scene.domain.position for a in initial.matching(p, tool)]
            if start and not final.holds_all(start):
                wanted.extend(start)
    return tuple(dict.fromkeys(wanted))


def _only_put_into(goals: Iterable[Goal], scene: Scene) -> set[str]:
    """The places the goals put things in or on without asking them open or on: shut again after
    ("put the apple in the fridge"); one the goals open stays open."""
    literals = [a for goal in goals for option in (goal.options if isinstance(goal, AnyOf) else ((goal,),))
                for a in option]
    return {a.args[-1] for a in literals if a.predicate in scene.domain.position and not a.negated} - {
        a.args[0] for a in literals if a.predicate in scene.domain.tidy.undo and a.args
    }


def left_as_commanded(stages: Sequence[Sequence[Goal]], scene: Scene) -> set[str]:
    """The objects a command's goals name, over all its stages, that tidying leaves as they are: not a
    place the command only put things in, even in an earlier stage ("put the mug in the fridge, then on
    the coffee maker" shuts the fridge)."""
    goals = [goal for stage in stages for goal in stage]
    return goal_objects(goals) - _only_put_into(goals, scene)
