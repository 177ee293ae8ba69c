"""Grounding a noun phrase to scene objects: names, nouns, colours, rooms, relations and pronouns.

A phrase reads as ``[quantifier|determiner] [modifiers] head [relation ...]``. The head is the
longest scene name ending the phrase ("kitchen table") or else a noun, through the synonyms
("mug" -> cup). Candidates come in tiers: objects the head names exactly, then objects whose noun
it is, so "the table" is the table but "the table in the living room" is the coffee table.
Colours, room modifiers and relations ("on the table", "from the fridge", "in the kitchen",
"next to the bowl": sharing its place, or holding it) filter a tier against the world state;
the first tier left non-empty wins, and the landmarks its relations matched are kept for a later
"there" (with no place mentioned, "there" is where the last object named is). A phrase with no
noun of its own ("the blue one", "the red" in "the red and the blue cup") borrows the noun named
nearby, and "the door" alone is one of the things the domain's ``openable`` role predicate
holds for. A singular phrase with an indefinite determiner ("a cup", "any book") is
`indefinite`: any of its candidates will do, so it asks no question. Types are tested through
the domain's hierarchy (a vessel is an item); "thing" means the ``graspable`` role's type, "me"
and "here" the ``operator``, room modifiers the ``room`` type, and relations the domain's
position predicates (world/queries.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Sequence

from cogplan.errors import CogplanError, UnknownObject
from cogplan.language.annotate import AnnotatedCommand, Word
from cogplan.language.lexicon import (
    ANY_ITEM_NOUNS,
    BARE_DESTINATION_WORDS,
    COLOURS,
    DETERMINERS,
    HERE_WORDS,
    INDEFINITE_DETERMINERS,
    OPENING_PARTS,
    PARTICLES,
    PART_NOUNS,
    PLACE_PRONOUNS,
    PRONOUNS_PLURAL,
    PRONOUNS_SINGULAR,
    QUANTIFIERS,
    RECIPIENT_WORDS,
    RELATION_PREPOSITIONS,
    RELATIVE_WORDS,
    TARGET_PREPOSITIONS,
    TRAILING_COPULAS,
)
from cogplan.world import Scene, WorldState
from cogplan.world.queries import describe_object, held, holders, is_graspable, related, room_of

_PLURAL_DETERMINERS = frozenset({"these", "those"}) | QUANTIFIERS
# Any preposition ends the head of a noun phrase: "the cup | on the table", "the cup | to the sink".
_BOUNDARY_PREPOSITIONS = {**TARGET_PREPOSITIONS, **RELATION_PREPOSITIONS}


@dataclass(frozen=True)
class Mention:
    """Objects named earlier in the command, for pronouns: "it", "them", "there"."""

    names: tuple[str, ...]
    plural: bool
    role: str  # "object", "target" or "landmark"
    indefinite: bool = False  # "a cup ... put it in the sink": any of `names`


@dataclass(frozen=True)
class Grounding:
    """What a noun phrase refers to: candidate objects, or the error it would raise."""

    phrase: str
    names: tuple[str, ...] = ()
    plural: bool = False
    reason: str = ""
    noun: str = "object"  # for questions: "Which cup: ..."
    fits_role: bool = True  # some candidate has a type the role accepts
    error: CogplanError | None = None
    landmarks: tuple[str, ...] = ()  # what its relations matched, for a later "there": "from the sofa"
    indefinite: bool = False  # "a cup": any of `names` will do

    @property
    def ok(self) -> bool:
        return self.error is None and bool(self.names)

    @property
    def ambiguous(self) -> bool:
        """Several candidates where one is meant and any will not do: "the cup" needs a question."""
        return self.ok and not self.plural and not self.indefinite and len(self.names) > 1


@dataclass(frozen=True)
class GroundingContext:
    """The scene and state phrases are grounded against, and the mentions before this phrase."""

    command: AnnotatedCommand
    scene: Scene
    state: WorldState
    mentions: Sequence[Mention] = field(default_factory=tuple)
    # Phrases by where they start in the text, for a pronoun whose antecedent runs later:
    # "put the apple on the table after taking it out of the fridge".
    text_mentions: Sequence[tuple[int, Mention]] = field(default_factory=tuple)
    # The noun a phrase without one borrows: "the red [cup] and the blue cup", "the blue one".
    elided_noun: str | None = None


def phrase_text(words: Sequence[Word]) -> str:
    return " ".join(w.text for w in words)


def preposition_at(words: Sequence[Word], k: int, table: dict) -> tuple[tuple[str, ...], int] | None:
    """The longest preposition of `table` starting at words[k], and its length."""
    for length in (3, 2, 1):
        key = tuple(w.lower for w in words[k : k + length])
        if len(key) == length and key in table:
            return key, length
    return None


def ground_noun_phrase(
    words: Sequence[Word], context: GroundingContext, role_types: Sequence[str] | None = None
) -> Grounding:
    """Ground one noun phrase; never raises, the error is in the result (see `resolve_grounding`)."""
    words = _strip_particles(words)
    text = phrase_text(words)
    if not words:
        return Grounding(text, error=UnknownObject("a phrase names nothing", []))
    plural = False
    indefinite = False
    k = 0
    while k < len(words) and (words[k].lower in DETERMINERS or words[k].lower in QUANTIFIERS):
        plural = plural or words[k].lower in _PLURAL_DETERMINERS
        indefinite = indefinite or words[k].lower in INDEFINITE_DETERMINERS
        k += 1
    body = list(words[k:])
    if not body:
        if plural:  # "put both in the sink", "pick up all"
            return _ground_pronoun(text, "them", context, role_types)
        return Grounding(text, error=UnknownObject(f"'{text}' names no object", []))
    if _is_pronoun(body[0].lower) and (len(body) == 1 or preposition_at(body, 1, _BOUNDARY_PREPOSITIONS)):
        # "it", and "it out of the fridge": where a pronoun's object is adds nothing to what it names
        return _ground_pronoun(text, body[0].lower, context, role_types, body[0].i)
    main, relations, problem = _split_relations(body)
    if problem:
        return Grounding(text, error=UnknownObject(problem, []))
    grounding = _ground_description(text, main, relations, plural, context, role_types)
    if indefinite and not grounding.plural and grounding.ok:
        reason = grounding.reason + ("; indefinite: any one will do" if len(grounding.names) > 1 else "")
        return replace(grounding, indefinite=True, reason=reason)
    return grounding


def _is_pronoun(word: str) -> bool:
    return (
        word in PRONOUNS_SINGULAR
        or word in PRONOUNS_PLURAL
        or word in PLACE_PRONOUNS
        or word in HERE_WORDS
        or word in RECIPIENT_WORDS
        or word in BARE_DESTINATION_WORDS  # alone only as a destination: "put the spoon inside"
    )


def _strip_particles(words: Sequence[Word]) -> list[Word]:
    words = [w for w in words if w.pos != "PUNCT" and w.lower not in ("'", '"')]
    while words and (
        words[-1].lower in PARTICLES
        or (len(words) > 1 and words[-1].lower in ("there", "here"))
        or (len(words) > 1 and words[-1].lower in TRAILING_COPULAS)
    ):
        words.pop()  # "pick it up", "the ball over there", "where the ball is"
    while words and words[0].lower in PARTICLES and len(words) > 1 and words[0].lower not in ("off", "out", "over"):
        words.pop(0)
    return words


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
    relations: list[tuple[str, list[Word]]] = []
    k = 0
    while k < len(rest):
        found = preposition_at(rest, k, RELATION_PREPOSITIONS)
        if found is None and not relations and rest[k].lower in COLOURS:
            main.insert(0, rest[k])  # "the cup that is red" is "the red cup"
            k += 1
            continue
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


def _ground_pronoun(
    text: str, word: str, context: GroundingContext, role_types: Sequence[str] | None, position: int = -1
) -> Grounding:
    scene, state = context.scene, context.state
    if word in RECIPIENT_WORDS or word in HERE_WORDS:
        return operator_grounding(text, f"'{word}'", scene)
    mentions = list(reversed(context.mentions))
    if word in PLACE_PRONOUNS or word in BARE_DESTINATION_WORDS:
        pool = [m for m in mentions if not any(is_graspable(n, scene) for n in m.names)]
        what = "the last place mentioned"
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
            return Grounding(text, in_hand, reason=f"'{word}' is what the robot holds", noun=_noun_of(in_hand[0], scene))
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
        noun=_noun_of(chosen.names[0], context.scene),
        indefinite=chosen.indefinite,
    )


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


def _noun_of(name: str, scene: Scene) -> str:
    return scene.object(name).noun if name in scene.objects else "object"


@dataclass(frozen=True)
class _Head:
    tiers: tuple[tuple[str, ...], ...]
    noun: str
    why: str
    start: int  # index in main where the head phrase begins
    plural: bool


def _find_head(main: list[Word], context: GroundingContext) -> _Head | None:
    command, scene = context.command, context.scene
    head = _find_whole_head(main, context)
    if head is None and len(main) > 1 and main[-1].lower in PART_NOUNS:
        whole = _find_whole_head(main[:-1], context)
        if whole is not None:
            return _Head(whole.tiers, whole.noun, f"{whole.why} ('{main[-1].text}' is part of it)", whole.start, whole.plural)
    if head is None and main[-1].lower in OPENING_PARTS:
        return _opening_part_head(main, context)
    return head


def _opening_part_head(main: list[Word], context: GroundingContext) -> _Head | None:
    """ "the door" alone: something the domain's openable predicate holds for, one named in the command first."""
    predicate = context.scene.domain.role("openable")
    openable = tuple(
        o.name for o in context.scene.objects.values() if predicate and context.scene.initial_state.matching(predicate, o.name)
    )
    if not openable:
        return None
    mentioned = {n for m in context.mentions for n in m.names}
    mentioned.update(n for names in context.command.name_spans.values() for n in names)
    first = tuple(n for n in openable if n in mentioned)
    rest = tuple(n for n in openable if n not in first)
    tiers = (first, rest) if first and rest else (openable,)
    why = f"'{main[-1].text}' is part of something {predicate}" + (f", {', '.join(first)} named in the command" if first else "")
    return _Head(tiers, "door", why, len(main) - 1, main[-1].lower == "doors")


