"""Why a goal became unreachable while a command ran: the observed change that, undone, lets a plan reach it.

The check is the one plan-time unsolvable errors use (`validation.unreachable_goals`, Fast
Downward's reachability in the delete relaxation): a goal atom no action can make true from the
state now is tried again with one object's changes since the command began put back; a change
whose undoing makes the atom reachable again is what blocks it, narrowed to the part of it that
alone does (where the object is, or one other fact of it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from cogplan.planning.problem import build_problem
from cogplan.planning.validation import unreachable_goals
from cogplan.world import AnyOf, Atom, Goal, Scene, WorldState


@dataclass(frozen=True)
class Blocking:
    """A goal atom no plan reaches now, and the observed facts about one object that make it so."""

    goal: Atom
    appeared: tuple[Atom, ...]  # facts that hold now and did not when the command began
    vanished: tuple[Atom, ...]  # facts that held then and no longer do


def blocking_changes(scene: Scene, before: WorldState, now: WorldState, goals: Sequence[Goal]) -> list[Blocking]:
    """Each goal atom unreachable from `now` whose reach one object's change since `before` took away,
    with the least of that object's change that does (`_least`)."""
    atoms = [goal for goal in goals if not isinstance(goal, AnyOf)]
    unreachable = unreachable_goals(build_problem(scene, now, goals), atoms)
    changes = _changes_by_object(before, now)
    found = []
    for goal in unreachable:
        for appeared, vanished in changes:
            if _unblocks(scene, now, goal, appeared, vanished):
                found.append(_least(scene, now, goal, appeared, vanished))
                break
    return found


def place_predicates(scene: Scene) -> frozenset[str]:
    """The predicates that say where an item is: the domain's position ones (on, in) and holding."""
    return frozenset(scene.domain.position) | {"holding"}


def _unblocks(scene: Scene, now: WorldState, goal: Atom, appeared: Sequence[Atom], vanished: Sequence[Atom]) -> bool:
    undone = now.with_changes(add=vanished, delete=appeared)
    return not unreachable_goals(build_problem(scene, undone, [goal]), [goal])


def _least(scene: Scene, now: WorldState, goal: Atom, appeared: tuple[Atom, ...],
           vanished: tuple[Atom, ...]) -> Blocking:
    """Of one object's changes whose undoing lets a plan reach `goal`, the part that alone does: where
    it is (its position and holding facts, one change: a move), else one of its other facts; else all.

    A potato that was sliced and washed and then lost from sight is blocked by its being nowhere,
    not by its being clean or sliced.
    """
    where = place_predicates(scene)
    moved = (tuple(a for a in appeared if a.predicate in where), tuple(v for v in vanished if v.predicate in where))
    parts = [moved] + [((a,), ()) for a in appeared if a.predicate not in where] + [
        ((), (v,)) for v in vanished if v.predicate not in where]
    for part in parts:
        if any(part) and part != (appeared, vanished) and _unblocks(scene, now, goal, *part):
            return Blocking(goal, *part)
    return Blocking(goal, appeared, vanished)


def _changes_by_object(before: WorldState, now: WorldState) -> list[tuple[tuple[Atom, ...], tuple[Atom, ...]]]:
    """(appeared, vanished) facts grouped by the object each is about (its first argument)."""
    groups: dict[str, tuple[list[Atom], list[Atom]]] = {}
    for index, atoms in enumerate((now.facts - before.facts, before.facts - now.facts)):
        for atom in sorted(atoms, key=str):
            groups.setdefault(atom.args[0] if atom.args else "", ([], []))[index].append(atom)
    return [(tuple(appeared), tuple(vanished)) for _, (appeared, vanished) in sorted(groups.items())]
