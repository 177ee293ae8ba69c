"""Grounding a noun phrase to scene objects: its determiners, head, modifiers and relations.

A phrase reads as ``[quantifier|determiner] [modifiers] head [relation ...]``; pronouns are read
by pronouns.py, the head and its tiers of candidates by heads.py. Colours, room modifiers (the
domain's ``room`` type) and relations ("on the table", "from the fridge", "in the kitchen",
"next to the bowl": sharing its place, or holding it; the domain's position predicates, through
world/queries.py) filter a tier against the world state; the first tier left non-empty wins, and
the landmarks its relations matched are kept for a later "there". A singular phrase with an
indefinite determiner ("a cup", "any book", "one of the cups", "something red") is
`indefinite`: any of its candidates will do; a definite one that several fit means the one
mentioned before ("the red cup ... the cup"). A counted phrase ("two bottles on the sink") may
be where its words say or not; what a phrase says its object is for ("for coffee", "to be
sliced", "to eat") is left out. Role types are tested through the domain's type
hierarchy (a vessel is an item). A scene that gives nothing a colour ignores colour words.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.errors import UnknownObject
from cogplan.language.grounding.heads import find_head
from cogplan.language.grounding.sets import example_and_purpose, the_rest
from cogplan.language.grounding.pronouns import ground_pronoun, is_pronoun
from cogplan.language.records.annotated import Word, phrase_text, preposition_at
from cogplan.language.records.references import Grounding, GroundingContext
from cogplan.language.words.function_words import (
    ANY_ITEM_NOUNS,
    CHOICE_PHRASES,
    COLOURS,
    COUNTS,
    DEFINITE_DETERMINERS,
    DETERMINERS,
    INDEFINITE_DETERMINERS,
    INDEFINITE_PRONOUNS,
    PARTICLES,
    PRONOUNS_PLURAL,
    PURPOSE_WORDS,
    QUANTIFIERS,
    RELATION_PREPOSITIONS,
    RELATIVE_WORDS,
    SINGLE_WORDS,
    TARGET_PREPOSITIONS,
    TRAILING_COPULAS,
)
from cogplan.language.words.categories import categories_of
from cogplan.world.queries import describe_object, is_graspable, related, room_of

_PLURAL_DETERMINERS = frozenset({"these", "those"}) | QUANTIFIERS
# Any preposition ends the head of a noun phrase: "the cup | on the table", "the cup | to the sink".
_BOUNDARY_PREPOSITIONS = {**TARGET_PREPOSITIONS, **RELATION_PREPOSITIONS}


def ground_noun_phrase(
    words: Sequence[Word], context: GroundingContext, role_types: Sequence[str] | None = None
) -> Grounding:
    """Ground one noun phrase; never raises: the error is in the result, raised when the intents pass settles
    it (settling.py)."""
    words = _without_state_particles(without_particles(words), context.scene)
    text = phrase_text(words)
    if not words:
        return Grounding(text, error=UnknownObject("a phrase names nothing", []))
    plural = False
    indefinite = any(w.lower in INDEFINITE_PRONOUNS for w in words)  # "something red"
    one_of = len(words) > 2 and (words[0].lower, words[1].lower) in CHOICE_PHRASES  # "one of the cups"
    if one_of:
        indefinite, words = True, words[2:]
    elif len(words) > 1 and words[0].lower in SINGLE_WORDS and words[1].lower not in DETERMINERS:
        indefinite, words = True, words[1:]  # "place one tissue box on the plate"
    k = 0
    count = 0
    while k < len(words) and (words[k].lower in DETERMINERS or words[k].lower in QUANTIFIERS):
        count = COUNTS.get(words[k].lower, count)
        plural = plural or words[k].lower in _PLURAL_DETERMINERS
        indefinite = indefinite or words[k].lower in INDEFINITE_DETERMINERS
        k += 1
    body = list(words[k:])
    if not body:
        if plural:  # "put both in the sink", "pick up all"
            return ground_pronoun(text, "them", context, role_types)
        return Grounding(text, error=UnknownObject(f"'{text}' names no object", []))
    if body[0].lower in ("rest", "remainder") or (len(body) > 1 and body[1].lower == "else" and body[0].lower in ANY_ITEM_NOUNS):
        return the_rest(text, body, context, role_types, ground_noun_phrase)
    if len(body) > 1 and body[0].lower in PRONOUNS_PLURAL and body[1].lower in QUANTIFIERS:
        body = [body[0], *body[2:]]  # "place them both on the table": both of them
    located = len(body) == 1 or preposition_at(body, 1, _BOUNDARY_PREPOSITIONS) or (
        body[1].lower in PARTICLES and preposition_at(body, 2, _BOUNDARY_PREPOSITIONS)  # "it up from the counter"
    )
    if is_pronoun(body[0].lower) and located:
        # "it", and "it out of the fridge": where a pronoun's object is adds nothing to what it names
        return ground_pronoun(text, body[0].lower, context, role_types, body[0].i)
    body, category, example = example_and_purpose(body, context)
    main, relations, problem = _split_relations(body)
    if problem:
        return Grounding(text, error=UnknownObject(problem, []))
    # "two bottles on the sink": a count says how many; where they were said to be may fit none
    definite = any(w.lower in DEFINITE_DETERMINERS for w in words[:k])  # "the knife", not "a knife" nor "put knife"
    grounding = _ground_description(text, main, relations, plural, context, role_types, widen=indefinite or count > 1,
                                    count=count, definite=definite and not indefinite, category=category)
    if example and grounding.ok:
        grounding = replace(grounding, reason=f"{grounding.reason}; {example}")
    if count and grounding.ok and grounding.plural:
        grounding = replace(grounding, count=count)
    if one_of and grounding.ok:
        grounding = replace(grounding, plural=False)
    if indefinite and grounding.ok and grounding.plural and not plural and not main[-1].is_plural_noun \
            and grounding.noun in context.scene.domain.categories:
        grounding = replace(grounding, plural=False)  # "some fruit", "a snack": one of them, where "the fruit" is all
    if not indefinite:
        grounding = _as_mentioned(grounding, context)
    if indefinite and not grounding.plural and grounding.ok:
        reason = grounding.reason + ("; indefinite: any one will do" if len(grounding.names) > 1 else "")
        return replace(grounding, indefinite=True, reason=reason)
    return grounding


def _as_mentioned(grounding: Grounding, context: GroundingContext) -> Grounding:
    """ "pick up the red cup and put the cup in the sink": a definite phrase that several objects fit
    means the one named last among them (any of them, when that was "a cup")."""
    if not grounding.ok or grounding.plural or len(grounding.names) < 2:
        return grounding
    for mention in reversed(context.mentions):
        named = tuple(n for n in grounding.names if n in mention.names)
        if named and (len(named) < len(grounding.names) or mention.indefinite):
            why = f"{grounding.reason}; the {grounding.noun} mentioned before: {', '.join(named)}"
            return replace(grounding, names=named, reason=why, indefinite=mention.indefinite and len(named) > 1)
        if named:
            return grounding
    return grounding


def without_particles(words: Sequence[Word]) -> list[Word]:
    """A phrase's words without punctuation and the particles and adverbs around it: "it up", "the ball over
    there", "chill it briefly" name it, the ball."""
    words = [w for w in words if w.pos != "PUNCT" and w.lower not in ("'", '"')]
    while words and (
        words[-1].lower in PARTICLES
        or (len(words) > 1 and words[-1].lower in ("there", "here"))
        or (len(words) > 1 and words[-1].lower in TRAILING_COPULAS)
        or (len(words) > 1 and words[-1].tag == "RB" and words[-1].lower.endswith("ly"))
    ):
        words.pop()  # "pick it up", "the ball over there", "where the ball is", "chill it briefly"
    while words and words[0].lower in PARTICLES and len(words) > 1 and words[0].lower not in ("off", "out", "over"):
        words.pop(0)
    return words


