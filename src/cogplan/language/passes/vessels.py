"""Vessels and their contents: what a graspable vessel is said to hold, and what it carries along.

"a mug with a fork in it" is a mug, with a fork to go in it; "a pan, with a spoon in it," is one group.
A vessel whose scene says it ``carries_along`` (a scene key), named with a smaller thing going to the same
place, carries it there ("move a plate and a knife to the sink"), as does what is named after what it
holds ("the plate with a knife and a tomato in the fridge"); a thing said to be in such a vessel where it
is not goes in it ("move a knife in a mug to the sink"); "the plate on the table" where no plate is there
is a vessel and where it goes in turn; a thing said to come from where it is not, with no vessel to carry
it, is read without that source ("source left out").

As a pass (`infer_vessels`) the rules run on each candidate reading of a group, after the places pass;
the choice compares the readings before what their object is said to hold is added (`with_contents`).
The rules across a clause's groups (`carried_together`, `more_contents`) run in the share pass.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.phrases import ground, with_mentions
from cogplan.language.passes.readings import Candidate, GroupReading, SPLIT
from cogplan.language.records.annotated import Word, preposition_at
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding
from cogplan.language.words.function_words import (
    CARRYING_PREPOSITIONS,
    CONTENT_VERBS,
    CONTENT_WORDS,
    SOURCE_WORDS,
    TARGET_PREPOSITIONS,
)
from cogplan.language.words.scene_keys import scene_value
from cogplan.language.words.senses import CARRYING_KINDS, VerbSense, destination_types, object_types, takes_objects
from cogplan.world import Scene
from cogplan.world.queries import is_graspable


def split_contents(words: list[Word]) -> tuple[list[Word], list[Word], str | None]:
    """The words without what a vessel holds, those words, and the relation said: "a mug with a fork
    in it on the counter" -> "a mug on the counter", "a fork", "in"."""
    for k in range(1, len(words) - 1):
        skip = 1 if words[k].lower in CONTENT_WORDS else 0
        if words[k].lower in ("that", "which") and words[k + 1].lower in CONTENT_VERBS:
            skip = 2
        if not skip:
            continue
        rest = words[k + skip :]
        for j in range(1, len(rest)):
            found = preposition_at(rest, j, TARGET_PREPOSITIONS)
            if found is None:
                continue
            after = j + found[1]
            if after < len(rest) and rest[after].lower in ("it", "them"):  # "with a fork in it"
                return words[:k] + rest[after + 1 :], rest[:j], TARGET_PREPOSITIONS[found[0]]
            return words[:k] + rest[j:], rest[:j], None
        return words[:k], rest, None
    return words, [], None


def with_contents(
    args: Arguments, held: list[Word], relation: str | None, sense: VerbSense, context: Discourse
) -> Arguments:
    """Keep what the object holds when the object is a vessel and the words name graspable things."""
    if not held or args.obj is None or not args.obj.ok:
        return args
    scene = context.grounding.scene
    if not all(takes_objects(n, scene) and is_graspable(n, scene) for n in args.obj.names):
        return _with_its_vessel(args, held, sense, context)  # "put the knife with the fork in the drawer": together
    contents = ground_noun_phrase(held, with_mentions(context), object_types(sense, scene))
    if not contents.ok or not all(is_graspable(n, scene) for n in contents.names):
        return args
    return replace(args, contents=contents, contents_relation=relation)


def _with_its_vessel(args: Arguments, held: list[Word], sense: VerbSense, context: Discourse) -> Arguments:
    """ "put a knife with a plate in the sink": a thing put somewhere with a vessel that carries things
    along goes in the vessel, and the vessel there (as "a plate and a knife" do)."""
    scene = context.grounding.scene
    if sense.kind not in ("put", "carry") or args.target is None or not args.target.ok:
        return args
    vessel = ground_noun_phrase(held, with_mentions(context), object_types(sense, scene))
    if not _carries_along(vessel, scene) or any(n in vessel.names for n in args.target.names):
        return args
    return replace(args, obj=vessel, contents=args.obj, contents_relation=None)


