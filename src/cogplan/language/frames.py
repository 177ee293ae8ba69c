"""Turning one clause into intents: finding its object, destination and recipient, and grounding them.

Where a clause has several prepositions ("put the cup on the counter in the sink") each split
into object and destination is grounded, and the split whose destination fits the verb and whose
object is found wins, a destination that can take the object ("the table in the living room")
before one that cannot ("the living room"). A leading "both" of coordinated groups pairs them
("both the table and the counter"), and "other" in a later group excludes what earlier ones name.
"next to X" as a destination is what holds X. The verb sense is then settled by what was found: "take X" picks X up,
"take X to the table" places it, "take X to me" brings it, "move to the kitchen" goes there.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

from cogplan.errors import AmbiguousReference, InvalidGoal
from cogplan.goals import Intent
from cogplan.language.annotate import Word
from cogplan.language.clauses import Clause
from cogplan.language.grounding import (
    Grounding,
    GroundingContext,
    Mention,
    describe_object,
    ground_noun_phrase,
    preposition_at,
)
from cogplan.language.lexicon import (
    BARE_DESTINATION_WORDS,
    CORRELATIVES,
    DATIVE_FRAMES,
    INSTRUMENT_PREPOSITIONS,
    RECIPIENT_VERBS,
    RECIPIENT_WORDS,
    TARGET_PREPOSITIONS,
)

Chooser = Callable[[str, Sequence[str], Sequence[str]], str]

# The object types each role of a frame accepts; grounding prefers candidates of these types.
OBJECT_TYPES = {
    "pick": ("item",), "carry": ("item",), "place": ("item",), "bring": ("item",), "find": ("item",),
    "clean": ("surface",), "open": ("container",), "close": ("container",),
    "go": ("room", "surface", "container", "location"), "come": ("room", "surface", "container", "location"),
}
DESTINATION_TYPES = ("surface", "container", "location", "room")
# Destinations an object can be left at or handed over at; a room only says where to go.
_HOLDING_TYPES = ("surface", "container", "location")
# Prepositions that make a pick verb carry its object somewhere: "get the cup to the table".
_CARRYING_PREPOSITIONS = {("to",), ("into",), ("onto",), ("towards",), ("toward",), ("over", "to"), ("back", "to"), ("on", "to"), ("in", "to")}
_RECIPIENT_PREPOSITIONS = {("for",)}
# Carrying verbs that, like "put", take "on"/"in" as the destination: "move the cup on the table".
_PUTTING_CARRY_VERBS = frozenset({"move", "return"})


@dataclass(frozen=True)
class PhraseRecord:
    """One noun phrase of the explanation: its words, its role, what it grounded to and why."""

    text: str
    role: str
    names: tuple[str, ...]
    why: str


@dataclass(frozen=True)
class FrameRecord:
    """One clause of the explanation: the verb words, their sense, and the intents it gave."""

    verb: str
    sense: str
    order: str
    intents: tuple[str, ...]
    inherited_verb: bool


@dataclass
class ClauseContext:
    """What later clauses need from earlier ones: mentions for pronouns, the last destination."""

    grounding: GroundingContext
    choose: Chooser | None
    mentions: list[Mention]
    last_target: Grounding | None = None
    last_object: Grounding | None = None
    text_mentions: tuple[tuple[int, Mention], ...] = ()
    elided_noun: str | None = None  # for the group being read: the noun it may leave out
    # Objects the clause's earlier groups name, for "other" in a later one: "... and the other cup".
    clause_mentions: list[Mention] = field(default_factory=list)


@dataclass(frozen=True)
class _Arguments:
    obj: Grounding | None
    target: Grounding | None
    relation: str | None
    recipient: bool


def clause_to_intents(clause: Clause, context: ClauseContext) -> tuple[list[Intent], FrameRecord, list[PhraseRecord]]:
    frame = clause.sense.frame
    verb_word = clause.sense.words[0]
    records: list[PhraseRecord] = []
    arguments = []
    for index in range(len(clause.groups)):
        group = list(clause.groups[index])
        if index == 0 and len(clause.groups) > 1 and len(group) > 1 and group[0].lower in CORRELATIVES:
            group = group[1:]  # "both the table and the counter": "both" pairs the phrases
        context.elided_noun = _nearby_noun(clause.groups, index, context)
        args = _read_group(group, frame, verb_word, context)
        arguments.append(args)
        if args.obj is not None and args.obj.ok and not args.obj.ambiguous:
            context.clause_mentions.append(Mention(args.obj.names, args.obj.plural, "object"))
    context.elided_noun = None
    context.clause_mentions = []
    arguments = _share_arguments(arguments, frame, clause, context)
    intents: list[Intent] = []
    for args in arguments:
        intents.extend(_intents_for(frame, args, context, records))
    _mention_coordinated_objects(records, context)
    record = FrameRecord(
        verb=clause.verb_text,
        sense=f"{' '.join(clause.sense.words)} -> {frame}",
        order=clause.marker,
        intents=tuple(str(i) for i in intents),
        inherited_verb=clause.inherited_verb,
    )
    return intents, record, records


def _mention_coordinated_objects(records: list[PhraseRecord], context: ClauseContext) -> None:
    """ "the red book and the blue book" are one group for a later "them"."""
    objects = tuple(dict.fromkeys(n for r in records if r.role == "object" for n in r.names))
    if sum(r.role == "object" for r in records) > 1 and len(objects) > 1:
        context.mentions.append(Mention(objects, True, "object"))


def _nearby_noun(groups: Sequence[tuple[Word, ...]], index: int, context: ClauseContext) -> str | None:
    """The noun of the nearest coordinated group (later ones first), else of the last object named."""
    vocabulary = context.grounding.command.vocabulary
    for other in [*groups[index + 1 :], *reversed(groups[:index])]:
        for word in other:
            noun = vocabulary.noun_for(word.lower) or vocabulary.noun_for(word.lemma)
            if noun in vocabulary.nouns:
                return noun
    scene = context.grounding.scene
    for mention in reversed(context.mentions):
        if mention.role == "object":
            nouns = {scene.object(n).noun for n in mention.names}
            return nouns.pop() if len(nouns) == 1 else None
    return None


def _read_group(words: list[Word], frame: str, verb_word: str, context: ClauseContext) -> _Arguments:
    recipient = False
    if words and words[-2:] and [w.lower for w in words[-2:]] == ["for", "me"] and verb_word not in RECIPIENT_VERBS:
        words = words[:-2]  # "for me" after most verbs is politeness
    if len(words) > 1 and words[0].lower in RECIPIENT_WORDS and frame in DATIVE_FRAMES:
        recipient, words = True, words[1:]
    words = _without_instrument(words)
    if frame in ("go", "come"):
        return _read_destination_only(words, frame, context)
    if frame == "find":
        sought = next((k for k, w in enumerate(words) if w.lower == "for" and k > 0), None)
        if sought is not None:  # "search the kitchen for the spoon": what is sought follows "for"
            words = words[sought + 1 :]
    if frame in ("clean", "find", "open", "close"):
        return _Arguments(_ground(words, frame, context), None, None, recipient)
    if words and preposition_at(words, 0, TARGET_PREPOSITIONS):
        return _split_at(words, 0, frame, context, recipient)  # no object: "move to the kitchen"
    splits: list[int | None] = [None] if frame != "place" else []
    if len(words) > 1 and words[-1].lower in BARE_DESTINATION_WORDS and frame != "pick":
        splits.append(len(words) - 1)  # "put the ball there"
    inside_preposition = 0  # "to" of "next to" is no preposition of its own
    for k in range(len(words)):
        found = preposition_at(words, k, TARGET_PREPOSITIONS) if k >= inside_preposition else None
        if found is None:
            continue
        key, length = found
        inside_preposition = k + length
        loose = frame == "pick" or (frame in ("carry", "bring") and verb_word not in _PUTTING_CARRY_VERBS)
        if loose and key not in _CARRYING_PREPOSITIONS and key not in _RECIPIENT_PREPOSITIONS:
            continue  # "take the mug on the table": "on" says which mug, not where it goes
        if key in _RECIPIENT_PREPOSITIONS and verb_word not in RECIPIENT_VERBS:
            continue
        if k == 0 and frame != "place":
            continue
        splits.append(k)
    if not splits:
        splits = [None]
    best: tuple[tuple, _Arguments] | None = None
    for position, split in enumerate(splits):
        args = _split_at(words, split, frame, context, recipient)
        score = _score(args, position, context)
        if best is None or score > best[0]:
            best = (score, args)
    assert best is not None
    return best[1]


def _without_instrument(words: list[Word]) -> list[Word]:
    for k, word in enumerate(words):
        if word.lower in INSTRUMENT_PREPOSITIONS and k > 0:
            rest = words[k + 1 :]
            for j in range(len(rest)):
                if preposition_at(rest, j, TARGET_PREPOSITIONS):
                    return words[:k] + rest[j:]
            return words[:k]
    return words


def _read_destination_only(words: list[Word], frame: str, context: ClauseContext) -> _Arguments:
    found = preposition_at(words, 0, TARGET_PREPOSITIONS) if words else None
    if found is not None:
        words = words[found[1] :]
    if not words:
        if frame == "come":
            users = tuple(o.name for o in context.grounding.scene.of_type("location"))
            return _Arguments(None, Grounding("", users[:1], reason="'come' means to the user", noun="user"), None, False)
        return _Arguments(None, None, None, False)
    return _Arguments(None, _ground(words, frame, context), None, False)


def _split_at(words: list[Word], split: int | None, frame: str, context: ClauseContext, recipient: bool) -> _Arguments:
    if split is None:
        return _Arguments(_ground(words, frame, context) if words else None, None, None, recipient)
    found = preposition_at(words, split, TARGET_PREPOSITIONS) if split < len(words) - 1 else None
    if found is None:  # a bare destination: "there", "here", "inside"
        key, object_words, target_words = (), words[:split], words[split:]
    else:
        key, length = found
        object_words, target_words = words[:split], words[split + length :]
    obj = _ground(object_words, frame, context) if object_words else None
    relation = TARGET_PREPOSITIONS.get(key)
    target = ground_noun_phrase(target_words, _with_mentions(context), DESTINATION_TYPES) if target_words else None
    if target is not None and not target.names and target.error is None:
        target = None
    if target is not None and target.ok and relation == "beside":
        target, relation = _place_beside(target, context), None
    return _Arguments(obj, target, relation, recipient)


def _place_beside(landmark: Grounding, context: ClauseContext) -> Grounding:
    """ "put the apple next to the bowl": on or in what holds the bowl; furniture has no "beside"."""
    scene, state = context.grounding.scene, context.grounding.state
    holders = tuple(dict.fromkeys(
        atom.args[1] for name in landmark.names for predicate in ("on", "in") for atom in state.matching(predicate, name, None)
    ))
    if not holders or any(scene.object(n).type != "item" for n in landmark.names):
        said = landmark.phrase
        return Grounding(said, error=InvalidGoal(f"cogplan can put things on or in furniture, not next to {said}"))
    why = f"next to {', '.join(landmark.names)}: where it is, {', '.join(holders)}"
    return Grounding(landmark.phrase, holders, reason=why, noun=scene.object(holders[0]).noun)


def _ground(words: list[Word], frame: str, context: ClauseContext) -> Grounding:
    return ground_noun_phrase(words, _with_mentions(context, context.elided_noun), OBJECT_TYPES.get(frame))


def _with_mentions(context: ClauseContext, elided_noun: str | None = None) -> GroundingContext:
    base = context.grounding
    mentions = (*context.mentions, *context.clause_mentions)
    return GroundingContext(base.command, base.scene, base.state, mentions, context.text_mentions, elided_noun)


def mentions_in_text(clauses: Sequence[Clause], context: ClauseContext) -> tuple[tuple[int, Mention], ...]:
    """The objects each clause names outright (no pronouns, no questions asked), by text position."""
    found: list[tuple[int, Mention]] = []
    for clause in clauses:
        for group in clause.groups:
            if not group:
                continue
            args = _read_group(list(group), clause.sense.frame, clause.sense.words[0], context)
            for grounding, role in ((args.obj, "object"), (args.target, "target")):
                if grounding is not None and grounding.ok and not grounding.ambiguous and not grounding.reason.startswith("pronoun"):
                    if grounding.landmarks:
                        found.append((group[0].i, Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark")))
                    found.append((group[0].i, Mention(grounding.names, grounding.plural, role)))
    return tuple(found)


def _score(args: _Arguments, position: int, context: ClauseContext) -> tuple:
    """How good a split is: no errors, a destination found, then one that can take the object ("the
    table in the living room" over "the living room", "the counter next to the bowl" over "the
    bowl"), a settled object and destination, lateness."""
    no_errors = all(g is None or g.error is None for g in (args.obj, args.target))
    target_fits = args.target is not None and args.target.ok
    scene = context.grounding.scene
    holds_things = target_fits and all(scene.object(n).type in _HOLDING_TYPES for n in args.target.names)
    object_settled = args.obj is not None and args.obj.ok and not args.obj.ambiguous
    target_settled = args.target is not None and args.target.ok and not args.target.ambiguous
    return (no_errors, target_fits, holds_things, object_settled, target_settled, position)


def _share_arguments(arguments: list[_Arguments], frame: str, clause: Clause, context: ClauseContext) -> list[_Arguments]:
    """Coordinated groups share what they leave out: "the red cup and the blue cup in the sink"."""
    shared = list(arguments)
    for k, args in enumerate(shared):
        target, obj = args.target, args.obj
        if target is None and frame in ("place", "carry", "bring"):
            later = [a.target for a in shared[k + 1 :] if a.target is not None]
            earlier = [a.target for a in shared[:k] if a.target is not None]
            if later or earlier:
                target = (later or earlier[::-1])[0]
            elif clause.inherited_verb and context.last_target is not None:
                target = context.last_target
        if obj is None and k > 0 and frame not in ("go", "come"):
            obj = shared[k - 1].obj
        elif obj is None and clause.inherited_verb and frame not in ("go", "come"):
            obj = context.last_object  # "put the apple on the table and then on the counter"
        relation = args.relation if args.target is not None else next(
            (a.relation for a in shared if a.target is target and target is not None), None
        )
        shared[k] = _Arguments(obj, target, relation, args.recipient)
    return shared


def _intents_for(frame: str, args: _Arguments, context: ClauseContext, records: list[PhraseRecord]) -> list[Intent]:
    scene = context.grounding.scene
    objects = _resolve(args.obj, "object", context, records) if args.obj is not None else ()
    if objects:
        context.last_object = Grounding(args.obj.phrase, objects, len(objects) > 1, args.obj.reason, args.obj.noun)
    targets = _resolve(args.target, "target", context, records) if args.target is not None else ()
    target = targets[0] if targets else None
    if args.target is not None and target is not None:
        context.last_target = args.target
    target_type = scene.object(target).type if target else None
    if frame in ("go", "come"):
        return [Intent("go", None, target)]
    if frame in ("clean", "find", "open", "close"):
        return [Intent(frame, o) for o in objects] or [Intent(frame, None)]
    if not objects:
        if target is not None and frame in ("pick", "carry"):  # "move to the kitchen", "get to the sofa"
            return [Intent("go", None, target)]
        return [Intent("bring" if args.recipient else _default_verb(frame), None, target, args.relation)]
    intents: list[Intent] = []
    for obj in objects:
        if target is None:
            verb = "bring" if args.recipient else _default_verb(frame)
            intents.append(Intent(verb, obj, None, None) if verb != "place" else Intent("place", obj, None, args.relation))
        elif target_type == "location":
            intents.append(Intent("bring", obj))
        elif target_type == "room" and frame != "place":
            intents.extend([Intent("pick", obj), Intent("go", None, target)])
        else:
            relation = {"surface": "on", "container": "in"}.get(target_type or "", args.relation)
            intents.append(Intent("place", obj, target, relation))
    return intents


def _default_verb(frame: str) -> str:
    """What a carrying verb means with nothing said about where: "take the apple" picks it up."""
    return {"pick": "pick", "carry": "pick", "bring": "bring"}.get(frame, "place")


def _resolve(grounding: Grounding, role: str, context: ClauseContext, records: list[PhraseRecord]) -> tuple[str, ...]:
    scene, state = context.grounding.scene, context.grounding.state
    if grounding.error is not None:
        raise grounding.error
    names = grounding.names
    why = grounding.reason
    if grounding.ambiguous and not grounding.fits_role:
        names = names[:1]  # none can play this role; goals.py says why (InvalidGoal), not "which one?"
    elif grounding.ambiguous:
        if context.choose is None:
            raise AmbiguousReference(_question(grounding), candidates=list(names))
        descriptions = [describe_object(n, scene, state) for n in names]
        chosen = context.choose(_question(grounding), list(names), descriptions)
        if chosen not in names:
            raise AmbiguousReference(f"{_question(grounding)} ({chosen!r} is not one of them)", candidates=list(names))
        names = (chosen,)
        why += f"; the user chose {chosen}"
    records.append(PhraseRecord(grounding.phrase, role, names, why))
    if grounding.landmarks:  # "the ball from the sofa ... put it there": the sofa is a place mentioned
        context.mentions.append(Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark"))
    context.mentions.append(Mention(names, grounding.plural or len(names) > 1, role))
    return names


def _question(grounding: Grounding) -> str:
    names = list(grounding.names)
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]
    return f"Which {grounding.noun}: {listed}?"
