"""Turns what a command asks for (intents) into PDDL goal atoms, in the user's ordered stages.

An `Intent` is one verb frame with its grounded objects: ``Intent("place", "red_cup",
"table", "on")``. Each clause of a command becomes one stage; a stage keeps the lasting
results of the stages before it (an object put somewhere stays there) unless it changes them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

from cogplan.errors import InvalidGoal
from cogplan.world import Atom, Scene

VERBS = ("pick", "place", "go", "clean", "find", "open", "close", "bring")


@dataclass(frozen=True)
class Intent:
    """One thing the user asked for, with scene object names already grounded."""

    verb: str
    obj: str | None = None
    target: str | None = None
    relation: str | None = None  # "on" or "in" for place

    def __str__(self) -> str:
        parts = [self.verb, self.obj or ""]
        if self.target:
            parts += [self.relation or "to", self.target]
        return " ".join(p for p in parts if p)


@dataclass(frozen=True)
class GoalStages:
    """Goal atoms in the order the user gave them; `stages[i]` is what clause i asks for."""

    stages: tuple[tuple[Atom, ...], ...]

    def as_strings(self) -> list[list[str]]:
        return [[str(atom) for atom in stage] for stage in self.stages]

    def cumulative(self) -> list[tuple[Atom, ...]]:
        """What must hold after each stage: its own atoms plus earlier lasting ones it leaves alone."""
        kept: list[Atom] = []
        result = []
        for stage in self.stages:
            taken = set().union(*(_slots(atom) for atom in stage))
            kept = [atom for atom in kept if not (_slots(atom) & taken) and _lasting(atom)]
            kept += [atom for atom in stage if atom not in kept]
            result.append(tuple(kept))
        return result

    @property
    def final(self) -> tuple[Atom, ...]:
        return self.cumulative()[-1] if self.stages else ()


def _slots(atom: Atom) -> set[tuple[str, ...]]:
    """Atoms sharing a slot cannot both be goals: an object is in one place, the hand holds one thing."""
    if atom.predicate == "holding":
        return {("where", atom.args[0]), ("hand",)}
    if atom.predicate in ("on", "in"):
        return {("where", atom.args[0])}
    if atom.predicate == "robot-at":
        return {("robot",)}
    return {(atom.predicate, *atom.args)}


def _lasting(atom: Atom) -> bool:
    # Where the robot stands is a means to later steps, not a result to keep.
    return atom.predicate != "robot-at"


def intents_to_goals(intents: Iterable[Sequence[Intent]], scene: Scene) -> GoalStages:
    """One stage per group of intents; raises InvalidGoal for what the domain cannot express."""
    stages = []
    for group in intents:
        atoms: list[Atom] = []
        for intent in group:
            for atom in intent_to_atoms(intent, scene):
                clash = next((other for other in atoms if other != atom and _slots(other) & _slots(atom)), None)
                if clash is not None:
                    raise InvalidGoal(_clash_message(clash, atom, scene))
                if atom not in atoms:
                    atoms.append(atom)
        if atoms:
            stages.append(tuple(atoms))
    return GoalStages(tuple(stages))


def intent_to_atoms(intent: Intent, scene: Scene) -> list[Atom]:
    """The goal atoms of one intent, checked against the types of the scene's objects."""
    verb = intent.verb
    if verb not in VERBS:
        raise InvalidGoal(f"cogplan cannot {verb}; it can {', '.join(VERBS)}")
    if verb == "go":
        return [Atom("robot-at", (_destination(intent.target or intent.obj, scene),))]
    obj = _need(intent.obj, verb)
    kind = _type(obj, scene)
    if verb == "pick":
        _expect(obj, kind, ("item",), f"the {_noun(obj, scene)} cannot be picked up: it is {kind_phrase(kind)}")
        return [Atom("holding", (obj,))]
    if verb == "bring":
        _expect(obj, kind, ("item",), f"the {_noun(obj, scene)} cannot be brought: it is {kind_phrase(kind)}")
        return [Atom("holding", (obj,)), Atom("robot-at", ("user",))]
    if verb == "find":
        _expect(obj, kind, ("item",), f"cogplan finds graspable objects, and the {_noun(obj, scene)} is {kind_phrase(kind)}")
        return [Atom("found", (obj,))]
    if verb == "clean":
        _expect(obj, kind, ("surface",), f"cogplan cleans surfaces, and the {_noun(obj, scene)} is {kind_phrase(kind)}")
        return [Atom("clean", (obj,))]
    if verb in ("open", "close"):
        if kind != "container" or not scene.object(obj).properties.get("openable"):
            raise InvalidGoal(f"the {_noun(obj, scene)} cannot be {'opened' if verb == 'open' else 'closed'}")
        atom = Atom("open", (obj,))
        return [atom if verb == "open" else atom.negate()]
    # place
    target = _need(intent.target, "place", "where to put it")
    _expect(obj, kind, ("item",), f"the {_noun(obj, scene)} cannot be moved: it is {kind_phrase(kind)}")
    target_kind = _type(target, scene)
    if target_kind == "surface":
        return [Atom("on", (obj, target))]
    if target_kind == "container":
        return [Atom("in", (obj, target))]
    raise InvalidGoal(
        f"the {_noun(obj, scene)} cannot be put {intent.relation or 'on'} the {_noun(target, scene)}: "
        f"it is {kind_phrase(target_kind)}, not a surface or container"
    )


def _clash_message(first: Atom, second: Atom, scene: Scene) -> str:
    if first.predicate == second.predicate == "holding":
        return (f"the robot has one gripper and cannot hold the {_noun(first.args[0], scene)} and the "
                f"{_noun(second.args[0], scene)} at once; ask for one, then the other")
    return f"{first} and {second} cannot both hold at once; ask for one after the other"


def kind_phrase(kind: str) -> str:
    return {
        "item": "a graspable object",
        "surface": "a piece of furniture",
        "container": "a container",
        "room": "a room",
        "location": "a place",
    }.get(kind, kind)


def _destination(name: str | None, scene: Scene) -> str:
    name = _need(name, "go", "where to go")
    kind = _type(name, scene)
    if kind in ("room", "location"):
        return name
    room = scene.room_of(name)
    if kind in ("surface", "container") and room:
        return room
    raise InvalidGoal(f"cogplan goes to rooms, furniture or the user; the {_noun(name, scene)} is {kind_phrase(kind)}")


def _need(name: str | None, verb: str, what: str = "what to act on") -> str:
    if not name:
        raise InvalidGoal(f"'{verb}' needs {what}")
    return name


def _type(name: str, scene: Scene) -> str:
    if name not in scene.objects:
        raise InvalidGoal(f"{name!r} is not an object of scene {scene.name!r}")
    return scene.object(name).type


def _noun(name: str, scene: Scene) -> str:
    return scene.object(name).name.replace("_", " ")


def _expect(name: str, kind: str, allowed: tuple[str, ...], message: str) -> None:
    if kind not in allowed:
        raise InvalidGoal(message)
