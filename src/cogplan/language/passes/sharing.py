"""Sharing across coordination: what coordinated groups of a clause leave out, they share.

"the red cup and the blue cup in the sink" share the sink; a group that is only a destination after a
vessel is where the vessel goes ("put a pen in a mug, on the desk"); a gapped or repeated verb takes
the last object or destination ("put the apple on the table and then on the counter"); a recipient
("get me ...") is shared by coordinated objects; coordinated phrases name different objects where they
can ("the toilet paper and an empty roll"); "a roll and a roll" of one kind is any two. "the red book and
the blue book" are one group for a later "them". The share pass (`share_coordinated`) runs on a clause's
groups as the group passes kept them, with the vessels that carry things named with them (vessels.py).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.places import returns_to
from cogplan.language.passes.vessels import carried_together, more_contents
from cogplan.language.records.annotated import Word, preposition_at
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding, Mention
from cogplan.language.words.function_words import DETERMINERS, SIDE_WORDS, TARGET_PREPOSITIONS
from cogplan.language.words.senses import CARRYING_KINDS, PLACE_KINDS, VerbSense, takes_objects
from cogplan.world.queries import is_graspable


def share_coordinated(clause: Clause, arguments: Sequence[Arguments], context: Discourse) -> tuple[Arguments, ...]:
    """The share pass: what coordinated groups leave out, and vessels that carry the others along."""
    sense = clause.sense
    shared = share_arguments(list(arguments), sense, clause, context)
    return tuple(two_of_a_kind(more_contents(carried_together(shared, sense, context), sense, context)))


def share_arguments(arguments: list[Arguments], sense: VerbSense, clause: Clause, context: Discourse) -> list[Arguments]:
    """Coordinated groups share what they leave out: "the red cup and the blue cup in the sink".

    A group that is only a destination, after one whose destination is a vessel, is where the
    vessel goes ("put a pen in a mug, on the desk"); after one with none, it is that one's
    ("put a plate with a pen on it, on the desk")."""
    arguments = list(arguments)
    scene = context.grounding.scene
    for k in range(len(arguments) - 1, 0, -1):
        args, before = arguments[k], arguments[k - 1]
        if args.obj is not None or args.target is None or sense.kind not in CARRYING_KINDS:
            continue
        if before.target is None:
            arguments[k - 1] = replace(before, target=args.target, relation=args.relation)
            del arguments[k]
        elif before.target.ok and before.onward is None and all(
                is_graspable(n, scene) and takes_objects(n, scene) for n in before.target.names):
            arguments[k - 1] = replace(before, onward=args.target)
            del arguments[k]
    shared = list(arguments)
    carries = sense.kind in CARRYING_KINDS
    for k, args in enumerate(shared):
        target, obj = args.target, args.obj
        said = [a.target for a in shared if a.target is not None and not a.unsaid_target]
        if args.unsaid_target and said:
            target = said[0]  # "put away the sponge and the pan in the cupboard": the cupboard, for both
        if target is None and (carries or sense.kind == "act"):
            later = [a.target for a in shared[k + 1 :] if a.target is not None]
            earlier = [a.target for a in shared[:k] if a.target is not None]
            if later or earlier:
                target = (later or earlier[::-1])[0]
            elif carries and clause.inherited_verb and context.last_target is not None:
                target = context.last_target
        if obj is None and k > 0 and sense.kind not in PLACE_KINDS:
            obj = shared[k - 1].obj
        elif obj is None and clause.inherited_verb and sense.kind not in PLACE_KINDS:
            obj = context.last_object  # "put the apple on the table and then on the counter"
        elif obj is None and args.target is not None and sense.kind == "put" and _holds_last_object(context):
            obj = context.last_target  # "put the phone in the bowl and place on the desk": the bowl, phone and all
        elif obj is None and args.target is not None and (sense.kind in ("put", "act") or returns_to(sense, args.target, scene)):
            obj = context.last_object  # "heat the cup and put in the cabinet", "wash the knife and return to the table"
        elif obj is None and sense.kind == "act" and not args.contents:
            obj = context.last_object  # "take a cup and fill with water"
        relation = args.relation if args.target is not None else next(
            (a.relation for a in shared if a.target is target and target is not None), None
        )
        # "get me the ball and the pen", "grab me the ball, then the pen"
        recipient = args.recipient or (shared[k - 1].recipient if k > 0 else clause.inherited_verb and context.last_recipient)
        shared[k] = replace(args, obj=obj, target=target, relation=relation, recipient=recipient)
    return shared


def two_of_a_kind(arguments: list[Arguments]) -> list[Arguments]:
    """ "a cardboard roll and a toilet paper roll" to one place, any of the same things each: any two of them."""
    merged: list[Arguments] = []
    for args in arguments:
        before = merged[-1] if merged else None
        if (before is not None and before.target is args.target and args.target is not None
                and _any_one(before.obj) and _any_one(args.obj) and set(before.obj.names) == set(args.obj.names)
                and len(args.obj.names) > 1 and not (before.contents or args.contents)):
            merged[-1] = replace(before, obj=replace(before.obj, plural=True, indefinite=False, count=2))
            continue
        merged.append(args)
    return merged


def _any_one(grounding: Grounding | None) -> bool:
    return grounding is not None and grounding.ok and grounding.indefinite and not grounding.plural and grounding.count < 2


def other_than_named(args: Arguments, named: list[tuple[Grounding, tuple[str, ...]]]) -> Arguments:
    """ "the toilet paper and an empty roll": coordinated phrases name different objects, when they can."""
    obj = args.obj
    if obj is None or not obj.ok or obj.plural:
        return args
    taken = {n for phrase, names in named if phrase is not obj for n in names}
    left = tuple(n for n in obj.names if n not in taken)
    if not left or len(left) == len(obj.names):
        return args
    why = f"{obj.reason}; not {', '.join(sorted(taken & set(obj.names)))}, named before"
    return replace(args, obj=replace(obj, names=left, reason=why))


def into_the_vessel_settled(args: Arguments, named: list[tuple[Grounding, tuple[str, ...]]]) -> Arguments:
    """ "a pan with a knife and a lettuce slice in the fridge": the slice goes in the pan the clause settled on."""
    for phrase, names in named:
        if args.target is phrase and len(names) == 1:
            return replace(args, target=replace(phrase, names=names, indefinite=False))
    return args


def mention_coordinated_objects(mentions: Sequence[Mention], context: Discourse) -> Discourse:
    """ "the red book and the blue book" are one group for a later "them"; of "a pen and a plate",
    the first pen stands for any one. The discourse, with that group named last."""
    objects = [m for m in mentions if m.role == "object"]
    names: list[str] = []
    for mention in objects:  # an any-one mention stands for one the others do not name
        free = [n for n in mention.names if n not in names]
        names.extend(free[:1] if mention.indefinite else free)
    if len(objects) > 1 and len(names) > 1:
        return context.with_mention(Mention(tuple(names), True, "object"))
    return context


def nearby_noun(groups: Sequence[tuple[Word, ...]], index: int, context: Discourse) -> str | None:
    """The noun of the nearest coordinated group (later ones first), else of the last object named."""
    vocabulary = context.grounding.command.vocabulary
    for other in [*groups[index + 1 :], *reversed(groups[:index])]:
        nouns = [vocabulary.noun_for(w.lower) or vocabulary.noun_for(w.lemma) for w in _before_preposition(other)]
        nouns = [n for n in nouns if n in vocabulary.nouns]
        if nouns:
            return nouns[-1]  # the head: "one full toilet paper roll" is a roll, not a toilet
    scene = context.grounding.scene
    for mention in reversed(context.mentions):
        if mention.role == "object":
            nouns = {scene.object(n).noun for n in mention.names}
            return nouns.pop() if len(nouns) == 1 else None
    return None


def _before_preposition(words: Sequence[Word]) -> Sequence[Word]:
    """The words of a group up to its first preposition: its object's phrase, where it has one."""
    for k in range(1, len(words)):
        if preposition_at(words, k, TARGET_PREPOSITIONS):
            return words[:k]
    return words


def says_which_side(words: Sequence[Word]) -> bool:
    """ "place two pillows on the chair, one on the left and one on the right": which of them goes on which side."""
    said = [w.lower for w in words]
    if said[:1] != ["one"] and said[:2] != ["the", "other"]:
        return False
    start = 1 if said[0] == "one" else 2
    found = preposition_at(words, start, TARGET_PREPOSITIONS)
    return found is not None and all(w in DETERMINERS or w in SIDE_WORDS for w in said[start + found[1] :])


def _holds_last_object(context: Discourse) -> bool:
    """Whether the last destination is a graspable vessel: what was put in it goes where it goes."""
    scene, target = context.grounding.scene, context.last_target
    return target is not None and target.ok and context.last_object is not None and all(
        is_graspable(n, scene) and takes_objects(n, scene) for n in target.names)
