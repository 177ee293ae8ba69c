"""An unsolvable replan explained: which goal became unreachable, and the observed fact that makes it so, in words."""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

from cogplan.errors import Unsolvable
from cogplan.world import Atom, Goal, Scene, WorldState

if TYPE_CHECKING:
    from cogplan.planning import Blocking


def explained(error: Unsolvable, scene: Scene, before: WorldState, now: WorldState, goals: Sequence[Goal]) -> Unsolvable:
    """`error` with what blocks each unreachable goal said in words, when a change since `before` is to blame."""
    from cogplan.planning import blocking_changes

    if before.facts == now.facts:
        return error
    blockings = blocking_changes(scene, before, now, goals)
    if not blockings:
        return error
    reasons = "; ".join(f"{goal_in_words(b.goal)} cannot be reached, because {_why(b, scene, now)}" for b in blockings)
    return Unsolvable(f"{error.message}: {reasons}", [str(b.goal) for b in blockings])


def _why(blocking: Blocking, scene: Scene, now: WorldState) -> str:
    """ "the bowl is on the bookshelf, where no action reaches it"; of a fact gone, "… is no longer …",
    and of an item now in no place the robot knows, that it is nowhere."""
    from cogplan.planning import place_predicates

    if not blocking.appeared:
        gone = " and ".join(fact_in_words(atom, now=False) for atom in blocking.vanished)
        item = blocking.vanished[0].args[0] if blocking.vanished and blocking.vanished[0].args else None
        where = place_predicates(scene)
        if item is not None and not any(a.predicate in where and a.args[:1] == (item,) for a in now):
            return f"{gone}, and it is now on or in nothing an action takes it from, nor in the robot's hand"
        return gone + ", and where it is now no action reaches it"
    return " and ".join(fact_in_words(atom) + (", where no action reaches it" if atom.predicate in scene.domain.position
                                                else ", which no action undoes") for atom in blocking.appeared)


def _the(name: str) -> str:
    return "the " + name.replace("_", " ")


def fact_in_words(atom: Atom, now: bool = True) -> str:
    """ "(on bowl bookshelf)" → "the bowl is on the bookshelf"; with `now` False, "… is no longer …"."""
    verb = "is" if now else "is no longer"
    args = atom.args
    if atom.predicate == "robot-at" and args:
        return f"the robot {verb} at {_the(args[0])}"
    if atom.predicate == "holding" and args:
        return f"the robot {'holds' if now else 'no longer holds'} {_the(args[0])}"
    words = atom.predicate.replace("-", " ")
    if len(args) == 2:
        return f"{_the(args[0])} {verb} {words} {_the(args[1])}"
    if len(args) == 1:
        return f"{_the(args[0])} {verb} {words}"
    return f"{words} {'holds' if now else 'no longer holds'}"


def goal_in_words(goal: Atom) -> str:
    """ "(on bowl table)" → "the bowl on the table"; "(not (open fridge))" → "the fridge not open"."""
    args = [_the(arg) for arg in goal.args]
    words = goal.predicate.replace("-", " ")
    return f"{args[0]} {'not ' if goal.negated else ''}{words} {' '.join(args[1:])}".strip() if args else words
