"""Emitting intents: a clause's settled arguments to the domain's intents, each phrase settled and recorded.

The last pass of a clause. Each phrase is settled (settling.py) and its reading recorded; the discourse
is returned with what was named (for "it" later), the last object, destination and recipient.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.errors import InvalidGoal
from cogplan.language.intent import Intent
from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.places import unsaid_destination
from cogplan.language.passes.settling import settle_grounding
from cogplan.language.passes.sharing import into_the_vessel_settled, mention_coordinated_objects, other_than_named
from cogplan.language.passes.vessels import one_vessel, them_in_their_vessel
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse, PhraseRecord
from cogplan.language.records.references import Grounding, Mention
from cogplan.language.words.function_words import TARGET_PREPOSITIONS
from cogplan.language.words.senses import PLACE_KINDS, VerbSense, role_intent_name, takes_objects
from cogplan.world import Scene
from cogplan.world.queries import template_predicate


def intents_for(
    sense: VerbSense, args: Arguments, context: Discourse, records: list[PhraseRecord]
) -> tuple[list[Intent], Discourse]:
    """The intents of one group's arguments, and the discourse with what they named (`records` gets why)."""
    scene = context.grounding.scene
    kind = sense.kind
    known = sense.intent if kind in ("take", "give", "find", "act") else None
    objects: tuple[tuple[str, ...], ...] = ()
    if args.obj is not None:
        objects, context = _resolve(args.obj, "object", context, records, known)
    if objects:
        names = tuple(n for group in objects for n in group)
        context = replace(context, last_object=Grounding(
            args.obj.phrase, names, len(objects) > 1, args.obj.reason, args.obj.noun, indefinite=len(names) > len(objects)
        ))
    if args.target is None and kind == "put" and args.obj is not None:
        args = replace(args, target=unsaid_destination(sense, context))
    targets: tuple[tuple[str, ...], ...] = ()
    if args.target is not None:
        targets, context = _resolve(args.target, "target", context, records)
    target = targets[0][0] if targets else None
    anywhere = targets[0] if len(targets) == 1 and len(targets[0]) > 1 else ()  # "in a cup"
    if args.target is not None and target is not None:
        # the one settled on: "put the phone in the bowl and place on the desk" moves that bowl
        settled = len(targets) == 1 and len(targets[0]) == 1
        context = replace(context, last_target=replace(args.target, names=targets[0]) if settled else args.target)
    context = replace(context, last_recipient=args.recipient)
    go, take, put, give = (role_intent_name(scene, role) for role in ("go", "take", "put", "give"))
    if (args.recipient or target == scene.domain.role("operator")) and give not in scene.domain.intents:
        raise InvalidGoal(f"the {scene.domain.name} domain has no one to hand things to; it can {context.grounding.command.capabilities}")
    if kind in PLACE_KINDS:
        return [Intent(go, None, target, any_target=anywhere)], context
    # "put a chilled apple in the sink": the states its words ask for, not when it is only sought
    states = args.obj.states if args.obj is not None and kind != "find" else ()
    if kind in ("find", "act"):
        relation = args.relation if target is not None else None
        held = []  # "with a book in hand": the book is held as well, in the same stage
        if args.contents is not None and kind == "act":
            take = role_intent_name(scene, "take")
            contents, context = _resolve(args.contents, "object", context, records)
            held = [_intent(take, group) for group in contents]
        acts = [_intent(sense.intent, group, target, relation, states=states) for group in objects] or [Intent(sense.intent, None)]
        afterwards, context = _put_afterwards(args, objects, put, context, records)
        return acts + held + afterwards, context
    if not objects:
        if target is not None and kind in ("take", "carry"):  # "move to the kitchen", "get to the sofa"
            return [Intent(go, None, target, any_target=anywhere)], context
        return [Intent(give if args.recipient else _default_intent(sense, scene), None, target, args.relation)], context
    intents: list[Intent] = []
    count = args.obj.count if args.obj is not None else 0
    if count > 1 and len(objects) > count and all(len(g) == 1 for g in objects) and target is not None and kind != "give":
        # "put two apples in the sink": any two of them, as one intent
        names = tuple(g[0] for g in objects)
        if takes_objects(target, scene) and target not in names:
            put_relation = _relation(put, target, args.relation, scene)
            return [Intent(put, names[0], target, put_relation, names, anywhere, states, count)], context
    carried = them_in_their_vessel(args, objects, target, context) if kind in ("put", "carry") else None
    if carried is not None:  # "grab the pan and the spatula, put them in the sink": the spatula in the pan
        vessel, rest = carried
        intents.append(_intent(put, (vessel,), target, _relation(put, target, args.relation, scene), anywhere))
        return intents + [_intent(put, group, vessel, _relation(put, vessel, None, scene)) for group in rest], context
    for group in objects:
        if args.contents is not None:
            group, held, context = _contents_intents(args, group, put, context, records)
            intents.extend(held)
            if len(objects) == 1 and context.last_object is not None:  # the vessel settled on is the one named
                context = replace(context, last_object=replace(context.last_object, names=group, indefinite=False))
        if target is None:
            verb = give if args.recipient else _default_intent(sense, scene)
            intents.append(_intent(verb, group, None, args.relation if verb == put else None, states=states))
        elif target == scene.domain.role("operator"):
            intents.append(_intent(give, group, states=states))
        elif not takes_objects(target, scene) and kind != "put":
            intents.extend([_intent(take, group, states=states), Intent(go, None, target, any_target=anywhere)])  # "to the kitchen"
        elif target in group:
            raise InvalidGoal(f"the {scene.object(target).noun} cannot be put in or on itself")
        else:
            intents.append(_intent(put, group, target, _relation(put, target, args.relation, scene), anywhere, states))
            if args.onward is not None:  # "in the mug on the desk": the mug goes on the desk too
                places, context = _resolve(args.onward, "target", context, records)
                for place in places:
                    vessels = anywhere or (target,)
                    intents.append(Intent(put, vessels[0], place[0], _relation(put, place[0], None, scene),
                                          vessels if len(vessels) > 1 else (), place if len(place) > 1 else ()))
    return intents, context


