"""Questions asked of a scene in a state: where a thing is, what holds it, which room it is in.

Everything here is read from the domain's declaration, so it holds for any domain:

==================  =========================================================================
``holders``         what a thing is ``on``/``in`` now: the [predicates] ``position`` atoms
``held``            what the robot holds: atoms of the predicate the ``take`` role's goal uses
``robot_place``     where the robot stands: atoms of the predicate the ``go`` role's goal uses
``room_of``         a ``room``-type object itself, furniture by its scene table, items by their
                    holder (or by the robot's place while held)
``related``         the fact that puts a thing in a relation to a landmark ("on the table")
``describe_object`` where a thing is, in words, for questions and errors
==================  =========================================================================
"""

from __future__ import annotations

from cogplan.world.atoms import Atom, WorldState
from cogplan.world.scene import Scene


def template_predicate(template: str) -> str:
    """The predicate of a goal template's atom: ``(not (open ?object))`` -> open."""
    words = [w for w in template.replace("(", " ").replace(")", " ").split() if w != "not"]
    return words[0] if words else ""


def role_predicate(scene: Scene, role: str) -> str | None:
    """The predicate of the first goal atom of the intent that a [roles] entry names, if any."""
    intent = scene.domain.intents.get(scene.domain.role(role))
    if intent is None or not intent.goals or not intent.goals[0].atoms:
        return None
    return template_predicate(intent.goals[0].atoms[0]) or None


def is_graspable(name: str, scene: Scene) -> bool:
    """Whether `name` is of the domain's graspable type (a subtype counts: a vessel is an item)."""
    graspable = scene.domain.role("graspable")
    return bool(graspable) and scene.is_a(name, graspable)


def holders(name: str, scene: Scene, state: WorldState) -> tuple[str, ...]:
    """What `name` is on or in now, by the domain's position predicates."""
    found = []
    for predicate in scene.domain.position:
        for atom in state.matching(predicate, name, None):
            if len(atom.args) == 2 and atom.args[1] not in found:
                found.append(atom.args[1])
    return tuple(found)


def position_of(name: str, scene: Scene, state: WorldState) -> Atom | None:
    """The first position atom that places `name`: ``(on red_cup counter)``."""
    for predicate in scene.domain.position:
        for atom in state.matching(predicate, name, None):
            if len(atom.args) == 2:
                return atom
    return None


def held(scene: Scene, state: WorldState) -> tuple[str, ...]:
    """The objects the robot holds now."""
    predicate = role_predicate(scene, "take")
    return tuple(atom.args[0] for atom in state.matching(predicate, None)) if predicate else ()


def robot_place(scene: Scene, state: WorldState) -> str | None:
    predicate = role_predicate(scene, "go")
    found = state.matching(predicate, None) if predicate else []
    return found[0].args[0] if found else None


def room_of(name: str, scene: Scene, state: WorldState, _seen: frozenset[str] = frozenset()) -> str | None:
    """The room a thing is in now: a room itself, furniture by the scene, items by what holds them."""
    room_type = scene.domain.role("room")
    if room_type and scene.is_a(name, room_type):
        return name
    if not is_graspable(name, scene):
        return scene.object(name).room
    seen = _seen | {name}
    for holder in holders(name, scene, state):
        if holder in scene.objects and holder not in seen:
            return room_of(holder, scene, state, seen)
    if name in held(scene, state):
        place = robot_place(scene, state)
        if place is not None and place in scene.objects and place not in seen:
            return room_of(place, scene, state, seen)
    return None


def related(name: str, relation: str, landmark: str, scene: Scene, state: WorldState) -> str | None:
    """The fact that puts `name` in `relation` to `landmark`, as text, or None.

    A room holds what is in it; other landmarks hold what a position atom puts on or in them;
    ``near`` also takes what shares the landmark's place, or what holds the landmark.
    """
    if name == landmark:
        return None
    room_type = scene.domain.role("room")
    if room_type and scene.is_a(landmark, room_type):
        return f"({name} in room {landmark})" if room_of(name, scene, state) == landmark else None
    for predicate in scene.domain.position:
        atom = Atom(predicate, (name, landmark))
        if atom in state:
            return str(atom)
    if relation == "near":
        return _beside(name, landmark, scene, state)
    return None


def _beside(name: str, landmark: str, scene: Scene, state: WorldState) -> str | None:
    """ "next to the bowl": what holds the bowl ("the counter next to it"), or what shares its place;
    "by the sink": the place the scene says things beside the sink stand on."""
    if landmark in scene.objects and scene.object(landmark).properties.get("beside") == name:
        return f"({name} beside {landmark})"
    for predicate in scene.domain.position:
        atom = Atom(predicate, (landmark, name))
        if atom in state:
            return str(atom)
        for placed in state.matching(predicate, landmark, None):
            if Atom(predicate, (name, placed.args[1])) in state:
                return f"({name} beside {landmark} {predicate} {placed.args[1]})"
    return None


def describe_object(name: str, scene: Scene, state: WorldState) -> str:
    """Where an object is, for questions and errors: "red_cup on the counter"."""
    obj = scene.object(name)
    if is_graspable(name, scene):
        atom = position_of(name, scene, state)
        if atom is not None:
            return f"{name} {atom.predicate} the {atom.args[1].replace('_', ' ')}"
        if name in held(scene, state):
            return f"{name} in the robot's hand"
        return name
    room_type = scene.domain.role("room")
    if obj.room and not (room_type and scene.is_a(name, room_type)):
        return f"{name} in the {obj.room.replace('_', ' ')}"
    return f"{name} ({scene.domain.phrase(obj.type)})"


def situation(name: str, scene: Scene, state: WorldState) -> tuple:
    """What an object is and every fact about it in `state`, with its own name left out: two closed,
    empty cabinets, or two eggs on one counter, are in the same situation."""
    obj = scene.object(name)
    facts = sorted((atom.predicate, tuple("?" if arg == name else arg for arg in atom.args))
                   for atom in state.facts if name in atom.args)
    return (obj.type, obj.noun, obj.colour, obj.names, obj.room, tuple(sorted(map(str, obj.properties.items()))),
            tuple(facts))
