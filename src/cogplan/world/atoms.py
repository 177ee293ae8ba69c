"""Ground atoms and the symbolic world state as an immutable set of them."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Iterable, Iterator

_ATOM_RE = re.compile(r"^\(\s*([A-Za-z][\w-]*)((?:\s+[\w-]+)*)\s*\)$")
_NEGATED_RE = re.compile(r"^\(\s*not\s+(\(.*\))\s*\)$")


@dataclass(frozen=True, order=True)
class Atom:
    """A ground predicate such as ``(on red_cup table)``; negated only inside goals."""

    predicate: str
    args: tuple[str, ...] = ()
    negated: bool = False

    def __str__(self) -> str:
        text = "(" + " ".join((self.predicate, *self.args)) + ")"
        return f"(not {text})" if self.negated else text

    @property
    def positive(self) -> "Atom":
        return Atom(self.predicate, self.args) if self.negated else self

    def negate(self) -> "Atom":
        return Atom(self.predicate, self.args, not self.negated)


@dataclass(frozen=True, order=True)
class AnyOf:
    """A goal met by any one of its options, each a conjunction: "a cup in the sink".

    Planning makes the choice: the cheapest option is the one carried out. `over` names, per
    option, the objects chosen in it ({cup_1}, {cup_2}): goals choosing among the same objects
    make one choice ("heat a cup and put it in the sink": the cup heated is the one put there).
    """

    options: tuple[tuple[Atom, ...], ...]
    over: tuple[frozenset[str], ...] = field(default=(), compare=False)

    def __str__(self) -> str:
        parts = [str(o[0]) if len(o) == 1 else "(and " + " ".join(map(str, o)) + ")" for o in self.options]
        return "(or " + " ".join(parts) + ")"

    @property
    def atoms(self) -> tuple[Atom, ...]:
        return tuple(atom for option in self.options for atom in option)

    @property
    def negated(self) -> bool:
        return False


Goal = Atom | AnyOf


def goal_objects(goals: Iterable[Goal]) -> set[str]:
    """Every object a goal names, in any of its options."""
    names: set[str] = set()
    for goal in goals:
        for atom in goal.atoms if isinstance(goal, AnyOf) else (goal,):
            names.update(atom.args)
    return names


def parse_atom(text: str) -> Atom:
    """Read ``(pred a b)`` or ``(not (pred a b))``; raises ValueError on anything else."""
    stripped = text.strip().lower()
    negated = _NEGATED_RE.match(stripped)
    if negated:
        return parse_atom(negated.group(1)).negate()
    match = _ATOM_RE.match(stripped)
    if not match or match.group(1) in ("not", "and", "or"):
        raise ValueError(f"not a ground atom: {text!r}")
    return Atom(match.group(1), tuple(match.group(2).split()))


@dataclass(frozen=True)
class WorldState:
    """The facts that hold now (closed world: an atom not in `facts` is false)."""

    facts: frozenset[Atom]

    @classmethod
    def of(cls, atoms: Iterable[Atom | str]) -> "WorldState":
        return cls(frozenset(parse_atom(a) if isinstance(a, str) else a for a in atoms))

    def __contains__(self, atom: object) -> bool:
        return atom in self.facts

    def __iter__(self) -> Iterator[Atom]:
        return iter(sorted(self.facts))

    def __len__(self) -> int:
        return len(self.facts)

    def holds(self, atom: "Atom | AnyOf") -> bool:
        """True when a goal holds: a positive atom is present, a negated one absent, an option of AnyOf holds."""
        if isinstance(atom, AnyOf):
            return any(self.holds_all(option) for option in atom.options)
        return (atom.positive not in self.facts) if atom.negated else (atom in self.facts)

    def holds_all(self, atoms: Iterable["Atom | AnyOf"]) -> bool:
        return all(self.holds(atom) for atom in atoms)

    def unmet(self, atoms: Iterable["Atom | AnyOf"]) -> list:
        return [atom for atom in atoms if not self.holds(atom)]

    def with_changes(self, add: Iterable[Atom] = (), delete: Iterable[Atom] = ()) -> "WorldState":
        """Delete then add, as STRIPS effects apply."""
        return WorldState((self.facts - frozenset(delete)) | frozenset(add))

    def matching(self, predicate: str, *args: str | None) -> list[Atom]:
        """Atoms of `predicate` whose arguments equal `args` where an arg is not None."""
        return [
            atom
            for atom in sorted(self.facts)
            if atom.predicate == predicate
            and len(atom.args) >= len(args)
            and all(want is None or want == got for want, got in zip(args, atom.args))
        ]

    def sorted_strings(self) -> list[str]:
        return [str(atom) for atom in sorted(self.facts)]
