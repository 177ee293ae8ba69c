"""Clearing a place: "take everything off the coffee table", "remove all the things from the counter", "clear the
table". The robot holds one thing at a time, so each thing there is moved, one after another, to where it
belongs: the place a household habit keeps it, else the nearest other surface with nothing on it (else the
nearest other surface). What goes where, and why, is said in the reading's notes and the run's account.

A clearing opens the command; what follows it ("… and wipe it") is read by the passes, "it" being the
place cleared. A phrase that names one thing ("take the cup off the table") is not a clearing: the
robot takes it, as ever.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Sequence

from cogplan.errors import UnknownObject
from cogplan.language.intent import Intent
from cogplan.language.readers.habits import Habit
from cogplan.language.records.references import Mention
from cogplan.language.words.scene_keys import scene_value
from cogplan.world import Scene, WorldState
from cogplan.world.queries import holders, is_graspable, room_of, template_predicate

_VERBS = r"(?:take|get|move|remove|clear|lift|carry)"
_SETS = (r"(?:everything|all(?: of)?(?: the| your| our)? ?(?:things|items|stuff|objects)?|every (?:thing|item|object)|"
         r"each (?:thing|item|object)|the (?:things|items|stuff|objects)|all (?:of )?(?:the |your |our )?[a-z]+s)")
_REST = r"(?P<rest>(?:\s*,\s*|\s+)(?:and\s+|then\s+|and\s+then\s+)[^.;!?]+)?"
_CLEAR = re.compile(
    rf"^(?:please\s+)?(?:{_VERBS}\s+(?P<what>{_SETS}|[a-z ]+?s)\s+(?P<off>off(?: of)?|from)\s+(?P<where>[^,.;!?]+?)"
    rf"|clear\s+(?:off\s+)?(?P<cleared>the\s+[^,.;!?]+?))(?:\s+(?:off|away))?{_REST}\s*[.!]?$", re.I)
_EVERYTHING = frozenset({"everything", "all", "all the things", "all things", "all of the things", "all the items",
                         "all the stuff", "all the objects", "every thing", "every item", "each thing", "each item",
                         "the things", "the items", "the stuff", "the objects"})

_PUTS_THEM = re.compile(r"^(?:please\s+)?(?:put|place|set|move|take|bring|carry|drop|leave|lay|give|hand|throw|toss|"
                        r"store|stow|return)\b", re.I)
_COUNTED = re.compile(r"^(?:two|three|four|both|2|3|4|a|an|one|some)\b")


@dataclass(frozen=True)
class Cleared:
    """The moves of one clearing (a stage of intents), why each thing goes where it does, what it named, what is left."""

    intents: tuple[Intent, ...]
    notes: tuple[str, ...]
    named: tuple[Mention, ...]
    rest: str


def read_clearing(text: str, scene: Scene, state: WorldState, habits: Sequence[Habit] = (),
                  kept: Sequence[str] = ()) -> Cleared | None:
    """The clearing `text` opens with, or None when it opens with none; `kept` are things the command says
    to leave where they are."""
    from cogplan.language.readers.phrases import ground_phrase

    match = _CLEAR.match(" ".join(text.strip().split()))
    if match is None:
        return None
    where_said = match.group("where") or match.group("cleared")
    place = ground_phrase(where_said, scene, state)
    if not place.ok or len(place.names) != 1 or is_graspable(place.names[0], scene):
        return None  # "clear the cup" or a place that is not one: for the passes to read or refuse
    source = place.names[0]
    there = tuple(n for n in scene.objects if is_graspable(n, scene) and source in holders(n, scene, state)
                  and n not in kept)
    what = (match.group("what") or "everything").lower()
    rest = _rest(match.group("rest"))
    if _PUTS_THEM.match(rest):
        return None  # "get two clocks from the desk and put them on the nightstand": carried somewhere said
    if what not in _EVERYTHING and (not (match.group("off") or "").startswith("off") or _COUNTED.match(what)):
        return None  # "get two clocks from the desk": taken, as ever; "take the books off the table" clears
    if what not in _EVERYTHING:
        named = ground_phrase(f"{what} on {where_said}", scene, state)
        if not named.ok or not named.plural:
            return None  # one thing taken off a place is held: the passes read it
        there = tuple(n for n in named.names if n in there)
    if not there:
        raise UnknownObject(f"there is nothing to take off the {_spoken(source)}", [source])
    put = scene.domain.role("put", "place")
    intents, notes = [], []
    for thing in there:
        targets, why = _destinations(thing, source, scene, state, habits)
        intents.append(Intent(put, obj=thing, target=targets[0], any_target=targets if len(targets) > 1 else ()))
        notes.append(f"the {_spoken(thing)} to the {' or the '.join(map(_spoken, targets))}, {why}")
    named = (Mention(there, len(there) > 1, "object"), Mention((source,), False, "object"))
    return Cleared(tuple(intents), tuple(notes), named, rest)


def _rest(rest: str | None) -> str:
    return re.sub(r"^(?:\s*,\s*|\s+)(?:and\s+then\s+|and\s+|then\s+)", "", rest or "").strip()


def _destinations(thing: str, source: str, scene: Scene, state: WorldState,
                  habits: Sequence[Habit]) -> tuple[tuple[str, ...], str]:
    """Where `thing` goes off `source`, and why: its habit's place, else the nearest free surface (any of those
    equally near, when the scene gives no positions to tell them apart)."""
    noun = scene.object(thing).noun
    for habit in reversed(tuple(habits)):
        if habit.covers(noun) and not habit.condition and habit.where != source:
            kept = "are kept" if habit.what.endswith("s") else "is kept"
            return (habit.where,), f"where {habit.what} {kept}"
    surfaces = _surfaces(scene, source)
    if not surfaces:
        raise UnknownObject(f"there is nowhere but the {_spoken(source)} to put the {_spoken(thing)}", [source])
    free = [s for s in surfaces if not _holds_anything(s, scene, state)]
    distances = {s: _distance(s, source, scene, state) for s in free or surfaces}
    nearest = min(distances.values())
    chosen = tuple(s for s, d in distances.items() if d == nearest)
    what = "surface" if len(chosen) == 1 else "surfaces"
    return chosen, f"the nearest free {what}" if free else f"the nearest {what}"


def _surfaces(scene: Scene, source: str) -> list[str]:
    """The places things are put on (the put intent's first position predicate), but the source and the floors."""
    spec = scene.domain.intents[scene.domain.role("put", "place")]
    on = scene.domain.position[0] if scene.domain.position else "on"
    kinds = [kind for goal in spec.goals for kind in goal.when.values()
             if goal.atoms and template_predicate(goal.atoms[0]) == on]
    found = [o.name for o in scene.objects.values() if o.name != source and not is_graspable(o.name, scene)
             and any(scene.is_a(o.name, kind) for kind in kinds)]
    off_floor = [name for name in found if scene.object(name).noun != "floor"]
    return off_floor or found


def _holds_anything(place: str, scene: Scene, state: WorldState) -> bool:
    return any(len(a.args) == 2 and a.args[1] == place for p in scene.domain.position for a in state.matching(p, None, None))


def _distance(place: str, source: str, scene: Scene, state: WorldState) -> tuple[int, float]:
    """Another room comes after every place of the source's room; within a room, by the scene's positions."""
    other_room = room_of(place, scene, state) != room_of(source, scene, state)
    here, there = scene_value(scene, place, "position"), scene_value(scene, source, "position")
    metres = math.dist(here[:2], there[:2]) if here and there else 0.0
    return int(other_room), metres


def _spoken(name: str) -> str:
    return name.replace("_", " ")