def _find_whole_head(main: list[Word], context: GroundingContext) -> _Head | None:
    command, scene = context.command, context.scene
    vocabulary = command.vocabulary
    last = main[-1]
    indices = [w.i for w in main]
    best: tuple[int, int] | None = None
    for (start, end), _names in command.name_spans.items():
        if end == last.i + 1 and start in indices and indices[-(end - start):] == list(range(start, end)):
            if best is None or end - start > best[1] - best[0]:
                best = (start, end)
    head_noun = vocabulary.noun_for(last.lower) or vocabulary.noun_for(last.lemma)
    plural = last.is_plural_noun or (vocabulary.noun_for(last.lower) is None and head_noun is not None and last.lower != last.lemma)
    noun_tier: tuple[str, ...] = ()
    noun_why = ""
    if head_noun is None and best is None:
        elided = _elided_head(main, context)
        if elided is not None:
            return elided
    if head_noun is not None:
        if head_noun in vocabulary.nouns:
            noun_tier = vocabulary.nouns[head_noun]
            word = last.lower if vocabulary.noun_for(last.lower) else last.lemma
            noun_why = f"noun {head_noun}" if word == head_noun else f"'{word}' means {head_noun}"
        else:  # a synonym naming one object: "lounge" -> living_room
            noun_tier = (head_noun,)
            noun_why = f"'{last.lower}' names {head_noun}"
    elif last.lower in ANY_ITEM_NOUNS or last.lemma in ANY_ITEM_NOUNS:
        noun_tier = _graspable(scene)
        head_noun = "thing"
        noun_why = f"'{last.lower}' fits any graspable object"
        plural = plural or last.lower in ("everything", "things", "objects", "items", "ones", "stuff")
    if best is None and not plural and vocabulary.synonyms.get(last.lower) in vocabulary.name_phrases:
        # A synonym of a name reads as that name: "the desk" is "the table", so the kitchen table first.
        said = vocabulary.synonyms[last.lower]
        names = vocabulary.name_phrases[said]
        rest = tuple(n for n in noun_tier if n not in names)
        why = f"'{last.lower}' means '{said}', an exact name"
        return _Head((names, rest) if rest else (names,), head_noun or _noun_of(names[0], scene), why, len(main) - 1, False)
    if best is not None and not plural:
        names = command.name_spans[best]
        phrase = " ".join(w.lower for w in main if best[0] <= w.i < best[1])
        # Only a bare noun that is also a name ("table") may fall back to others of that noun.
        rest = tuple(n for n in noun_tier if n not in names) if best[1] - best[0] == 1 else ()
        noun = head_noun or _noun_of(names[0], scene)
        return _Head((names, rest) if rest else (names,), noun, f"exact name '{phrase}'", indices.index(best[0]), False)
    if noun_tier:
        return _Head((noun_tier,), head_noun or "object", noun_why, len(main) - 1, plural)
    if last.lower in COLOURS:  # "the red" / "the red one" with "one" taken as filler
        return _Head((_graspable(scene),), "thing", "any graspable object", len(main), plural)
    return None


