"""`Intent`: what the language layer gives the goal layer, one verb frame with its objects grounded in the scene."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Intent:
    """One thing the user asked for, with scene object names already grounded.

    `any_of` lists the objects an indefinite phrase allows ("a cup"): any one will do;
    `any_target` likewise the destinations ("put the spoon in a cup").
    """

    verb: str
    obj: str | None = None
    target: str | None = None
    relation: str | None = None  # the preposition before the target: "on"/"in" for place, "in"/"with" for act
    any_of: tuple[str, ...] = ()
    any_target: tuple[str, ...] = ()
    # Goal templates over ?object that its phrase asks for too (the domain's [states]): "a chilled apple".
    states: tuple[str, ...] = ()
    # How many of `any_of` together: "put two apples in the sink" is any two of them.
    count: int = 1

    def __str__(self) -> str:
        what = "any of " + "|".join(self.any_of) if self.any_of else (self.obj or "")
        what = f"{self.count} of {what}" if self.count > 1 else what
        parts = [self.verb, *(s.strip("()").split()[0] for s in self.states), what]
        if self.target:
            where = "any of " + "|".join(self.any_target) if self.any_target else self.target
            parts += [self.relation or "to", where]
        return " ".join(p for p in parts if p)
