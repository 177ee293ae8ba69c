"""Shorthand a person uses at a robot that names no place: "put it down", "drop it here", "leave it
there" put what is held where the robot is (the floor of its room when it stands at nothing to put on)."""

from __future__ import annotations

import re
from typing import Sequence

from cogplan.errors import UnknownObject
from cogplan.language.intent import Intent
from cogplan.language.records.references import Mention
from cogplan.world import Scene, WorldState
from cogplan.world.queries import held, robot_place

# verb, what (a pronoun or a phrase), and a word saying "where I am" rather than a place.
_SHORTHAND = re.compile(
    r"^(?:please |now |ok |okay |just )*(?:put|set|drop|leave|place|lay)\s+(?P<what>.+?)\s+"
    r"(?:back )?(?:down|here|there|right here|right there|down here|down there)(?: now| please)?[.!]*$")
_PRONOUNS = {"it", "that", "this", "them", "those", "these", "everything"}


def read_shorthand(text: str, scene: Scene, state: WorldState,
                   mentions: Sequence = ()) -> tuple[tuple[tuple[Intent, ...], ...], tuple[Mention, ...]] | None:
    """The stages of intents of a put-down shorthand (one stage: each thing put there) and what it named
    (the place, then the things, for "it" next); None when `text` is not one (it names a place, or is
    another command).

    What is put down is what the robot holds ("it"), or the held thing a phrase names; the place is
    where the robot stands if things can be put on or in it, else the floor of the robot's room. With
    nothing held, or nowhere here to put it, the rules read the command (and say what it lacks).
    """
    sentence = " ".join(text.lower().replace(",", " ").split())
    match = _SHORTHAND.match(sentence)
    if match is None:
        return None
    if re.search(r"\bthere\b", sentence) and any(m.role in ("target", "landmark") for m in mentions):
        return None  # "there" is the place named before: "what is on the sofa?" … "put it there"
    what = match.group("what")
    holding = held(scene, state)
    if not holding:
        return None  # nothing in hand: "put the knife down" is for the rules to read (or refuse)
    things = holding if what in _PRONOUNS else _named_held(what, scene, state, mentions, holding)
    place = _where_to_put(scene, state) if things else None
    if place is None:
        return None
    stages = (tuple(_put(thing, place, scene) for thing in things),)
    return stages, (Mention((place,), False, "target"), Mention(tuple(things), len(things) > 1, "object"))


def _named_held(phrase: str, scene: Scene, state: WorldState, mentions: Sequence, holding: Sequence[str]):
    from cogplan.language.readers.phrases import ground_phrase

    grounding = ground_phrase(phrase, scene, state, mentions)
    if not grounding.names:
        raise grounding.error or UnknownObject(f"there is no '{phrase}' here", [])  # as the rules would say
    chosen = tuple(name for name in grounding.names if name in holding)
    return chosen if grounding.plural else chosen[:1]  # none held: not the shorthand


def _where_to_put(scene: Scene, state: WorldState) -> str | None:
    """Where the robot stands, if things go on or in it; else the floor of the robot's room, if it has one."""
    place = robot_place(scene, state)
    targets = scene.domain.intents[scene.domain.role("put", "place")].target_types
    if place is not None and scene.is_a(place, *targets):
        return place
    room = place if place is not None and scene.is_a(place, scene.domain.role("room") or "room") else \
        (scene.room_of(place) if place is not None else None)
    floors = [obj.name for obj in scene.objects.values()
              if obj.noun == "floor" and obj.room == room and scene.is_a(obj.name, *targets)]
    return floors[0] if floors else None


def _put(thing: str, place: str, scene: Scene) -> Intent:
    return Intent(scene.domain.role("put", "place"), obj=thing, target=place)
