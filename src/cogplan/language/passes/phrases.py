"""A noun phrase grounded against the discourse, as the group passes ground their phrases.

`ground` grounds words (grounding/noun_phrases.py) with the mentions for pronouns, the noun a coordinated group
leaves out, and what a word was found to mean in this command (``meant``). "put a tomato in a pan and
cut it": an act's "it" is the last thing mentioned the act can be done to (`pronoun_that_can`).
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.records.annotated import Word
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding, GroundingContext
from cogplan.language.words.senses import VerbSense, declared_intent, object_types
from cogplan.world import Scene, parse_atom


def ground(words: list[Word], sense: VerbSense, context: Discourse) -> Grounding:
    """Ground `words` as an object of `sense`'s intent, with the discourse's mentions and the noun a group may leave out."""
    role_types = object_types(sense, context.grounding.scene)
    found = ground_noun_phrase(words, with_mentions(context, context.elided_noun), role_types)
    meant = context.meant.get(found.noun or "") if found.ok and not found.reason.startswith("pronoun") else None
    if meant and not set(found.names) & set(meant):
        return replace(found, names=meant, reason=f"{found.reason}; where it goes takes only {', '.join(meant)}")
    return found


def with_mentions(context: Discourse, elided_noun: str | None = None) -> GroundingContext:
    """The grounding context with the discourse's mentions (and the clause's so far) for pronouns."""
    base = context.grounding
    mentions = (*context.mentions, *context.clause_mentions)
    return GroundingContext(base.command, base.scene, base.state, mentions, context.text_mentions, elided_noun)


def pronoun_that_can(obj: Grounding, sense: VerbSense, context: Discourse) -> Grounding:
    """ "put a tomato in a pan and cut it": "it" is the last thing mentioned that the act can be done to."""
    scene = context.grounding.scene
    if all(_meets_needs(sense, n, scene) for n in obj.names):
        return obj
    for mention in reversed(context.mentions):
        if mention.role == "object" and mention.names and all(_meets_needs(sense, n, scene) for n in mention.names):
            why = f"{obj.reason}; the last that can be {declared_intent(sense, context.grounding.scene).refusal}: {', '.join(mention.names)}"
            return replace(obj, names=mention.names, reason=why, plural=mention.plural and not mention.indefinite,
                           indefinite=mention.indefinite, noun=scene.object(mention.names[0]).noun)
    return obj


def _meets_needs(sense: VerbSense, name: str, scene: Scene) -> bool:
    """Whether the intent's static needs of its object hold of `name`: only what is sliceable is sliced."""
    return _needs_hold(sense, "?object", name, scene)


def can_act_with(sense: VerbSense, target: str, scene: Scene) -> bool:
    """Whether the intent's static needs of its target hold: only what heats can heat."""
    return _needs_hold(sense, "?target", target, scene)


def _needs_hold(sense: VerbSense, role: str, name: str, scene: Scene) -> bool:
    needs = [r.replace(role, name) for r in scene.domain.intents[sense.intent].requires if role in r]
    return all(parse_atom(r) in scene.initial_state for r in needs if "?" not in r)


def pronoun_at(word: Word) -> Word:
    """An "it" standing where the words left out the object they speak of."""
    return replace(word, text="it", lower="it", lemma="it", pos="PRON", tag="PRP")