def _without_state_particles(words: list[Word], scene) -> list[Word]:
    """ "a cooled off plate", "rinsed off soap": a particle after a state word belongs to it, not to a relation."""
    states = scene.domain.states
    return [w for k, w in enumerate(words) if not (0 < k < len(words) - 1 and w.lower in PARTICLES and words[k - 1].lower in states)]


def _split_relations(body: list[Word]) -> tuple[list[Word], list[tuple[str, list[Word]]], str | None]:
    """Head words, then (relation, landmark words) pairs; a problem if a phrase cannot be read."""
    boundary = len(body)
    for k in range(1, len(body)):
        if body[k].lower in ("that", "which", "who") or preposition_at(body, k, _BOUNDARY_PREPOSITIONS):
            boundary = k
            break
        if body[k].lower in RELATIVE_WORDS and _relation_follows(body, k + 1):
            boundary = k  # "the cup sitting on the table"
            break
    main, rest = body[:boundary], body[boundary:]
    while len(main) > 1 and rest and main[-1].lower in PARTICLES:
        main.pop()  # "pick something up from the counter"
    relations: list[tuple[str, list[Word]]] = []
    k = 0
    while k < len(rest):
        found = preposition_at(rest, k, RELATION_PREPOSITIONS)
        if found is None and not relations and rest[k].lower in COLOURS:
            main.insert(0, rest[k])  # "the cup that is red" is "the red cup"
            k += 1
            continue
        if found is None and any(tuple(w.lower for w in rest[k : k + len(p)]) == p for p in PURPOSE_WORDS):
            break  # "a mug for coffee", "the bread to be chilled": what it is for says nothing of which one
        if found is None and rest[k].lower == "to" and k + 1 < len(rest) and rest[k + 1].tag == "VB":
            break  # "warm up the bread to eat": a purpose no verb of the domain's names
        if found is None:
            if preposition_at(rest, k, TARGET_PREPOSITIONS) and rest[k].lower not in RELATIVE_WORDS:
                return main, relations, f"cannot read '{phrase_text(rest[k:])}' as where the object is"
            if relations and rest[k].lower not in RELATIVE_WORDS:
                relations[-1][1].append(rest[k])
            k += 1
            continue
        key, length = found
        relations.append((RELATION_PREPOSITIONS[key], []))
        k += length
    relations = [(rel, landmark) for rel, landmark in relations if landmark]
    return main, relations, None


