"""Pronouns and deictic words: "it", "them", "there", "here", "me".

"it" is the last singular thing mentioned that fits the role (then a plural one), "them" the last
group; "there" and a bare "inside" the last place mentioned (a bare "inside" the last thing the
domain puts things in, a pan before a table), or with none, where the last object named is. A pronoun whose antecedent comes later in the text (a reordered clause) may take a
fitting phrase that starts before it. "me", "us" and "here" are the domain's ``operator``; "it"
with nothing mentioned is what the robot holds. A mention of any one of several ("a cup")
keeps that reading: "pick up a cup and put it in the sink".
"""

from __future__ import annotations

from typing import Sequence

from cogplan.errors import UnknownObject
from cogplan.language.records.references import Grounding, GroundingContext, Mention, noun_of
from cogplan.language.words.function_words import (
    BARE_DESTINATION_WORDS,
    HERE_WORDS,
    PLACE_PRONOUNS,
    PRONOUNS_PLURAL,
    PRONOUNS_SINGULAR,
    RECIPIENT_WORDS,
    TARGET_PREPOSITIONS,
)
from cogplan.world import Scene, WorldState
from cogplan.world.queries import held, holders, is_graspable, template_predicate


def is_pronoun(word: str) -> bool:
    return (
        word in PRONOUNS_SINGULAR
        or word in PRONOUNS_PLURAL
        or word in PLACE_PRONOUNS
        or word in HERE_WORDS
        or word in RECIPIENT_WORDS
        or word in BARE_DESTINATION_WORDS  # alone only as a destination: "put the spoon inside"
    )


def ground_pronoun(
    text: str, word: str, context: GroundingContext, role_types: Sequence[str] | None, position: int = -1
) -> Grounding:
    scene, state = context.scene, context.state
    if word in RECIPIENT_WORDS or word in HERE_WORDS:
        return operator_grounding(text, f"'{word}'", scene)
    mentions = list(reversed(context.mentions))
    if word in PLACE_PRONOUNS or word in BARE_DESTINATION_WORDS:
        # a place, or a thing something was put in or on: "put the apple in the bowl and the spoon in there"
        pool = [m for m in mentions if m.role in ("target", "landmark") or not any(is_graspable(n, scene) for n in m.names)]
        what = "the last place mentioned"
        relation = TARGET_PREPOSITIONS.get((word,))
        fitting_in = [m for m in mentions if relation and m.names and all(_put_by(n, relation, scene) for n in m.names)]
        if fitting_in and word in BARE_DESTINATION_WORDS and fitting_in[0] is not (pool or [None])[0]:
            # "move a pan to the table and put an apple inside": the last thing things go inside
            pool, what = [*fitting_in, *(m for m in pool if m not in fitting_in)], f"the last thing to put things {word}"
    elif word in PRONOUNS_PLURAL:
        pool = [m for m in mentions if m.plural] + [m for m in mentions if not m.plural]
        what = "the last group mentioned"
    else:
        pool = [m for m in mentions if not m.plural] + [m for m in mentions if m.plural]
        what = "the last thing mentioned"
    fitting = [m for m in pool if role_types is None or all(scene.is_a(n, *role_types) for n in m.names)]
    if not fitting and position >= 0:
        earlier_in_text = [m for start, m in sorted(context.text_mentions, key=lambda sm: -sm[0]) if start < position]
        fitting = [m for m in earlier_in_text if m.role in ("object", "landmark") and m not in pool and (
            role_types is None or all(scene.is_a(n, *role_types) for n in m.names))]
        if fitting:
            what = "the last fitting thing before it in the text"
    chosen = (fitting or pool or [None])[0]
    if chosen is None and word in PLACE_PRONOUNS:
        chosen = _where_last_object_is(mentions, scene, state)  # "find the ball and go there": where the ball is
        what = "where the last thing mentioned is"
    if chosen is None:
        in_hand = held(scene, state)
        if in_hand and word not in PLACE_PRONOUNS:
            return Grounding(text, in_hand, reason=f"'{word}' is what the robot holds", noun=noun_of(in_hand[0], scene))
        return Grounding(text, error=UnknownObject(f"'{word}' does not refer to anything mentioned before it", []))
    if fitting and pool and fitting[0] is not pool[0] and chosen in pool:
        what += f" that fits ({', '.join(role_types or ())})"
    if chosen.indefinite:
        what += ", any one of them"
    return Grounding(
        text,
        chosen.names,
        plural=(chosen.plural or len(chosen.names) > 1) and not chosen.indefinite,
        reason=f"pronoun '{word}' -> {', '.join(chosen.names)} ({what})",
        noun=noun_of(chosen.names[0], context.scene),
        indefinite=chosen.indefinite,
    )


def _put_by(name: str, relation: str, scene: Scene) -> bool:
    """Whether the put intent puts things in `relation` ("in", "on") to `name`: "inside" fits a pan, not a table."""
    put = scene.domain.intents.get(scene.domain.role("put"))
    for template in put.goals if put is not None else ():
        if all(scene.is_a(name, kind) for role, kind in template.when.items() if role == "target") and template.when:
            return any(template_predicate(atom) == relation for atom in template.atoms)
    return False


def operator_grounding(text: str, said: str, scene: Scene) -> Grounding:
    """The domain's operator ("me", "here"), or an error when the scene has none."""
    operator = scene.domain.role("operator")
    if operator in scene.objects:
        return Grounding(text, (operator,), reason=f"{said} is the {operator}", noun=scene.object(operator).noun)
    return Grounding(text, error=UnknownObject(f"{said} names whom the robot serves, and scene {scene.name!r} has no one", []))


def _where_last_object_is(mentions: Sequence[Mention], scene: Scene, state: WorldState) -> Mention | None:
    for mention in mentions:
        found = tuple(dict.fromkeys(h for name in mention.names for h in holders(name, scene, state)))
        if found:
            return Mention(found, len(found) > 1, "landmark")
    return None
