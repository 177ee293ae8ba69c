"""The ground pass: each candidate reading's phrases grounded against the discourse, before any place rule.

An object's words are grounded as the verb's object (phrases.py), a destination's as a place
(grounding/noun_phrases.py); an act's candidates by acts.py. What a phrase names nothing of stays in
its `Grounding` as the error it would raise: the intents pass raises it when it settles the phrase,
for sharing may still give the group what it lacks. "put a tomato in a pan and cut it": an act's "it"
is the last thing mentioned the act can be done to (`narrowed`, for the reading kept).
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.grounding.pronouns import operator_grounding
from cogplan.language.passes.acts import ground_act, ground_act_at
from cogplan.language.passes.phrases import ground, pronoun_that_can, with_mentions
from cogplan.language.passes.readings import (
    ACT,
    ACT_AT,
    ANOTHER,
    Candidate,
    DESTINATION,
    GroupReading,
    OBJECT,
    SOUGHT,
    SPLIT,
)
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.words.function_words import PARTICLES
from cogplan.language.words.senses import destination_types


def ground_readings(group: GroupReading, context: Discourse) -> GroupReading:
    """The group with every candidate's phrases grounded."""
    return group.with_candidates(_grounded(candidate, group, context) for candidate in group.candidates)


def _grounded(candidate: Candidate, group: GroupReading, context: Discourse) -> Candidate:
    sense, scene = group.sense, context.grounding.scene
    reading, recipient = candidate.reading, group.recipient
    object_words, target_words = list(candidate.object_words), list(candidate.target_words)
    if reading == ACT_AT:
        candidate = ground_act_at(candidate, group, context)
    elif reading == ACT:
        candidate = ground_act(candidate, group, context)
    elif reading == DESTINATION:
        candidate = replace(candidate, grounded=_destination(target_words, group, context))
    elif reading == SOUGHT:
        candidate = replace(candidate, grounded=Arguments(ground(object_words, sense, context), None, None, recipient))
    elif reading == ANOTHER:
        place = ground_noun_phrase(target_words, with_mentions(context), destination_types(scene))
        candidate = replace(candidate, grounded=Arguments(ground(object_words, sense, context), place, None, recipient))
    else:
        assert reading in (OBJECT, SPLIT), reading
        obj = ground(object_words, sense, context) if object_words else None
        target = ground_noun_phrase(target_words, with_mentions(context), destination_types(scene)) if target_words else None
        if target is not None and not target.names and target.error is None:
            target = None
        candidate = replace(candidate, grounded=Arguments(obj, target, candidate.relation, recipient))
    obj = candidate.grounded.obj if candidate.grounded is not None else None
    if reading in (ACT, ACT_AT) and obj is not None and obj.ok and obj.reason.startswith("pronoun"):
        narrowed = pronoun_that_can(obj, sense, context)
        candidate = replace(candidate, narrowed=narrowed if narrowed is not obj else None)
    return candidate


def _destination(words: list, group: GroupReading, context: Discourse) -> Arguments:
    """A place verb's place; "come back" with none is the operator (the domain's), "go back" nowhere said."""
    if all(w.lower in PARTICLES for w in words):  # "come back", "come over"
        if group.sense.kind == "come":
            operator = operator_grounding("", f"'{group.sense.words[0]}'", context.grounding.scene)
            return Arguments(None, operator, None, False)
        return Arguments(None, None, None, False)
    return Arguments(None, ground(words, group.sense, context), None, False)
