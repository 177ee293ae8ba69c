"""The clause passes, run in a fixed order on each clause: read verb frames, share across coordination, emit intents.

The command passes before them (normalise words: annotate.py; split and order clauses: clauses.py)
and the whole order are in parse.py. Reading a frame grounds its noun phrases (phrases.py,
grounding.py), infers vessels and their contents (vessels.py) and resolves places (places.py) for
each way of splitting the words, since the split is chosen by what they find. The discourse is a
frozen value (discourse.py): each pass is given one and returns the one it leaves.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, replace
from typing import Iterator, Sequence

from cogplan.errors import CogplanError
from cogplan.language.intent import Intent
from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.frames import read_group
from cogplan.language.passes.intents import intents_for
from cogplan.language.passes.sharing import (
    into_the_vessel_settled,
    mention_coordinated_objects,
    nearby_noun,
    other_than_named,
    says_which_side,
    share_arguments,
    two_of_a_kind,
)
from cogplan.language.passes.vessels import carried_together, more_contents, with_contents_joined
from cogplan.language.records.annotated import says_relation
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse, FrameRecord, PhraseRecord
from cogplan.language.records.references import Grounding, Mention
from cogplan.language.words.function_words import CORRELATIVES
from cogplan.language.words.senses import sense_by_its_light


@dataclass(frozen=True)
class ClauseReading:
    """One clause through the clause passes: its groups as read, as shared, and the intents emitted."""

    clause: Clause
    read: tuple[Arguments, ...]  # each group as the frame reader found it (grounded, vessels and places resolved)
    shared: tuple[Arguments, ...]  # after coordinated groups shared what they leave out
    intents: tuple[Intent, ...]
    frame: FrameRecord
    phrases: tuple[PhraseRecord, ...]


def read_clause(clause: Clause, context: Discourse) -> tuple[ClauseReading, Discourse]:
    """Run the clause passes in order (frames, sharing, intents) and return the discourse they leave.

    An error a pass raises is marked with the pass's name (`failed_pass`), for the explanation."""
    with _failing_as("frames", clause):
        clause = _by_its_light(clause, context)
        read = read_frames(clause, context)
    with _failing_as("share", clause, read):
        shared = share_coordinated(clause, read, context)
    with _failing_as("intents", clause, read, shared):
        intents, records, context = emit_intents(clause, shared, context)
    return _reading(clause, read, shared, intents, records), context


def _reading(
    clause: Clause, read: Sequence[Arguments], shared: Sequence[Arguments], intents: Sequence[Intent] = (),
    records: Sequence[PhraseRecord] = (),
) -> ClauseReading:
    frame = FrameRecord(
        verb=clause.verb_text,
        sense=f"{' '.join(clause.sense.words)} -> {clause.sense.intent}",
        order=clause.marker,
        intents=tuple(str(i) for i in intents),
        inherited_verb=clause.inherited_verb,
    )
    return ClauseReading(clause, tuple(read), tuple(shared), tuple(intents), frame, tuple(records))


def _by_its_light(clause: Clause, context: Discourse) -> Clause:
    """The clause with its sense as its words settle it: "check the watch in the light of the lamp" examines it."""
    words = [w for group in clause.groups for w in group]
    sense = sense_by_its_light(clause.sense, words, context.grounding.command.name_spans, context.grounding.scene)
    return clause if sense is clause.sense else replace(clause, sense=sense)


@contextmanager
def _failing_as(
    name: str, clause: Clause, read: Sequence[Arguments] = (), shared: Sequence[Arguments] = ()
) -> Iterator[None]:
    """Mark an error raised inside with the pass `name` and what the clause's earlier passes gave."""
    try:
        yield
    except CogplanError as error:
        if error.failed_pass is None:
            error.failed_pass, error.partial_reading = name, _reading(clause, read, shared)
        raise


def read_frames(clause: Clause, context: Discourse) -> tuple[Arguments, ...]:
    """The frame pass: each coordinated group of the clause read into arguments, in order.

    Each group is read with the discourse of the clause so far: the noun a group may leave out and
    the objects earlier groups named ("... and the other cup") are in the value it is given."""
    sense = clause.sense
    arguments: list[Arguments] = []
    clause_mentions: tuple[Mention, ...] = ()
    groups = with_contents_joined(clause.groups)
    for index in range(len(groups)):
        group = list(groups[index])
        if index == 0 and len(groups) > 1 and len(group) > 1 and group[0].lower in CORRELATIVES:
            group = group[1:]  # "both the table and the counter": "both" pairs the phrases
        if arguments and arguments[-1].target is not None and (says_relation(group, 0, "beside") or says_which_side(group)):
            continue  # "on the desk, left of the computer", "... one on the left": where on the desk, which no fact tests
        if arguments and arguments[-1].target is not None and any(w.lower == "between" for w in groups[index - 1]):
            continue  # "between the mug and the bowl": the second landmark of "between"
        reading = replace(context, elided_noun=nearby_noun(groups, index, context), clause_mentions=clause_mentions)
        if clause.object_of is not None:  # "slice and heat the tomato": the words are heat's, the object slice's too
            args = Arguments(read_group(group, clause.object_of, reading).obj, None, None, False)
        else:
            args = read_group(group, sense, reading)
        arguments.append(args)
        if args.obj is not None and args.obj.ok and not args.obj.ambiguous:
            clause_mentions = (*clause_mentions, Mention(args.obj.names, args.obj.plural, "object", args.obj.indefinite))
    return tuple(arguments)


def share_coordinated(clause: Clause, arguments: Sequence[Arguments], context: Discourse) -> tuple[Arguments, ...]:
    """The sharing pass: what coordinated groups leave out, and vessels that carry the others along."""
    sense = clause.sense
    shared = share_arguments(list(arguments), sense, clause, context)
    return tuple(two_of_a_kind(more_contents(carried_together(shared, sense, context), sense, context)))


def emit_intents(
    clause: Clause, arguments: Sequence[Arguments], context: Discourse
) -> tuple[list[Intent], list[PhraseRecord], Discourse]:
    """The intent pass: each group's intents, coordinated phrases naming different objects where they can."""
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


def mentions_in_text(clauses: Sequence[Clause], context: Discourse) -> tuple[tuple[int, Mention], ...]:
    """The objects each clause names outright (no pronouns, no questions asked), by text position."""
    found: list[tuple[int, Mention]] = []
    for clause in clauses:
        for group in clause.groups:
            if not group:
                continue
            args = read_group(list(group), clause.sense, context)
            for grounding, role in ((args.obj, "object"), (args.target, "target")):
                if grounding is not None and grounding.ok and not grounding.ambiguous and not grounding.reason.startswith("pronoun"):
                    if grounding.landmarks:
                        found.append((group[0].i, Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark")))
                    found.append((group[0].i, Mention(grounding.names, grounding.plural, role, grounding.indefinite)))
    return tuple(found)
