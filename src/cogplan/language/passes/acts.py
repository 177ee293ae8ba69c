"""Reading an ``act`` verb's words: its object, and where or with what it is done.

"in the microwave" (or "with the microwave") is kept as the act's target when it fits the intent's
target types, else it narrows the object ("clean the table in the living room"); "heat the egg inside
the bin", said of an egg not in the bin, puts it there afterwards; "turn on the lamp with a book in
hand" holds the book meanwhile.
"""

from __future__ import annotations

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.phrases import can_act_with, ground, with_mentions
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


def read_act(words: list[Word], sense: VerbSense, context: Discourse) -> Arguments:
    """An object, and where or with what ("in the microwave", "with the microwave") when that
    phrase fits the intent's target types; an instrument that does not fit is left out."""
    scene = context.grounding.scene
    target_types = scene.domain.intents[sense.intent].target_types
    for k in range(0, len(words) if target_types else 0):
        if words[k].lower in INSTRUMENT_PREPOSITIONS or (words[k].lower in NEAR_PREPOSITIONS and k > 0):
            key, length, relation = (words[k].lower,), 1, words[k].lower
        elif (found := preposition_at(words, k, TARGET_PREPOSITIONS)) is not None:
            key, length = found
            relation = TARGET_PREPOSITIONS[key]
        else:
            continue
        place = without_instrument(words[k + length :])
        while len(place) > 1 and place[-1].lower in WORKING_WORDS:
            place = place[:-1]  # "with the lamp on"
        if not place:
            continue
        target = ground_noun_phrase(place, with_mentions(context), target_types)
        if not target.ok or not all(scene.is_a(n, *target_types) and can_act_with(sense, n, scene) for n in target.names):
            if relation in ("on", "in") and (later := _act_then_put(words, k, place, sense, context)) is not None:
                return later
            continue  # "clean the table in the living room", "heat the egg in the bin": it says which one
        obj = ground(without_instrument(words[:k]), sense, context) if k else None  # "and cool in the fridge"
        if obj is None or obj.error is None:
            return Arguments(obj, target, relation, False)
    words, held = _held_in_hand(words, context)
    if held is None and not target_types and not _acts_on_graspables(sense, scene):
        words, held = _held_with(words, context)  # "turn on a lamp with a watch"; not "cut the tomato with the knife"
    words = [] if words and words[0].lower in INSTRUMENT_PREPOSITIONS else without_instrument(words)  # "fill with water"
    return Arguments(ground(words, sense, context) if words else None, None, None, False, held)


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