def _graspable(scene: Scene) -> tuple[str, ...]:
    kind = scene.domain.role("graspable")
    return tuple(o.name for o in scene.of_type(kind)) if kind else ()


def _elided_head(main: list[Word], context: GroundingContext) -> _Head | None:
    """ "the blue one", "the red" next to "the blue cup": the head is the noun said nearby."""
    noun = context.elided_noun
    nouns = context.command.vocabulary.nouns
    last = main[-1].lower
    if noun not in nouns or not (last in ("one", "ones") or last in COLOURS):
        return None
    start = len(main) if last in COLOURS else len(main) - 1
    return _Head((nouns[noun],), noun, f"'{last}' stands for '{noun}', named nearby", start, last == "ones")


def _ground_description(
    text: str,
    main: list[Word],
    relations: list[tuple[str, list[Word]]],
    plural: bool,
    context: GroundingContext,
    role_types: Sequence[str] | None,
) -> Grounding:
    scene, state = context.scene, context.state
    head = _find_head(main, context)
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
    if plural and not head.plural and len(tiers) > 1:
        tiers = (tuple(n for tier in tiers for n in tier),)  # "every table": the exact name and the others
    plural = plural or head.plural
    why = [head.why]
    filters: list[tuple[str, object]] = []
    for word in main[: head.start]:
        room = _room_named_by(word, main, context)
        if word.lower in COLOURS:
            filters.append(("colour", word.lower))
        elif room:
            if ("room", room) not in filters:
                filters.append(("room", room))
        elif word.lower == "other":
            filters.append(("other", None))
        elif word.lower not in DETERMINERS:
            why.append(f"'{word.text}' ignored")
    for relation, landmark_words in relations:
        landmark = ground_noun_phrase(landmark_words, context)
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
    return Grounding(
        text, chosen, plural=plural, reason="; ".join(why), noun=head.noun, fits_role=fits_role, landmarks=landmarks
    )


def _landmark_tiers(words: Sequence[Word], context: GroundingContext, grounded: Grounding) -> tuple[tuple[str, ...], ...]:
    """Exact-name landmarks first, then others of the same noun ("on the table" may mean the coffee table)."""
    main = [w for w in _strip_particles(words) if w.lower not in DETERMINERS and w.lower not in QUANTIFIERS]
    head = _find_head(main, context) if main else None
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
    mentioned = {n for m in context.mentions for n in m.names}
    for kind, value in filters:
        if kind == "colour":
            names = [n for n in names if (scene.object(n).colour or "").lower() == value]
            notes.append(f"colour {value}")
        elif kind == "room":
            names = [n for n in names if room_of(n, scene, state) == value or n == value]
            notes.append(f"in room {value}")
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