def _relation_follows(body: list[Word], k: int) -> bool:
    while k < len(body) and body[k].lower in RELATIVE_WORDS:
        k += 1
    return k < len(body) and preposition_at(body, k, RELATION_PREPOSITIONS) is not None


def _ground_description(
    text: str,
    main: list[Word],
    relations: list[tuple[str, list[Word]]],
    plural: bool,
    context: GroundingContext,
    role_types: Sequence[str] | None,
    widen: bool = False,
    count: int = 0,
    definite: bool = False,
    category: str | None = None,
) -> Grounding:
    scene, state = context.scene, context.state
    head = find_head(main, context, definite=definite)
    if head is None:
        word = main[-1].lower
        close = [
            n for n in context.command.vocabulary.closest_names(word)
            if role_types is None or scene.is_a(n, *role_types)
        ]
        lead = "did you mean"
        if not close:
            close = [o.name for o in scene.objects.values() if role_types is None or scene.is_a(o.name, *role_types)]
            lead = "it knows"
        described = " ".join(w.text for w in main)
        return Grounding(
            text,
            error=UnknownObject(f"there is no '{described}' in scene {scene.name!r}; {lead}: {', '.join(close)}", close),
        )
    tiers = head.tiers
    # "a table", "two towels": of the usual kind, when it has as many; "the towels" are every one
    usual_will_do = head.usual and (not plural or count > 1) and count <= len(tiers[0])
    if (plural or widen) and not head.plural and len(tiers) > 1 and not usual_will_do:
        tiers = (tuple(n for tier in tiers for n in tier),)  # "every table", "a table": the exact name and the others
    elif count > len(tiers[0]) and len(tiers) > 1:
        tiers = (tuple(n for tier in tiers for n in tier),)  # "two salt shakers" where one is the salt shaker
    plural = plural or head.plural
    why = [head.why]
    filters: list[tuple[str, object]] = [("category", category)] if category else []
    for word in main[: head.start]:
        room = _room_named_by(word, main, context)
        if word.lower in COLOURS:
            filters.append(("colour", word.lower))
        elif room:
            if ("room", room) not in filters:
                filters.append(("room", room))
        elif word.lower == "other":
            filters.append(("other", None))
        elif word.lower in scene.domain.states:
            why.append(f"'{word.text}' asks for {scene.domain.states[word.lower]}")
        elif word.lower not in DETERMINERS:
            why.append(f"'{word.text}' ignored")
    loosely = widen or scene.approximate_places or not any(is_graspable(n, scene) for tier in tiers for n in tier)
    for relation, landmark_words in relations:
        landmark = ground_noun_phrase(landmark_words, context)
        if landmark.error is not None and loosely:
            why.append(f"'{phrase_text(landmark_words)}' names nothing here: left out")  # "the table by the window"
            continue
        if landmark.error is not None:
            return Grounding(text, error=landmark.error)
        filters.append(("relation", (relation, _landmark_tiers(landmark_words, context, landmark), phrase_text(landmark_words))))
    chosen: tuple[str, ...] = ()
    notes: list[str] = []
    landmarks: tuple[str, ...] = ()
    for number, tier in enumerate(tiers):
        chosen, notes, landmarks = _apply_filters(tier, filters, context)
        if chosen:
            if number > 0:
                why[0] = f"noun {head.noun}, since {', '.join(tiers[0])} (named exactly) does not fit"
            break
    relaxed = False
    if len(chosen) < max(count, 1) and any(kind == "relation" for kind, _ in filters) and loosely:
        # Where a place stands is not known, and "a cup on the sofa" lets any cup do: keep what the
        # words name without where they said it is ("the lamp on the chest of drawers", "a card from the tv").
        loose = [f for f in filters if f[0] != "relation"]
        for tier in tiers:
            found, found_notes, _ = _apply_filters(tier, loose, context)
            if len(found) >= max(count, 1):
                said = "; ".join(f"{rel} {phrase_text(words)}" for rel, words in relations)
                fits = "too few" if chosen else "none"
                chosen, notes, landmarks, relaxed = found, [*found_notes, f"'{said}' fits {fits}: left out"], (), True
                break
    if not chosen:
        wanted = " ".join(w.text for w in main) + "".join(
            f" {rel} {phrase_text(words)}" for rel, words in relations
        )
        known = tiers[0]
        described_known = ", ".join(describe_object(n, scene, state) for n in known)
        return Grounding(
            text,
            noun=head.noun,
            error=UnknownObject(f"there is no {wanted} in scene {scene.name!r}; there is {described_known}", known),
        )
    why.extend(notes)
    fits_role = True
    if role_types:
        fitting = tuple(n for n in chosen if scene.is_a(n, *role_types))
        fits_role = bool(fitting)
        if fitting and len(fitting) < len(chosen):
            why.append(f"kept the {' or '.join(role_types)} ones")
            chosen = fitting
    if plural:
        why.append("plural: every one that fits")
    # a one-word head is what is named, not a state of it: "turn off the water"
    stating = [w for k, w in enumerate(main) if not (k == head.start == len(main) - 1)]
    states = tuple(dict.fromkeys(scene.domain.states[w.lower] for w in stating if w.lower in scene.domain.states))
    return Grounding(
        text, chosen, plural=plural, reason="; ".join(why), noun=head.noun, fits_role=fits_role, landmarks=landmarks,
        states=states, relaxed=relaxed,
    )


