"""Why a goal became unreachable while a command ran: the observed change that, undone, lets a plan reach it.

The check is the one plan-time unsolvable errors use (`validation.unreachable_goals`, Fast
Downward's reachability in the delete relaxation): a goal atom no action can make true from the
state now is tried again with one object's changes since the command began put back; a change
whose undoing makes the atom reachable again is what blocks it.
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
    """Each goal atom unreachable from `now` whose reach one object's change since `before` took away, with it."""
    atoms = [goal for goal in goals if not isinstance(goal, AnyOf)]
    unreachable = unreachable_goals(build_problem(scene, now, goals), atoms)
    changes = _changes_by_object(before, now)
    found = []
    for goal in unreachable:
        for appeared, vanished in changes:
            undone = now.with_changes(add=vanished, delete=appeared)
            if not unreachable_goals(build_problem(scene, undone, [goal]), [goal]):
                found.append(Blocking(goal, appeared, vanished))
                break
    return found


def _changes_by_object(before: WorldState, now: WorldState) -> list[tuple[tuple[Atom, ...], tuple[Atom, ...]]]:
    """(appeared, vanished) facts grouped by the object each is about (its first argument)."""
    groups: dict[str, tuple[list[Atom], list[Atom]]] = {}
    for index, atoms in enumerate((now.facts - before.facts, before.facts - now.facts)):
        for atom in sorted(atoms, key=str):
            groups.setdefault(atom.args[0] if atom.args else "", ([], []))[index].append(atom)
    return [(tuple(appeared), tuple(vanished)) for _, (appeared, vanished) in sorted(groups.items())]
