"""Keeping one reading of a group once the ground, places and vessels passes have read every candidate.

A decisive reading ("from one table to another", an act's "in the microwave") wins when its passes
found it sound, the first in the order proposed. Otherwise the splits compete by score: a split with
no errors, a destination found, one that can take the object ("the table in the living room" over
"the living room"), one of a type the verb's own intent takes, a settled object and destination,
then the later split. The reading kept gets what was left for it: the states its words ask of its
object ("a bowl of water"), where the object was when they say "back" and it names no place, and an
act's "it" narrowed to what the act can be done to.
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.language.passes.readings import Candidate, GroupReading
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.words.senses import VerbSense, declared_intent, takes_objects


def keep_reading(group: GroupReading, context: Discourse) -> GroupReading:
    """The group with the reading it keeps, and its arguments with what was left for that reading applied."""
    kept = next((c for c in group.candidates if c.decisive and c.sound), None)
    if kept is None:
        scored = [c for c in group.candidates if not c.decisive]
        assert scored, "the frame pass proposes a reading that is not decisive for every group"
        kept = max(enumerate(scored), key=lambda found: _score(found[1], found[0], group.sense, context))[1]
    args = kept.args
    if group.states and args.obj is not None and args.obj.ok:
        args = replace(args, obj=replace(args.obj, states=tuple(dict.fromkeys((*args.obj.states, *group.states)))))
    if kept.goes_back:
        args = replace(args, target=kept.back, placed=(*args.placed, "back"))
    if kept.narrowed is not None and args.obj is not None:
        args = replace(args, obj=replace(kept.narrowed, states=args.obj.states))
    if group.only_object:  # "slice and heat the tomato": the words are heat's, the object slice's too
        args = Arguments(args.obj, None, None, False)
    return replace(group, kept=kept, arguments=args)


def _score(candidate: Candidate, position: int, sense: VerbSense, context: Discourse) -> tuple:
    """How good a split is (see the module); `position` its place among the splits."""
    args = candidate.scored or candidate.args
    no_errors = all(g is None or g.error is None for g in (args.obj, args.target))
    target_fits = args.target is not None and args.target.ok
    scene = context.grounding.scene
    holds_things = target_fits and all(takes_objects(n, scene) for n in args.target.names)
    object_settled = args.obj is not None and args.obj.ok and not args.obj.ambiguous
    target_settled = args.target is not None and args.target.ok and not args.target.ambiguous
    # where the object was said to be is kept before where its destination was ("two CDs inside of the
    # safe on the ground": the safe, wherever it stands)
    exact = tuple(g is None or not g.relaxed for g in (args.obj, args.target))
    own_types = declared_intent(sense, scene).target_types
    verb_fits = not (target_fits and own_types) or all(scene.is_a(n, *own_types) for n in args.target.names)
    return (no_errors, exact, target_fits, holds_things, verb_fits, object_settled, target_settled, position)
