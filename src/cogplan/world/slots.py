"""Which goal atoms exclude each other, by the domain's [slots]: an object is in one place, the hand holds one thing."""

from __future__ import annotations

from cogplan.world.atoms import AnyOf, Goal
from cogplan.world.scene import Scene


def goal_slots(goal: Goal, scene: Scene | None) -> set[tuple[str, ...]]:
    """Atoms sharing a slot cannot both be goals: an object is in one place, the hand holds one thing."""
    if isinstance(goal, AnyOf):
        return set().union(*(goal_slots(atom, scene) for atom in goal.atoms))
    declared = scene.domain.slots.get(goal.predicate) if scene is not None else None
    if declared is None:
        return {(goal.predicate, *goal.args)}
    slots = set()
    for slot in declared:
        words = slot.split()
        slots.add(tuple(goal.args[int(w[1:]) - 1] if w.startswith("?") and w[1:].isdigit() else w for w in words))
    return slots