def carried_in(words: list[Word], sense: VerbSense, context: Discourse) -> tuple[Grounding, Grounding, str] | None:
    """A thing said to be in a vessel that carries things along ("a knife in a mug"), where it is not:
    the vessel, the thing to go in it, and how."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        found = preposition_at(words, k, TARGET_PREPOSITIONS)
        if found is None or TARGET_PREPOSITIONS[found[0]] not in ("in", "on"):
            continue
        vessel = ground(words[k + found[1] :], sense, context)
        if not _carries_along(vessel, scene):
            return None
        item = ground(words[:k], sense, context)
        if not item.ok or any(takes_objects(n, scene) for n in item.names):
            return None
        return vessel, item, TARGET_PREPOSITIONS[found[0]]
    return None


def chained_destination(words: list[Word], context: Discourse) -> tuple[Grounding, Grounding] | None:
    """ "the plate on the table" where no plate is on the table: a vessel, and where it goes in turn."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        found = preposition_at(words, k, TARGET_PREPOSITIONS)
        if found is None or TARGET_PREPOSITIONS[found[0]] not in ("on", "in"):
            continue
        vessel = ground_noun_phrase(words[:k], with_mentions(context), destination_types(scene))
        if not vessel.ok or not all(takes_objects(n, scene) and is_graspable(n, scene) for n in vessel.names):
            continue
        place = ground_noun_phrase(words[k + found[1] :], with_mentions(context), destination_types(scene))
        if place.ok and all(takes_objects(n, scene) and n not in vessel.names for n in place.names):
            return vessel, place
    return None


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


def _carries_along(grounding: Grounding | None, scene: Scene) -> bool:
    return grounding is not None and grounding.ok and all(_carries_things_along(n, scene) for n in grounding.names)


def _carries_things_along(name: str, scene: Scene) -> bool:
    """A graspable vessel whose scene says things named with it travel in it."""
    return is_graspable(name, scene) and takes_objects(name, scene) and bool(scene_value(scene, name, "carries_along"))


def one_vessel(vessels: Sequence[str], contents: Sequence[str], context: Discourse) -> str:
    """Of vessels any one of which will do, one that holds some of `contents` already, else the first."""
    scene, state = context.grounding.scene, context.grounding.state
    holding = [v for v in vessels if any(state.matching(p, c, v) for p in scene.domain.position for c in contents)]
    return (holding or list(vessels))[0]


def with_contents_joined(groups: Sequence[tuple[Word, ...]]) -> list[tuple[Word, ...]]:
    """ "put a pan, with a spoon in it, on the table": a group saying what the one before holds is part of it;
    "in it" after a vessel said to hold something points back at it."""
    joined: list[tuple[Word, ...]] = []
    for group in groups:
        if joined and len(group) > 1 and group[0].lower in CONTENT_WORDS:
            joined[-1] = (*joined[-1], *group)
        elif joined and any(w.lower in CONTENT_WORDS for w in joined[-1][1:]):
            joined.append(_without_in_it(group))  # "a pan with a knife and a tomato in it": the tomato in the pan too
        else:
            joined.append(tuple(group))
    return joined


def _without_in_it(group: Sequence[Word]) -> tuple[Word, ...]:
    """The group without "in it" / "on it", which points back at the vessel said to hold it."""
    for k in range(1, len(group) - 1):
        if group[k + 1].lower == "it" and TARGET_PREPOSITIONS.get((group[k].lower,)) in ("in", "on"):
            return (*group[:k], *group[k + 2 :])
    return tuple(group)


def carried_together(arguments: list[Arguments], sense: VerbSense, context: Discourse) -> list[Arguments]:
    """ "move a plate and a knife to the sink": where the vessel's type says things named with it travel
    in it (the scene's ``carries_along``), the other things go in the vessel and the vessel to the place."""
    if sense.kind not in ("put", "carry") or len(arguments) < 2:
        return arguments
    scene = context.grounding.scene
    target = arguments[0].target
    if (target is None or not target.ok or any(a.contents or a.onward for a in arguments)
            or any(a.target is None or a.target.names != target.names for a in arguments)):
        return arguments
    vessels = [a for a in arguments if _carries_along(a.obj, scene)]
    if len(vessels) != 1:
        return arguments
    vessel = vessels[0]
    others = [a.obj for a in arguments if a is not vessel]
    if any(o is None or not o.ok or any(not is_graspable(n, scene) or takes_objects(n, scene) for n in o.names) for o in others):
        return arguments
    if any(n in vessel.obj.names for n in target.names):
        return arguments
    if len(others) == 1:
        return [replace(vessel, contents=others[0], contents_relation=None)]
    # "a knife, a tomato slice and a pan into the fridge": one vessel (one holding some of them already,
    # else the first), the rest into it
    chosen = one_vessel(vessel.obj.names, [n for o in others for n in o.names], context)
    one = replace(vessel.obj, names=(chosen,), indefinite=False)
    return [replace(vessel, obj=one), *(replace(a, target=one, relation=None) for a in arguments if a is not vessel)]


