"""Resolving places: where "next to", "under" and "in" a thing put an object, and what a place takes.

The scene keys read here (declared in domain.toml's [scene_keys]): ``beside``, ``under`` and ``inside``
name where things put next to, under or in an object go ("by the sink": the counter; "in the desk": a
drawer); ``takes`` and ``takes_words`` say a place takes only some things ("put the cup in the coffee
machine": a mug); ``otherwise`` says where what a place does not take goes ("the fork in the cabinet": a
drawer). Besides: a put verb's declared destination when none is said, where the object was ("put it
back"), "from one table to another", and a source that fits nothing left out.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.errors import InvalidGoal, UnknownObject
from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.phrases import ground, with_mentions
from cogplan.language.records.annotated import Word, preposition_at
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding
from cogplan.language.words.function_words import CARRYING_PREPOSITIONS, OTHER_WORDS, SOURCE_WORDS
from cogplan.language.words.scene_keys import has_scene_key, scene_value
from cogplan.language.words.senses import VerbSense, declared_intent, destination_types, takes_objects
from cogplan.world import Scene
from cogplan.world.queries import holders, is_graspable

# Destination relations read as a place of the scene's: the word for each, in messages.
PLACED_BY = {"beside": "next to", "under": "under"}


def place_by(landmark: Grounding, relation: str, context: Discourse) -> Grounding:
    """ "put the apple next to the bowl": on or in what holds the bowl; next to (or under) furniture, the
    place its scene says things beside (or under) it go ("by the sink": the counter; "under the coffee
    maker": the coffee maker), if it says one. Nothing goes under a graspable thing."""
    scene, state = context.grounding.scene, context.grounding.state
    found = tuple(dict.fromkeys(h for name in landmark.names for h in holders(name, scene, state) if relation == "beside"))
    if not all(is_graspable(n, scene) for n in landmark.names):
        found = _places_said(landmark.names, relation, scene)
    word = PLACED_BY[relation]
    if not found:
        said = landmark.phrase
        return Grounding(said, error=InvalidGoal(f"cogplan can put things where other things are, not {word} {said}"))
    why = f"{word} {', '.join(landmark.names)}: " + ("where it is" if relation == "beside" else "where its scene puts things")
    return Grounding(landmark.phrase, found, reason=f"{why}, {', '.join(found)}", noun=scene.object(found[0]).noun)


def place_inside(target: Grounding, context: Discourse) -> Grounding:
    """ "put the pen in the desk": in the place its scene says things put in it go (a drawer of it),
    when it says one; anything else is itself."""
    scene = context.grounding.scene
    found = _places_said(target.names, "inside", scene)
    if not found:
        return target
    why = f"in {', '.join(target.names)}: where its scene puts things, {', '.join(found)}"
    return Grounding(target.phrase, found, reason=why, noun=scene.object(found[0]).noun)


def _places_said(names: Sequence[str], key: str, scene: Scene) -> tuple[str, ...]:
    """Where the scene says things put `key` ("beside", "under", "inside") each of `names` go; none
    unless it says so for every one."""
    found = tuple(dict.fromkeys(str(scene_value(scene, n, key, "")) for n in names))
    return found if all(n in scene.objects for n in found) else ()


def what_it_takes(obj: Grounding, target: Grounding, context: Discourse) -> Grounding:
    """ "put the cup in the coffee machine": a place its scene says takes only some things (mugs)
    reads a word that names them ("cup") as them, when what the word named first is none of them."""
    scene = context.grounding.scene
    mentioned = {n for mention in (*context.mentions, *context.clause_mentions) for n in mention.names}
    if obj.reason.startswith("pronoun") or set(obj.names) & mentioned:
        return obj  # "chill the cup, put it in the coffee machine": the cup it was
    names = target.names
    if not all(has_scene_key(scene, n, "takes") for n in names) or not all(
            obj.noun in scene_value(scene, n, "takes_words", ()) for n in names):
        return obj
    taken = tuple(dict.fromkeys(t for n in names for t in scene_value(scene, n, "takes") if t in scene.objects))
    if not taken or set(obj.names) & set(taken):
        return obj
    # "put the towel in the sink", where the sink takes the hand towel but not the bath towel: those it takes of the noun
    taken = tuple(n for n in taken if scene.object(n).noun == obj.noun) or taken
    why = f"{obj.reason}; {', '.join(target.names)} takes only {', '.join(taken)}"
    return replace(obj, names=taken, reason=why)


def place_that_takes(obj: Grounding, target: Grounding, context: Discourse) -> Grounding:
    """ "put the fork in the cabinet" where cabinets take no cutlery: where its scene says what it does
    not take goes instead (``otherwise``: a drawer), the first kind of place there that takes it."""
    scene = context.grounding.scene
    names = target.names
    if not names or not all(has_scene_key(scene, n, "otherwise") for n in names):
        return target
    if any(set(obj.names) <= set(scene_value(scene, n, "takes", ())) for n in names):
        return target
    for group in scene_value(scene, names[0], "otherwise"):
        places = tuple(p for p in group if p in scene.objects and set(obj.names) <= set(scene_value(scene, p, "takes", ())))
        if places:
            why = f"{target.reason}; {', '.join(target.names)} take no {obj.noun}: {', '.join(places)}"
            return Grounding(target.phrase, places, reason=why, noun=scene.object(places[0]).noun, indefinite=len(places) > 1)
    return target


def unsaid_destination(sense: VerbSense, context: Discourse) -> Grounding | None:
    """ "throw away the can": where the verb's declared destination noun names, any one will do."""
    phrase = declared_intent(sense, context.grounding.scene).destination
    if not phrase:
        return None
    vocabulary, scene = context.grounding.command.vocabulary, context.grounding.scene
    noun = vocabulary.noun_for(phrase)
    names = vocabulary.name_phrases.get(phrase) or (vocabulary.nouns.get(noun, ()) if noun else ())
    verb = " ".join(sense.words)
    if not names:
        return Grounding(phrase, error=UnknownObject(
            f"'{verb}' puts things in the {phrase}, and scene {scene.name!r} has none; say where", []))
    why = f"'{verb}' puts it in the {phrase}" + ("; any one will do" if len(names) > 1 else "")
    return Grounding(phrase, names, reason=why, noun=noun or scene.object(names[0]).noun, indefinite=len(names) > 1)


def where_it_was(obj: Grounding, context: Discourse) -> Grounding | None:
    """Where the words said the object was ("from the fridge"), else where it is at the start."""
    scene, state = context.grounding.scene, context.grounding.state
    places = obj.landmarks or tuple(dict.fromkeys(h for name in obj.names for h in holders(name, scene, state)))
    if not places:
        return None
    why = f"'back': where {', '.join(obj.names)} was, {', '.join(places)}"
    return Grounding("back", places, reason=why, noun=scene.object(places[0]).noun, indefinite=len(places) > 1)


def one_to_another(words: list[Word], sense: VerbSense, context: Discourse) -> Arguments | None:
    """ "move the phones from one table to another": to one of those things other than where the object is
    (the same one, when it is the only one: "from one end of the desk to the other")."""
    start = next((k for k in range(1, len(words) - 3) if [w.lower for w in words[k : k + 2]] == ["from", "one"]), None)
    to = next((j for j in range(start + 3, len(words) - 1) if words[j].lower == "to"), None) if start is not None else None
    if to is None or not _says_another(words[to + 1 :]):
        return None
    scene, state = context.grounding.scene, context.grounding.state
    obj = ground(words[:start], sense, context)
    place = ground_noun_phrase(words[start + 2 : to], with_mentions(context), destination_types(scene))
    if not obj.ok or not place.ok or not all(takes_objects(n, scene) for n in place.names):
        return None
    where = {h for name in obj.names for h in holders(name, scene, state)}
    others = tuple(n for n in place.names if n not in where) or place.names
    why = f"{place.reason}; another than where {', '.join(obj.names)} is"
    phrase = " ".join(w.text for w in words[start:])
    return Arguments(obj, Grounding(phrase, others, reason=why, noun=place.noun, indefinite=len(others) > 1), None, False)


def _says_another(words: Sequence[Word]) -> bool:
    """ "another", "another one", "the other", "the next one": one more of what was named before."""
    said = [w.lower for w in words]
    if said[:1] == ["another"]:
        rest = said[1:]
    elif said[:1] in (["the"], ["a"]) and said[1:2] and said[1] in OTHER_WORDS:
        rest = said[2:]
    else:
        return False
    return rest in ([], ["one"])


def from_anywhere(words: list[Word], sense: VerbSense, context: Discourse) -> Grounding | None:
    """ "move the book from the night stand to the bed" with the book elsewhere: where it goes is what is
    asked, so where it was said to come from, fitting nothing, is left out."""
    start = next((k for k in range(1, len(words)) if words[k].lower in SOURCE_WORDS), None)
    if start is None or _carries_on(words[start + 1 :]):
        return None  # "from the stand to the chair at the table": a destination of its own follows
    found = ground(words[:start], sense, context)
    if not found.ok:
        return None
    said = " ".join(w.text for w in words[start:])
    return replace(found, reason=f"{found.reason}; '{said}' fits none: left out", relaxed=True)


def _carries_on(words: list[Word]) -> bool:
    """Whether the words hold a carrying preposition of their own ("to the chair"), not one of "next to"."""
    return any(preposition_at(words, k, CARRYING_PREPOSITIONS) and words[k - 1].lower not in ("next", "close")
               for k in range(1, len(words)))


def returns_to(sense: VerbSense, target: Grounding, scene: Scene) -> bool:
    """ "return to the table" after naming an object: the object goes back there (to a room, the robot does)."""
    return (sense.words[0] in scene.domain.verbs("returning") and target.ok and target.names[0] != scene.domain.role("operator")
            and all(takes_objects(n, scene) for n in target.names))
