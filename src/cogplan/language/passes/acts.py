"""Reading an ``act`` verb's words: the prepositions that may say where or with what it is done, and grounding each.

The frame pass proposes each preposition ("in the microwave", "with the microwave") as a candidate,
then the object alone. The ground pass grounds them in that order: the first whose phrase fits the
intent's target types and whose object is found is the act's target; one that does not fit narrows
the object instead ("clean the table in the living room"), or, said of an object not there, is where
it goes afterwards ("heat the egg inside the bin"). With none, the object is all the words, and
"turn on the lamp with a book in hand" holds the book meanwhile.
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.phrases import can_act_with, ground, with_mentions
from cogplan.language.passes.readings import ACT, ACT_AT, Candidate, GroupReading
from cogplan.language.records.annotated import Word, preposition_at, without_instrument
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding
from cogplan.language.words.function_words import (
    INSTRUMENT_PREPOSITIONS,
    NEAR_PREPOSITIONS,
    TARGET_PREPOSITIONS,
    WORKING_WORDS,
)
from cogplan.language.words.senses import VerbSense, destination_types, object_types, role_intent_name, takes_objects
from cogplan.world import Scene
from cogplan.world.queries import is_graspable


def act_candidates(words: list[Word], sense: VerbSense, scene: Scene) -> list[Candidate]:
    """Each preposition that may say where or with what the act is done, with the place it names, then the object alone."""
    target_types = scene.domain.intents[sense.intent].target_types
    found: list[Candidate] = []
    for k in range(0, len(words) if target_types else 0):
        if words[k].lower in INSTRUMENT_PREPOSITIONS or (words[k].lower in NEAR_PREPOSITIONS and k > 0):
            key, length, relation = (words[k].lower,), 1, words[k].lower
        elif (at := preposition_at(words, k, TARGET_PREPOSITIONS)) is not None:
            key, length = at
            relation = TARGET_PREPOSITIONS[key]
        else:
            continue
        place = without_instrument(words[k + length :])
        while len(place) > 1 and place[-1].lower in WORKING_WORDS:
            place = place[:-1]  # "with the lamp on"
        if place:
            found.append(Candidate(ACT_AT, tuple(words[:k]), tuple(place), key, relation))
    return [*found, Candidate(ACT, object_words=tuple(words))]


def ground_act_at(candidate: Candidate, group: GroupReading, context: Discourse) -> Candidate:
    """The act done in or with what the phrase names, when that fits its target types (sound); one said of an
    object not there, where it goes afterwards; else not sound ("clean the table in the living room": which one)."""
    sense, scene = group.sense, context.grounding.scene
    target_types = scene.domain.intents[sense.intent].target_types
    place, k = list(candidate.target_words), len(candidate.object_words)
    target = ground_noun_phrase(place, with_mentions(context), target_types)
    if not target.ok or not all(scene.is_a(n, *target_types) and can_act_with(sense, n, scene) for n in target.names):
        later = _act_then_put(list(group.words), k, place, sense, context) if candidate.relation in ("on", "in") else None
        if later is not None:
            return replace(candidate, grounded=later)
        return replace(candidate, grounded=Arguments(None, target, candidate.relation, False), sound=False)
    obj = ground(without_instrument(list(candidate.object_words)), sense, context) if k else None  # "and cool in the fridge"
    return replace(candidate, grounded=Arguments(obj, target, candidate.relation, False), sound=obj is None or obj.error is None)


def ground_act(candidate: Candidate, group: GroupReading, context: Discourse) -> Candidate:
    """The act's object alone: an instrument that does not fit is left out, a thing held meanwhile kept."""
    sense, scene = group.sense, context.grounding.scene
    words, held = _held_in_hand(list(candidate.object_words), context)
    if held is None and not scene.domain.intents[sense.intent].target_types and not _acts_on_graspables(sense, scene):
        words, held = _held_with(words, context)  # "turn on a lamp with a watch"; not "cut the tomato with the knife"
    words = [] if words and words[0].lower in INSTRUMENT_PREPOSITIONS else without_instrument(words)  # "fill with water"
    return replace(candidate, grounded=Arguments(ground(words, sense, context) if words else None, None, None, False, held))


def _act_then_put(words: list[Word], k: int, place: list[Word], sense: VerbSense, context: Discourse) -> Arguments | None:
    """ "heat the egg inside the bin", "cool the pan on the stove": where the words put an object it is not at
    (a place it could go, and no instrument) is where it goes after the act."""
    if k == 0:
        return None
    scene = context.grounding.scene
    said = ground(without_instrument(words), sense, context)  # the object where the words say it is
    if not said.relaxed:
        return None  # "clean the table in the living room", "heat the egg on the table": which one
    obj = ground(without_instrument(words[:k]), sense, context)
    destination = ground_noun_phrase(place, with_mentions(context), destination_types(scene))
    if not obj.ok or not destination.ok or not all(takes_objects(n, scene) for n in destination.names):
        return None
    return Arguments(obj, None, None, False, afterwards=destination)


def _held_in_hand(words: list[Word], context: Discourse) -> tuple[list[Word], Grounding | None]:
    """ "turn on the lamp with a book in hand": the words without it, and the book, to be held meanwhile."""
    for k in range(1, len(words) - 2):
        if words[k].lower != "with":
            continue
        for j in range(k + 2, len(words)):
            if words[j].lower in ("hand", "hands") and words[j - 1].lower in ("in", "your", "the", "its", "my"):
                start = j - 1 if words[j - 1].lower == "in" else j - 2
                if start <= k + 1 or words[start].lower != "in":
                    break
                scene = context.grounding.scene
                held = ground_noun_phrase(words[k + 1 : start], with_mentions(context), object_types(_take_sense(scene), scene))
                if held.ok and all(is_graspable(n, scene) for n in held.names):
                    return words[:k] + words[j + 1 :], held
                break
    return words, None


def _acts_on_graspables(sense: VerbSense, scene: Scene) -> bool:
    graspable = scene.domain.role("graspable")
    return any(graspable and scene.domain.is_a(kind, graspable) for kind in scene.domain.intents[sense.intent].object_types)


def _held_with(words: list[Word], context: Discourse) -> tuple[list[Word], Grounding | None]:
    """ "turn on a lamp with a watch": for a verb of furniture that takes no instrument, a graspable thing it is done with is held."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        if words[k].lower == "with":
            held = ground_noun_phrase(words[k + 1 :], with_mentions(context), object_types(_take_sense(scene), scene))
            if held.ok and all(is_graspable(n, scene) for n in held.names):
                return words[:k], held
            break
    return words, None


def _take_sense(scene: Scene) -> VerbSense:
    take = role_intent_name(scene, "take")
    return VerbSense((take,), take, scene.domain.intents[take].kind)