def _put_afterwards(
    args: Arguments, objects: tuple[tuple[str, ...], ...], put: str, context: Discourse, records: list[PhraseRecord]
) -> tuple[list[Intent], Discourse]:
    """The act's objects put where the words said they are, when they are not there yet."""
    if args.afterwards is None:
        return [], context
    scene = context.grounding.scene
    places, context = _resolve(args.afterwards, "target", context, records)
    if not places:
        return [], context
    place = places[0]
    return [_intent(put, group, place[0], _relation(put, place[0], None, scene), place if len(place) > 1 else ())
            for group in objects if place[0] not in group], context


def _contents_intents(
    args: Arguments, group: tuple[str, ...], put: str, context: Discourse, records: list[PhraseRecord]
) -> tuple[tuple[str, ...], list[Intent], Discourse]:
    """ "a mug with a fork in it": one mug (one that holds a fork already, else the first) and the fork in it."""
    scene = context.grounding.scene
    assert args.contents is not None
    contents, context = _resolve(args.contents, "object", context, records)
    if len(group) > 1:
        group = (one_vessel(group, [c for g in contents for c in g], context),)
    vessel = group[0]
    intents = [
        _intent(put, held, vessel, _relation(put, vessel, args.contents_relation, scene), states=args.contents.states)
        for held in contents if vessel not in held
    ]
    return group, intents, context


def _intent(
    verb: str, group: tuple[str, ...], target: str | None = None, relation: str | None = None,
    anywhere: tuple[str, ...] = (), states: tuple[str, ...] = (),
) -> Intent:
    """One intent on the object `group` names, or on any one of them when it holds several."""
    return Intent(verb, group[0], target, relation, group if len(group) > 1 else (), anywhere, states)


def _default_intent(sense: VerbSense, scene: Scene) -> str:
    """What a verb means with nothing said about where: "take the apple" is the take role."""
    if sense.kind == "carry":
        return role_intent_name(scene, "take")
    return sense.intent


def _relation(put: str, target: str, said: str | None, scene: Scene) -> str | None:
    """The position the put intent's goal gives for `target` ("on" for a surface) when its predicate is
    a preposition, else the relation the words said."""
    spec = scene.domain.intents.get(put)
    for template in spec.goals if spec is not None else ():
        if all(scene.is_a(target, kind) for role, kind in template.when.items() if role == "target"):
            for atom in template.atoms:
                predicate = template_predicate(atom)
                if predicate in scene.domain.position and (predicate,) in TARGET_PREPOSITIONS:
                    return predicate
    return said


def _resolve(
    grounding: Grounding, role: str, context: Discourse, records: list[PhraseRecord], intent: str | None = None
) -> tuple[tuple[tuple[str, ...], ...], Discourse]:
    """Settle a phrase (settling.py), record why, and return the discourse that remembers what it named."""
    groups, why = settle_grounding(grounding, context.grounding, context.choose, intent, context.goals_of,
                                   context.preferred)
    settled = tuple(n for group in groups for n in group)
    records.append(PhraseRecord(grounding.phrase, role, settled, why))
    if grounding.landmarks:  # "the ball from the sofa ... put it there": the sofa is a place mentioned
        context = context.with_mention(Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark"))
    any_one = len(groups) == 1 and len(settled) > 1
    return groups, context.with_mention(Mention(settled, (grounding.plural or len(settled) > 1) and not any_one, role, any_one))


def emit_intents(
    clause: Clause, arguments: Sequence[Arguments], context: Discourse
) -> tuple[list[Intent], list[PhraseRecord], Discourse]:
    """The intents pass: each group's intents, coordinated phrases naming different objects where they can."""
    records: list[PhraseRecord] = []
    intents: list[Intent] = []
    named: list[tuple[Grounding, tuple[str, ...]]] = []  # each group's object phrase and what it settled on
    mentioned_before = len(context.mentions)
    for args in arguments:
        args = other_than_named(args, named)
        args = into_the_vessel_settled(args, named)
        before = context.last_object
        found, context = intents_for(clause.sense, args, context, records)
        intents.extend(found)
        if args.obj is not None and context.last_object is not None and context.last_object is not before:
            named.append((args.obj, context.last_object.names))
    context = mention_coordinated_objects(context.mentions[mentioned_before:], context)
    return intents, records, context
