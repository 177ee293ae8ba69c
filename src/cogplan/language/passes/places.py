"""Resolving places: where "next to", "under" and "in" a thing put an object, and what a place takes.

The scene keys read here (declared in domain.toml's [scene_keys]): ``beside``, ``under`` and ``inside``
name where things put next to, under or in an object go ("by the sink": the counter; "in the desk": a
drawer); ``takes`` and ``takes_words`` say a place takes only some things ("put the cup in the coffee
machine": a mug); ``otherwise`` says where what a place does not take goes ("the fork in the cabinet": a
drawer). Besides: a put verb's declared destination when none is said, where the object was ("put it
back"), and "from one table to another".

As a pass (`resolve_places`) the rules run on each candidate reading of a group, after the ground pass
and before the vessels pass; "back" is kept for the reading the choice keeps, for only then is it
known that the reading names no place of its own.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.errors import InvalidGoal, UnknownObject
from cogplan.language.passes.readings import ANOTHER, Candidate, GroupReading, OBJECT, SPLIT
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding
from cogplan.language.words.scene_keys import has_scene_key, scene_value
from cogplan.language.words.senses import VerbSense, declared_intent, takes_objects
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


def returns_to(sense: VerbSense, target: Grounding, scene: Scene) -> bool:
    """ "return to the table" after naming an object: the object goes back there (to a room, the robot does)."""
    return (sense.words[0] in scene.domain.verbs("returning") and target.ok and target.names[0] != scene.domain.role("operator")
            and all(takes_objects(n, scene) for n in target.names))


def resolve_places(group: GroupReading, context: Discourse) -> GroupReading:
    """The group with every candidate's destination resolved by the place rules, and for a reading whose
    words say "back" and name no place, where its object was."""
    return group.with_candidates(_placed(candidate, group, context) for candidate in group.candidates)


def _placed(candidate: Candidate, group: GroupReading, context: Discourse) -> Candidate:
    args = candidate.grounded
    assert args is not None
    if candidate.reading == OBJECT:
        args = _declared_destination(args, group.sense, context)
    elif candidate.reading == SPLIT:
        args = _by_place_rules(args, context)
    elif candidate.reading == ANOTHER:
        another = _another_than_where(args, candidate.phrase, context)
        if another is None:
            return replace(candidate, placed=args, sound=False)
        args = another
    if group.says_back and args.target is None and args.obj is not None and args.obj.ok:
        return replace(candidate, placed=args, goes_back=True, back=where_it_was(args.obj, context))
    return replace(candidate, placed=args)


def _declared_destination(args: Arguments, sense: VerbSense, context: Discourse) -> Arguments:
    """No place said: a put verb's declared destination, or the kind of place there that takes the object
    ("put away the fork": in a drawer)."""
    unsaid = unsaid_destination(sense, context) if sense.kind == "put" else None
    obj = args.obj
    placed = ("destination",) if unsaid is not None else ()
    if obj is not None and obj.ok and unsaid is not None and unsaid.ok:
        taking = place_that_takes(obj, unsaid, context)
        placed, unsaid = (*placed, *(("otherwise",) if taking is not unsaid else ())), taking
    return Arguments(obj, unsaid, None, args.recipient, unsaid_target=unsaid is not None, placed=placed)


def _by_place_rules(args: Arguments, context: Discourse) -> Arguments:
    """The destination said, moved by the place rules that apply ("next to", "in" a desk, what a place takes)."""
    obj, target, relation = args.obj, args.target, args.relation
    placed: tuple[str, ...] = ()
    if target is not None and target.ok and relation in PLACED_BY:
        placed, target, relation = (relation,), place_by(target, relation, context), None
    if target is not None and target.ok and relation == "in":
        target, placed = _by_rule(target, place_inside(target, context), placed, "inside")
    if obj is not None and obj.ok and target is not None and target.ok:
        obj, placed = _by_rule(obj, what_it_takes(obj, target, context), placed, "takes")
        target, placed = _by_rule(target, place_that_takes(obj, target, context), placed, "otherwise")
    return replace(args, obj=obj, target=target, relation=relation, placed=placed)


def _by_rule(before: Grounding, after: Grounding, placed: tuple[str, ...], rule: str) -> tuple[Grounding, tuple[str, ...]]:
    """`after`, and the place rules so far with `rule` added when it changed what `before` named."""
    return after, (*placed, rule) if after is not before else placed


def _another_than_where(args: Arguments, phrase: str, context: Discourse) -> Arguments | None:
    """ "move the phones from one table to another": to one of those things other than where the object is
    (the same one, when it is the only one: "from one end of the desk to the other"); None when the words
    name no such object or place."""
    obj, place = args.obj, args.target
    scene, state = context.grounding.scene, context.grounding.state
    if obj is None or place is None or not obj.ok or not place.ok or not all(takes_objects(n, scene) for n in place.names):
        return None
    where = {h for name in obj.names for h in holders(name, scene, state)}
    others = tuple(n for n in place.names if n not in where) or place.names
    why = f"{place.reason}; another than where {', '.join(obj.names)} is"
    destination = Grounding(phrase, others, reason=why, noun=place.noun, indefinite=len(others) > 1)
    return Arguments(obj, destination, None, args.recipient, placed=("another",))