def more_contents(arguments: list[Arguments], sense: VerbSense, context: Discourse) -> list[Arguments]:
    """ "the plate with a knife and a tomato slice in the fridge": what follows a vessel said to hold
    something, going where it goes, goes in it too (where the vessel ``carries_along``)."""
    if sense.kind not in ("put", "carry"):
        return arguments
    scene = context.grounding.scene
    found = list(arguments)
    for k in range(1, len(found)):
        vessel, args = found[k - 1], found[k]
        if (vessel.contents is None or vessel.target is None or args.target is not vessel.target
                or not _carries_along(vessel.obj, scene) or args.obj is None or not args.obj.ok
                or any(takes_objects(n, scene) for n in args.obj.names)):
            continue
        found[k] = replace(args, target=vessel.obj, relation=vessel.contents_relation, contents=None, onward=None)
    return found


def them_in_their_vessel(
    args: Arguments, objects: tuple[tuple[str, ...], ...], target: str | None, context: Discourse
) -> tuple[str, list[tuple[str, ...]]] | None:
    """A pronoun for several things, one of them a vessel that carries things along, put in one place:
    the vessel, and the rest that go in it (as "move a plate and a knife to the sink" does)."""
    scene = context.grounding.scene
    if (args.obj is None or not args.obj.reason.startswith("pronoun") or len(objects) < 2 or target is None
            or args.contents is not None or not takes_objects(target, scene)):
        return None
    vessels = [g for g in objects if len(g) == 1 and _carries_things_along(g[0], scene)]
    if len(vessels) != 1 or target in vessels[0]:
        return None
    rest = [g for g in objects if g is not vessels[0]]
    if any(not is_graspable(n, scene) or takes_objects(n, scene) for g in rest for n in g):
        return None
    return vessels[0][0], rest


def infer_vessels(group: GroupReading, context: Discourse) -> GroupReading:
    """The group with every candidate's vessels and contents inferred; what the choice compares is each
    reading before what its object is said to hold is added."""
    return group.with_candidates(_carried(candidate, group, context) for candidate in group.candidates)


def _carried(candidate: Candidate, group: GroupReading, context: Discourse) -> Candidate:
    args = candidate.placed
    assert args is not None
    if candidate.reading == SPLIT:
        args = _vessel_rules(args, candidate, group.sense, context)
    held = with_contents(args, list(candidate.held), candidate.held_relation, group.sense, context)
    return replace(candidate, carried=held, scored=args)


def _vessel_rules(args: Arguments, candidate: Candidate, sense: VerbSense, context: Discourse) -> Arguments:
    """A destination that fits nothing read as a vessel and where it goes ("the plate on the table"); an object
    said to be in a vessel it is not in, put in it ("a knife in a mug"); else said to come from a place it is
    not at, with that source left out."""
    obj, target, relation, placed = args.obj, args.target, args.relation, args.placed
    if target is not None and (target.error is not None or target.relaxed) and sense.kind in CARRYING_KINDS:
        chained = chained_destination(list(candidate.target_words), context)
        if chained is not None:
            return Arguments(obj, chained[0], relation, args.recipient, onward=chained[1], placed=(*placed, "onward"))
    misplaced = obj is not None and (obj.error is not None or obj.relaxed)
    if misplaced and target is not None and target.ok and sense.kind in CARRYING_KINDS:
        # only before "to": "put the box on a plate on the table" is the plate's own destination
        carried = carried_in(list(candidate.object_words), sense, context) if candidate.preposition in CARRYING_PREPOSITIONS else None
        if carried is not None:  # "move a knife in a mug to the sink" with no knife in a mug
            return Arguments(carried[0], target, relation, args.recipient, contents=carried[1],
                             contents_relation=carried[2], placed=placed)
        if obj.error is not None:
            left_out = from_anywhere(list(candidate.object_words), sense, context) or obj
            obj, placed = left_out, (*placed, "source left out") if left_out is not obj else placed
    return replace(args, obj=obj, placed=placed)
