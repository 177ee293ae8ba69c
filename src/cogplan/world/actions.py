"""A ground action of a plan with its conditions and effects, applied as STRIPS applies it."""

from __future__ import annotations

from dataclasses import dataclass

from cogplan.world.atoms import Atom, WorldState


@dataclass(frozen=True)
class GroundAction:
    """One plan step, e.g. ``(pick red_cup counter)``, with the atoms it needs and changes."""

    name: str
    args: tuple[str, ...]
    preconditions: tuple[Atom, ...] = ()  # negated atoms must be absent
    add_effects: tuple[Atom, ...] = ()
    delete_effects: tuple[Atom, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"

    @property
    def effects(self) -> tuple[Atom, ...]:
        """The effects as goal literals: added atoms hold, deleted ones do not."""
        added = set(self.add_effects)
        return self.add_effects + tuple(a.negate() for a in self.delete_effects if a not in added)

    def applicable(self, state: WorldState) -> bool:
        return state.holds_all(self.preconditions)

    def effects_hold(self, state: WorldState) -> bool:
        return state.holds_all(self.effects)

    def apply(self, state: WorldState) -> WorldState:
        return state.with_changes(add=self.add_effects, delete=self.delete_effects)