def _landmark_tiers(words: Sequence[Word], context: GroundingContext, grounded: Grounding) -> tuple[tuple[str, ...], ...]:
    """Exact-name landmarks first, then others of the same noun ("on the table" may mean the coffee table)."""
    main = [w for w in without_particles(words) if w.lower not in DETERMINERS and w.lower not in QUANTIFIERS]
    head = find_head(main, context) if main else None
    if head is None or len(head.tiers) == 1:
        return (grounded.names,)
    first = tuple(n for n in grounded.names if n in head.tiers[0]) or grounded.names
    rest = tuple(n for n in head.tiers[1] if n not in first)
    return (first, rest) if rest else (first,)


def _room_named_by(word: Word, main: list[Word], context: GroundingContext) -> str | None:
    room_type = context.scene.domain.role("room")
    for (start, end), names in context.command.name_spans.items():
        if start <= word.i < end and room_type and all(context.scene.is_a(n, room_type) for n in names):
            return names[0]
    return None


def _apply_filters(
    tier: tuple[str, ...], filters: list[tuple[str, object]], context: GroundingContext
) -> tuple[tuple[str, ...], list[str], tuple[str, ...]]:
    """The names of `tier` every filter keeps, notes on why, and the landmarks the relations matched."""
    scene, state = context.scene, context.state
    names = list(tier)
    notes: list[str] = []
    matched: list[str] = []
    mentioned = {n for m in context.mentions if not m.indefinite for n in m.names}  # "a cup" names none of them
    for kind, value in filters:
        if kind == "colour" and not any(o.colour for o in scene.objects.values()):
            notes.append(f"colour {value} ignored: scene {scene.name!r} gives nothing a colour")
        elif kind == "colour":
            names = [n for n in names if (scene.object(n).colour or "").lower() == value]
            notes.append(f"colour {value}")
        elif kind == "room":
            names = [n for n in names if room_of(n, scene, state) == value or n == value]
            notes.append(f"in room {value}")
        elif kind == "category":
            names = [n for n in names if value in categories_of(scene, n)]
            notes.append(f"what it is for: {value}")
        elif kind == "other":
            names = [n for n in names if n not in mentioned]
            notes.append("'other': not one mentioned before")
        else:
            relation, landmark_tiers, said = value  # type: ignore[misc]
            for landmarks in landmark_tiers:
                kept = []
                evidence = []
                for name in names:
                    for landmark in landmarks:
                        fact = related(name, relation, landmark, scene, state)
                        if fact:
                            kept.append(name)
                            evidence.append(fact)
                            matched.append(landmark)
                            break
                if kept:
                    break
            names = kept
            if kept:
                notes.append(f"'{relation_word(relation)} {said}' matches {', '.join(evidence)}")
        if not names:
            break
    return tuple(names), notes, tuple(dict.fromkeys(matched))


def relation_word(relation: str) -> str:
    return {"at": "at/from", "near": "near"}.get(relation, relation)
