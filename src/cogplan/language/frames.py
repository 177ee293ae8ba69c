"""Turning one clause into intents: finding its object, destination and recipient, and grounding them.

How a clause's words are read depends on its verb's kind (senses.py); the intent it gives is
the verb's own, or for argument-dependent verbs the one the domain's [roles] name. Roles are
grounded against the types the intent's ``object``/``target`` accept.

Where a clause has several prepositions ("put the cup on the counter in the sink") each split
into object and destination is grounded, and the split whose destination fits the verb and whose
object is found wins, a destination that can take the object ("the table in the living room")
before one that cannot ("the living room"). A leading "both" of coordinated groups pairs them
("both the table and the counter"), and "other" in a later group excludes what earlier ones name.
"next to X" (or "behind X", "left of X") as a destination is what holds X; a later group that
only says so ("on the desk, left of the laptop") adds nothing. A vessel destination said to be
where it is not ("on the plate on the table") goes there too. A put verb that names no place
goes to its intent's declared destination ("throw away the can": a bin). The verb sense is then settled by what was found: "take X" is
the ``take`` role, "take X to the table" ``put``, "take X to me" ``give``, "take X to the kitchen" ``take``
then ``go`` (a room takes no objects), "move to the kitchen" ``go``. An ``act`` verb's "in the
microwave" (or "with the microwave") is kept as its target when it fits the intent's target
types, else it narrows the object ("clean the table in the living room"). A recipient ("get me
...") is shared by coordinated and repeated objects. Coordinated phrases name different objects
where they can ("the toilet paper and an empty roll"); a vessel whose scene says it ``carries_along``,
named with a smaller thing going to the same place, carries it there ("move a plate and a knife to
the sink"). Where a carried object was said to come from, fitting nothing, is left out ("move the
book from the shelf to the bed" with the book on the desk), and a thing said to be in such a vessel
where it is not goes in it ("move a knife in a mug to the sink"), as does what is named after what
it holds ("the plate with a knife and a tomato in the fridge"). Phrases are settled by settling.py; an
indefinite one ("a cup") gives one intent whose `any_of` lists every candidate. "a slice of it" is the
pronoun's object, sliced; "into pieces" after an act says what it makes of the object, not where it goes.
"from one table to another" is a table other than where the object is; "where it came from" and "in its
original spot" say the place is where the object was. "remove from the fridge", with no object, takes the
last one named; "place to cups in a drawer" is two cups; an act's "it" is the last thing it can be done to
("put a tomato in a pan and cut it"); "in it" after a vessel said to hold something is in it ("a pan with a knife and a tomato in it").
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

from cogplan.errors import InvalidGoal, UnknownObject
from cogplan.goals import Intent
from cogplan.language.annotate import Word
from cogplan.language.clauses import Clause
from cogplan.language.grounding import ground_noun_phrase
from cogplan.language.pronouns import operator_grounding
from cogplan.language.references import Grounding, GroundingContext, Mention, preposition_at
from cogplan.language.lexicon import (
    BARE_DESTINATION_WORDS,
    CONTENT_STATE_WORDS,
    CONTENT_VERBS,
    CONTENT_WORDS,
    CORRELATIVES,
    DATIVE_KINDS,
    DETERMINERS,
    FETCHING_VERBS,
    INSTRUMENT_PREPOSITIONS,
    NEAR_PREPOSITIONS,
    ORIGIN_CLAUSES,
    ORIGIN_NOUNS,
    ORIGIN_OWNERS,
    OTHER_WORDS,
    PARTICLES,
    PUTTING_CARRY_VERBS,
    QUANTIFIERS,
    RECIPIENT_WORDS,
    RETURNING_VERBS,
    SIDE_WORDS,
    TARGET_PREPOSITIONS,
    WORKING_WORDS,
)
from cogplan.language.settling import Chooser, settle_grounding
from cogplan.language.senses import (
    PLACE_KINDS,
    VerbSense,
    destination_types,
    object_types,
    role_intent_name,
    sense_by_its_light,
    takes_objects,
)
from cogplan.world import Scene, parse_atom
from cogplan.world.queries import holders, is_graspable, template_predicate

# Prepositions that make a take verb carry its object somewhere: "get the cup to the table".
_CARRYING_PREPOSITIONS = {("to",), ("into",), ("onto",), ("towards",), ("toward",), ("over", "to"), ("back", "to"), ("on", "to"), ("in", "to")}
_RECIPIENT_PREPOSITIONS = {("for",)}
# Kinds whose clause can carry an object to a destination.
_CARRYING_KINDS = frozenset({"put", "carry", "give"})
# Words that open where a carried object comes from: "move the book from the shelf to the bed".
_SOURCE_WORDS = frozenset({"from", "off"})
# What "with X in ..." ends on when it says what holds X, not where: "with keys on it", "with a plate in hand".
_HELD_WORDS = frozenset({"it", "them", "hand", "hands"})
# Destination relations read as a place of the scene's: the word for each, in messages.
_PLACED_BY = {"beside": "next to", "under": "under"}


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
    last_recipient: bool = False  # the last clause named a recipient: "get me ..."
    text_mentions: tuple[tuple[int, Mention], ...] = ()
    elided_noun: str | None = None  # for the group being read: the noun it may leave out
    # Objects the clause's earlier groups name, for "other" in a later one: "... and the other cup".
    clause_mentions: list[Mention] = field(default_factory=list)
    # Noun -> what it means in this command, from where a later clause puts it: "chill a cup, put it in
    # the coffee machine" (which takes only mugs): the cup is a mug.
    meant: Mapping[str, tuple[str, ...]] = field(default_factory=dict)


@dataclass(frozen=True)
class _Arguments:
    obj: Grounding | None
    target: Grounding | None
    relation: str | None
    recipient: bool
    # What the object, a vessel, holds or is to hold: "a mug with a fork in it", and how ("in").
    contents: Grounding | None = None
    contents_relation: str | None = None
    # Where the destination, a vessel, goes in turn: "put the pen in the mug on the desk" (mug on desk).
    onward: Grounding | None = None
    # Where an act verb's object ends up: "heat the egg inside the bin", said of an egg not in the bin.
    afterwards: Grounding | None = None
    # The target is the verb's declared destination, none being said: "put away the sponge".
    unsaid_target: bool = False


def clause_to_intents(clause: Clause, context: ClauseContext) -> tuple[list[Intent], FrameRecord, list[PhraseRecord]]:
    words = [w for group in clause.groups for w in group]
    sense = sense_by_its_light(clause.sense, words, context.grounding.command.name_spans, context.grounding.scene)
    records: list[PhraseRecord] = []
    arguments = []
    groups = _with_contents_joined(clause.groups)
    for index in range(len(groups)):
        group = list(groups[index])
        if index == 0 and len(groups) > 1 and len(group) > 1 and group[0].lower in CORRELATIVES:
            group = group[1:]  # "both the table and the counter": "both" pairs the phrases
        if arguments and arguments[-1].target is not None and (_says_relation(group, 0, "beside") or _says_which_side(group)):
            continue  # "on the desk, left of the computer", "... one on the left": where on the desk, which no fact tests
        if arguments and arguments[-1].target is not None and any(w.lower == "between" for w in groups[index - 1]):
            continue  # "between the mug and the bowl": the second landmark of "between"
        context.elided_noun = _nearby_noun(groups, index, context)
        if clause.object_of is not None:  # "slice and heat the tomato": the words are heat's, the object slice's too
            args = _Arguments(_read_group(group, clause.object_of, context).obj, None, None, False)
        else:
            args = _read_group(group, sense, context)
        arguments.append(args)
        if args.obj is not None and args.obj.ok and not args.obj.ambiguous:
            context.clause_mentions.append(Mention(args.obj.names, args.obj.plural, "object", args.obj.indefinite))
    context.elided_noun = None
    context.clause_mentions = []
    arguments = _share_arguments(arguments, sense, clause, context)
    arguments = _two_of_a_kind(_more_contents(_carried_together(arguments, sense, context), sense, context))
    intents: list[Intent] = []
    named: list[tuple[Grounding, tuple[str, ...]]] = []  # each group's object phrase and what it settled on
    mentioned_before = len(context.mentions)
    for args in arguments:
        args = _other_than_named(args, named)
        args = _into_the_vessel_settled(args, named)
        before = context.last_object
        intents.extend(_intents_for(sense, args, context, records))
        if args.obj is not None and context.last_object is not None and context.last_object is not before:
            named.append((args.obj, context.last_object.names))
    _mention_coordinated_objects(context.mentions[mentioned_before:], context)
    record = FrameRecord(
        verb=clause.verb_text,
        sense=f"{' '.join(sense.words)} -> {sense.intent}",
        order=clause.marker,
        intents=tuple(str(i) for i in intents),
        inherited_verb=clause.inherited_verb,
    )
    return intents, record, records


def _into_the_vessel_settled(args: _Arguments, named: list[tuple[Grounding, tuple[str, ...]]]) -> _Arguments:
    """ "a pan with a knife and a lettuce slice in the fridge": the slice goes in the pan the clause settled on."""
    for phrase, names in named:
        if args.target is phrase and len(names) == 1:
            return replace(args, target=replace(phrase, names=names, indefinite=False))
    return args


def _other_than_named(args: _Arguments, named: list[tuple[Grounding, tuple[str, ...]]]) -> _Arguments:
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


def _with_contents_joined(groups: Sequence[tuple[Word, ...]]) -> list[tuple[Word, ...]]:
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


def _says_relation(words: Sequence[Word], k: int, relation: str) -> bool:
    """Whether a preposition of `relation` ("in", "beside") starts at words[k]."""
    found = preposition_at(words, k, TARGET_PREPOSITIONS)
    return found is not None and TARGET_PREPOSITIONS[found[0]] == relation


def _says_which_side(words: Sequence[Word]) -> bool:
    """ "place two pillows on the chair, one on the left and one on the right": which of them goes on which side."""
    said = [w.lower for w in words]
    if said[:1] != ["one"] and said[:2] != ["the", "other"]:
        return False
    start = 1 if said[0] == "one" else 2
    found = preposition_at(words, start, TARGET_PREPOSITIONS)
    return found is not None and all(w in DETERMINERS or w in SIDE_WORDS for w in said[start + found[1] :])


def _mention_coordinated_objects(mentions: Sequence[Mention], context: ClauseContext) -> None:
    """ "the red book and the blue book" are one group for a later "them"; of "a pen and a plate",
    the first pen stands for any one."""
    objects = [m for m in mentions if m.role == "object"]
    names: list[str] = []
    for mention in objects:  # an any-one mention stands for one the others do not name
        free = [n for n in mention.names if n not in names]
        names.extend(free[:1] if mention.indefinite else free)
    if len(objects) > 1 and len(names) > 1:
        context.mentions.append(Mention(tuple(names), True, "object"))


def _nearby_noun(groups: Sequence[tuple[Word, ...]], index: int, context: ClauseContext) -> str | None:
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


def _names_recipient(sense: VerbSense) -> bool:
    """Whether a trailing "for me" names who receives the object rather than being polite."""
    return sense.kind == "give" or sense.words[0] in FETCHING_VERBS


def _read_group(words: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments:
    """The group's arguments, with the states what it says its object holds asks for ("a bowl of water"),
    and, for "put it back" with no place said, where the object was."""
    words = _without_result(words, context.grounding.scene)
    words, said_states = _contents_states(words, context.grounding.scene)
    words, part_states = _part_of_pronoun(words, context.grounding.scene)
    said_states = (*said_states, *part_states)
    words, origin = _without_origin(words)
    args = _read_words(words, sense, context)
    if said_states and args.obj is not None and args.obj.ok:
        args = replace(args, obj=replace(args.obj, states=tuple(dict.fromkeys((*args.obj.states, *said_states)))))
    if args.target is None and args.obj is not None and args.obj.ok and (origin or _puts_back(words, sense)):
        args = replace(args, target=_where_it_was(args.obj, context))
    if sense.kind == "act" and args.obj is not None and args.obj.ok and args.obj.reason.startswith("pronoun"):
        args = replace(args, obj=_pronoun_that_can(args.obj, sense, context))
    return args


def _pronoun_that_can(obj: Grounding, sense: VerbSense, context: ClauseContext) -> Grounding:
    """ "put a tomato in a pan and cut it": "it" is the last thing mentioned that the act can be done to."""
    scene = context.grounding.scene
    if all(_meets_needs(sense, n, scene) for n in obj.names):
        return obj
    for mention in reversed(context.mentions):
        if mention.role == "object" and mention.names and all(_meets_needs(sense, n, scene) for n in mention.names):
            why = f"{obj.reason}; the last that can be {scene_intent(sense, context).refusal}: {', '.join(mention.names)}"
            return replace(obj, names=mention.names, reason=why, plural=mention.plural and not mention.indefinite,
                           indefinite=mention.indefinite, noun=scene.object(mention.names[0]).noun)
    return obj


def _meets_needs(sense: VerbSense, name: str, scene: Scene) -> bool:
    """Whether the intent's static needs of its object hold of `name`: only what is sliceable is sliced."""
    return _needs_hold(sense, "?object", name, scene)


def _contents_states(words: list[Word], scene: Scene) -> tuple[list[Word], tuple[str, ...]]:
    """ "a bowl of water", "a mug filled with water": the words without what it holds, when that is a state word."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower in ("with", "of") and words[k + 1].lower in states:
            if k + 2 < len(words) and words[k + 2].pos in ("NOUN", "PROPN"):
                continue  # "a pan with sliced potato": the state is the potato's
            start = k - 1 if words[k - 1].lower in CONTENT_STATE_WORDS and k > 1 else k
            return [*words[:start], *words[k + 2 :]], (states[words[k + 1].lower],)
    return words, ()


def _without_result(words: list[Word], scene: Scene) -> list[Word]:
    """ "cut an apple in a pan into pieces": "into" a state word says what the act makes of it, not where it goes."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower != "into":
            continue
        end = k + 1
        while end < len(words) - 1 and (words[end].lower in QUANTIFIERS or words[end].lower in DETERMINERS):
            end += 1  # "into two pieces"
        if words[end].lower in states and words[end].lower not in ("water",):
            return [*words[:k], *words[end + 1 :]]
    return words


def _part_of_pronoun(words: list[Word], scene: Scene) -> tuple[list[Word], tuple[str, ...]]:
    """ "cook a slice of it", "a piece of them": the pronoun, with the state its part noun names (sliced)."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower == "of" and words[k + 1].lower in ("it", "them") and words[k - 1].lower in states:
            if all(w.lower in DETERMINERS or w.lower in QUANTIFIERS for w in words[: k - 1]):
                return words[k + 1 :], (states[words[k - 1].lower],)
    return words, ()


def _without_origin(words: list[Word]) -> tuple[list[Word], bool]:
    """ "... in the sink where it came from", "... in its original spot": the words without where the object
    was, and whether they said it (the place, if none is left, is where it was)."""
    said = [w.lower for w in words]
    for k in range(1, len(words)):
        if tuple(said[k:]) in ORIGIN_CLAUSES:
            return words[:k], True
    for k in range(1, len(words) - 1):
        if preposition_at(words, k, TARGET_PREPOSITIONS) is None or said[k + 1] not in ORIGIN_OWNERS:
            continue
        end = k + 2 + (said[k + 2 : k + 3] == ["'s"])  # "it 's spot"
        end += said[end : end + 1] == ["original"]
        if end < len(words) and said[end] in ORIGIN_NOUNS:
            if end + 1 < len(words) and preposition_at(words, end + 1, TARGET_PREPOSITIONS):
                return [*words[:k], *words[end + 1 :]], False  # "in its spot on the table": on the table
            return [*words[:k], *words[end + 1 :]], True
    return words, False


def _puts_back(words: list[Word], sense: VerbSense) -> bool:
    """ "put it back", "return the knife", "replace it": to where it was."""
    said_back = any(w.lower == "back" for w in words) or sense.words[0] in RETURNING_VERBS
    return sense.kind in ("put", "carry") and said_back


def _where_it_was(obj: Grounding, context: ClauseContext) -> Grounding | None:
    """Where the words said the object was ("from the fridge"), else where it is at the start."""
    scene, state = context.grounding.scene, context.grounding.state
    places = obj.landmarks or tuple(dict.fromkeys(h for name in obj.names for h in holders(name, scene, state)))
    if not places:
        return None
    why = f"'back': where {', '.join(obj.names)} was, {', '.join(places)}"
    return Grounding("back", places, reason=why, noun=scene.object(places[0]).noun, indefinite=len(places) > 1)


def _read_words(words: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments:
    kind = sense.kind
    recipient = False
    if words and words[-2:] and [w.lower for w in words[-2:]] == ["for", "me"] and not _names_recipient(sense):
        words = words[:-2]  # "for me" after most verbs is politeness
    if len(words) > 1 and words[0].lower in RECIPIENT_WORDS and kind in DATIVE_KINDS:
        recipient, words = True, words[1:]
    if kind == "act":
        return _read_act(words, sense, context)
    if kind in ("take", "carry") and _names_only_a_source(words, context):
        words = [_pronoun_at(words[0]), *words]  # "put it in the fridge, remove from fridge": remove it
    words, held, held_relation = _split_contents(words) if kind in _CARRYING_KINDS | {"take"} else (words, [], None)
    words = _without_instrument(_to_for_two(words) if kind in _CARRYING_KINDS else words)
    if kind in PLACE_KINDS:
        return _read_destination_only(words, sense, context)
    if kind in _CARRYING_KINDS and (elsewhere := _one_to_another(words, sense, context)) is not None:
        return replace(elsewhere, recipient=recipient)
    if kind == "find":
        if len(words) > 1 and words[0].lower in ("at", "for"):
            words = words[1:]  # "look at the book"
        sought = next((k for k, w in enumerate(words) if w.lower == "for" and k > 0), None)
        if sought is not None:  # "search the kitchen for the spoon": what is sought follows "for"
            words = words[sought + 1 :]
        return _Arguments(_ground(words, sense, context), None, None, recipient)
    if words and preposition_at(words, 0, TARGET_PREPOSITIONS):
        return _split_at(words, 0, sense, context, recipient)  # no object: "move to the kitchen"
    # A put verb needs a place in the words, unless it declares where things go: "throw away the tube on the toilet"
    splits: list[int | None] = [None] if kind != "put" or scene_intent(sense, context).destination else []
    if len(words) > 1 and words[-1].lower in BARE_DESTINATION_WORDS and kind != "take":
        splits.append(len(words) - 1)  # "put the ball there"
    inside_preposition = 0  # "to" of "next to" is no preposition of its own
    for k in range(len(words)):
        found = preposition_at(words, k, TARGET_PREPOSITIONS) if k >= inside_preposition else None
        if found is None:
            continue
        key, length = found
        inside_preposition = k + length
        loose = kind == "take" or (kind in ("carry", "give") and sense.words[0] not in PUTTING_CARRY_VERBS)
        if loose and key not in _CARRYING_PREPOSITIONS and key not in _RECIPIENT_PREPOSITIONS:
            continue  # "take the mug on the table": "on" says which mug, not where it goes
        if key in _RECIPIENT_PREPOSITIONS and not _names_recipient(sense):
            continue
        if k == 0 and kind != "put":
            continue
        if k > 1 and words[0].lower in ("it", "them") and _says_relation(words, 1, "in"):
            continue  # "put it inside the pot onto the sink": a pronoun takes no place after it to say which
        splits.append(k)
    if not splits:
        splits = [None]
    best: tuple[tuple, _Arguments] | None = None
    for position, split in enumerate(splits):
        args = _split_at(words, split, sense, context, recipient)
        score = _score(args, position, context, sense)
        if best is None or score > best[0]:
            best = (score, args)
    assert best is not None
    return _with_contents(best[1], held, held_relation, sense, context)


def _to_for_two(words: list[Word]) -> list[Word]:
    """ "place to cups in a drawer", "move to white rags to a shelf": "to" before a plural noun with a place
    still to come is a slip for "two"."""
    if len(words) < 4 or words[0].lower != "to" or not any(w.is_plural_noun for w in words[1:3]):
        return words
    if words[1].lower in DETERMINERS or not any(preposition_at(words, k, TARGET_PREPOSITIONS) for k in range(2, len(words))):
        return words
    return [replace(words[0], text="two", lower="two", lemma="two", pos="NUM", tag="CD"), *words[1:]]


def _names_only_a_source(words: list[Word], context: ClauseContext) -> bool:
    """ "from the fridge": where the object comes from, and nothing graspable; not "from the fridge the egg"."""
    if len(words) < 2 or words[0].lower not in _SOURCE_WORDS:
        return False
    place = ground_noun_phrase(words[1:], _with_mentions(context))
    scene = context.grounding.scene
    return place.ok and not any(is_graspable(n, scene) for n in place.names)


def _pronoun_at(word: Word) -> Word:
    """An "it" standing where the words left out the object they speak of."""
    return replace(word, text="it", lower="it", lemma="it", pos="PRON", tag="PRP")


def _one_to_another(words: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments | None:
    """ "move the phones from one table to another": to one of those things other than where the object is
    (the same one, when it is the only one: "from one end of the desk to the other")."""
    start = next((k for k in range(1, len(words) - 3) if [w.lower for w in words[k : k + 2]] == ["from", "one"]), None)
    to = next((j for j in range(start + 3, len(words) - 1) if words[j].lower == "to"), None) if start is not None else None
    if to is None or not _says_another(words[to + 1 :]):
        return None
    scene, state = context.grounding.scene, context.grounding.state
    obj = _ground(words[:start], sense, context)
    place = ground_noun_phrase(words[start + 2 : to], _with_mentions(context), destination_types(scene))
    if not obj.ok or not place.ok or not all(takes_objects(n, scene) for n in place.names):
        return None
    where = {h for name in obj.names for h in holders(name, scene, state)}
    others = tuple(n for n in place.names if n not in where) or place.names
    why = f"{place.reason}; another than where {', '.join(obj.names)} is"
    phrase = " ".join(w.text for w in words[start:])
    return _Arguments(obj, Grounding(phrase, others, reason=why, noun=place.noun, indefinite=len(others) > 1), None, False)


def _says_another(words: Sequence[Word]) -> bool:
    """ "another", "another one", "the other", "the next one": one more of what was named before."""
    said = [w.lower for w in words]
    if said[:1] == ["another"]:
        rest = said[1:]
    elif said[:1] in (["the"], ["a"]) and said[1:2] and said[1] in OTHER_WORDS:
        rest = said[2:]
    else:
        return False
    return rest in ([], ["one"])


def _split_contents(words: list[Word]) -> tuple[list[Word], list[Word], str | None]:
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


def _with_contents(
    args: _Arguments, held: list[Word], relation: str | None, sense: VerbSense, context: ClauseContext
) -> _Arguments:
    """Keep what the object holds when the object is a vessel and the words name graspable things."""
    if not held or args.obj is None or not args.obj.ok:
        return args
    scene = context.grounding.scene
    if not all(takes_objects(n, scene) and is_graspable(n, scene) for n in args.obj.names):
        return _with_its_vessel(args, held, sense, context)  # "put the knife with the fork in the drawer": together
    contents = ground_noun_phrase(held, _with_mentions(context), object_types(sense, scene))
    if not contents.ok or not all(is_graspable(n, scene) for n in contents.names):
        return args
    return replace(args, contents=contents, contents_relation=relation)


def _with_its_vessel(args: _Arguments, held: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments:
    """ "put a knife with a plate in the sink": a thing put somewhere with a vessel that carries things
    along goes in the vessel, and the vessel there (as "a plate and a knife" do)."""
    scene = context.grounding.scene
    if sense.kind not in ("put", "carry") or args.target is None or not args.target.ok:
        return args
    vessel = ground_noun_phrase(held, _with_mentions(context), object_types(sense, scene))
    if not _carries_along(vessel, scene) or any(n in vessel.names for n in args.target.names):
        return args
    return replace(args, obj=vessel, contents=args.obj, contents_relation=None)


def _read_act(words: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments:
    """An object, and where or with what ("in the microwave", "with the microwave") when that
    phrase fits the intent's target types; an instrument that does not fit is left out."""
    scene = context.grounding.scene
    target_types = scene.domain.intents[sense.intent].target_types
    for k in range(0, len(words) if target_types else 0):
        if words[k].lower in INSTRUMENT_PREPOSITIONS or (words[k].lower in NEAR_PREPOSITIONS and k > 0):
            key, length, relation = (words[k].lower,), 1, words[k].lower
        elif (found := preposition_at(words, k, TARGET_PREPOSITIONS)) is not None:
            key, length = found
            relation = TARGET_PREPOSITIONS[key]
        else:
            continue
        place = _without_instrument(words[k + length :])
        while len(place) > 1 and place[-1].lower in WORKING_WORDS:
            place = place[:-1]  # "with the lamp on"
        if not place:
            continue
        target = ground_noun_phrase(place, _with_mentions(context), target_types)
        if not target.ok or not all(scene.is_a(n, *target_types) and _can_act_with(sense, n, scene) for n in target.names):
            if relation in ("on", "in") and (later := _act_then_put(words, k, place, sense, context)) is not None:
                return later
            continue  # "clean the table in the living room", "heat the egg in the bin": it says which one
        obj = _ground(_without_instrument(words[:k]), sense, context) if k else None  # "and cool in the fridge"
        if obj is None or obj.error is None:
            return _Arguments(obj, target, relation, False)
    words, held = _held_in_hand(words, context)
    if held is None and not target_types and not _acts_on_graspables(sense, scene):
        words, held = _held_with(words, context)  # "turn on a lamp with a watch"; not "cut the tomato with the knife"
    words = [] if words and words[0].lower in INSTRUMENT_PREPOSITIONS else _without_instrument(words)  # "fill with water"
    return _Arguments(_ground(words, sense, context) if words else None, None, None, False, held)


def _act_then_put(words: list[Word], k: int, place: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments | None:
    """ "heat the egg inside the bin", "cool the pan on the stove": where the words put an object it is not at
    (a place it could go, and no instrument) is where it goes after the act."""
    if k == 0:
        return None
    scene = context.grounding.scene
    said = _ground(_without_instrument(words), sense, context)  # the object where the words say it is
    if not said.relaxed:
        return None  # "clean the table in the living room", "heat the egg on the table": which one
    obj = _ground(_without_instrument(words[:k]), sense, context)
    destination = ground_noun_phrase(place, _with_mentions(context), destination_types(scene))
    if not obj.ok or not destination.ok or not all(takes_objects(n, scene) for n in destination.names):
        return None
    return _Arguments(obj, None, None, False, afterwards=destination)


def _held_in_hand(words: list[Word], context: ClauseContext) -> tuple[list[Word], Grounding | None]:
    """ "turn on the lamp with a book in hand": the words without it, and the book, to be held meanwhile."""
    for k in range(1, len(words) - 2):
        if words[k].lower != "with":
            continue
        for j in range(k + 2, len(words)):
            if words[j].lower in ("hand", "hands") and words[j - 1].lower in ("in", "your", "the", "its", "my"):
                start = j - 1 if words[j - 1].lower == "in" else j - 2
                if start <= k + 1 or words[start].lower != "in":
                    break
                scene = context.grounding.scene
                held = ground_noun_phrase(words[k + 1 : start], _with_mentions(context), object_types(_take_sense(scene), scene))
                if held.ok and all(is_graspable(n, scene) for n in held.names):
                    return words[:k] + words[j + 1 :], held
                break
    return words, None


def _acts_on_graspables(sense: VerbSense, scene: Scene) -> bool:
    graspable = scene.domain.role("graspable")
    return any(graspable and scene.domain.is_a(kind, graspable) for kind in scene.domain.intents[sense.intent].object_types)


def _held_with(words: list[Word], context: ClauseContext) -> tuple[list[Word], Grounding | None]:
    """ "turn on a lamp with a watch": for a verb of furniture that takes no instrument, a graspable thing it is done with is held."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        if words[k].lower == "with":
            held = ground_noun_phrase(words[k + 1 :], _with_mentions(context), object_types(_take_sense(scene), scene))
            if held.ok and all(is_graspable(n, scene) for n in held.names):
                return words[:k], held
            break
    return words, None


def _take_sense(scene: Scene) -> VerbSense:
    take = role_intent_name(scene, "take")
    return VerbSense((take,), take, scene.domain.intents[take].kind)


def _can_act_with(sense: VerbSense, target: str, scene: Scene) -> bool:
    """Whether the intent's static needs of its target hold: only what heats can heat."""
    return _needs_hold(sense, "?target", target, scene)


def _needs_hold(sense: VerbSense, role: str, name: str, scene: Scene) -> bool:
    needs = [r.replace(role, name) for r in scene.domain.intents[sense.intent].requires if role in r]
    return all(parse_atom(r) in scene.initial_state for r in needs if "?" not in r)


def _without_instrument(words: list[Word]) -> list[Word]:
    """The words without "with the sponge", and without a description of what an object holds:
    "the bowl with a spoon in it" is the bowl (whether the spoon is in it yet or not)."""
    for k, word in enumerate(words):
        if word.lower in INSTRUMENT_PREPOSITIONS and k > 0:
            rest = words[k + 1 :]
            for j in range(len(rest)):
                found = preposition_at(rest, j, TARGET_PREPOSITIONS)
                if found and j + found[1] < len(rest) and rest[j + found[1]].lower in _HELD_WORDS:
                    return words[:k] + _without_instrument(rest[j + found[1] + 1 :])  # "with keys on it"
                if found:
                    return words[:k] + rest[j:]
            return words[:k]
    return words


def _read_destination_only(words: list[Word], sense: VerbSense, context: ClauseContext) -> _Arguments:
    found = preposition_at(words, 0, TARGET_PREPOSITIONS) if words else None
    if found is not None:
        words = words[found[1] :]
    if all(w.lower in PARTICLES for w in words):  # "come back", "come over"
        if sense.kind == "come":
            operator = operator_grounding("", f"'{sense.words[0]}'", context.grounding.scene)
            return _Arguments(None, operator, None, False)
        return _Arguments(None, None, None, False)
    return _Arguments(None, _ground(words, sense, context), None, False)


def _split_at(words: list[Word], split: int | None, sense: VerbSense, context: ClauseContext, recipient: bool) -> _Arguments:
    if split is None:
        unsaid = _unsaid_destination(sense, context) if sense.kind == "put" else None
        obj = _ground(words, sense, context) if words else None
        if obj is not None and obj.ok and unsaid is not None and unsaid.ok:
            unsaid = _place_that_takes(obj, unsaid, context)  # "put away the fork": in a drawer
        return _Arguments(obj, unsaid, None, recipient, unsaid_target=unsaid is not None)
    found = preposition_at(words, split, TARGET_PREPOSITIONS) if split < len(words) - 1 else None
    if found is None:  # a bare destination: "there", "here", "inside"
        key, object_words, target_words = (), words[:split], words[split:]
    else:
        key, length = found
        object_words, target_words = words[:split], words[split + length :]
    obj = _ground(object_words, sense, context) if object_words else None
    relation = TARGET_PREPOSITIONS.get(key)
    scene = context.grounding.scene
    target = ground_noun_phrase(target_words, _with_mentions(context), destination_types(scene)) if target_words else None
    if target is not None and not target.names and target.error is None:
        target = None
    if target is not None and target.ok and relation in _PLACED_BY:
        target, relation = _place_by(target, relation, context), None
    if target is not None and target.ok and relation == "in":
        target = _place_inside(target, context)
    if obj is not None and obj.ok and target is not None and target.ok:
        obj = _what_it_takes(obj, target, context)
        target = _place_that_takes(obj, target, context)
    if target is not None and (target.error is not None or target.relaxed) and sense.kind in _CARRYING_KINDS:
        chained = _chained_destination(target_words, context)
        if chained is not None:
            return _Arguments(obj, chained[0], relation, recipient, onward=chained[1])
    misplaced = obj is not None and (obj.error is not None or obj.relaxed)
    if misplaced and target is not None and target.ok and sense.kind in _CARRYING_KINDS:
        # only before "to": "put the box on a plate on the table" is the plate's own destination
        carried = _carried_in(object_words, sense, context) if key in _CARRYING_PREPOSITIONS else None
        if carried is not None:  # "move a knife in a mug to the sink" with no knife in a mug
            return _Arguments(carried[0], target, relation, recipient, contents=carried[1], contents_relation=carried[2])
        if obj.error is not None:
            obj = _from_anywhere(object_words, sense, context) or obj
    return _Arguments(obj, target, relation, recipient)


def _carries_on(words: list[Word]) -> bool:
    """Whether the words hold a carrying preposition of their own ("to the chair"), not one of "next to"."""
    return any(preposition_at(words, k, _CARRYING_PREPOSITIONS) and words[k - 1].lower not in ("next", "close")
               for k in range(1, len(words)))


def _carried_in(words: list[Word], sense: VerbSense, context: ClauseContext) -> tuple[Grounding, Grounding, str] | None:
    """A thing said to be in a vessel that carries things along ("a knife in a mug"), where it is not:
    the vessel, the thing to go in it, and how."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        found = preposition_at(words, k, TARGET_PREPOSITIONS)
        if found is None or TARGET_PREPOSITIONS[found[0]] not in ("in", "on"):
            continue
        vessel = _ground(words[k + found[1] :], sense, context)
        if not _carries_along(vessel, scene):
            return None
        item = _ground(words[:k], sense, context)
        if not item.ok or any(takes_objects(n, scene) for n in item.names):
            return None
        return vessel, item, TARGET_PREPOSITIONS[found[0]]
    return None


def _from_anywhere(words: list[Word], sense: VerbSense, context: ClauseContext) -> Grounding | None:
    """ "move the book from the night stand to the bed" with the book elsewhere: where it goes is what is
    asked, so where it was said to come from, fitting nothing, is left out."""
    start = next((k for k in range(1, len(words)) if words[k].lower in _SOURCE_WORDS), None)
    if start is None or _carries_on(words[start + 1 :]):
        return None  # "from the stand to the chair at the table": a destination of its own follows
    found = _ground(words[:start], sense, context)
    if not found.ok:
        return None
    said = " ".join(w.text for w in words[start:])
    return replace(found, reason=f"{found.reason}; '{said}' fits none: left out", relaxed=True)


def _chained_destination(words: list[Word], context: ClauseContext) -> tuple[Grounding, Grounding] | None:
    """ "the plate on the table" where no plate is on the table: a vessel, and where it goes in turn."""
    scene = context.grounding.scene
    for k in range(1, len(words) - 1):
        found = preposition_at(words, k, TARGET_PREPOSITIONS)
        if found is None or TARGET_PREPOSITIONS[found[0]] not in ("on", "in"):
            continue
        vessel = ground_noun_phrase(words[:k], _with_mentions(context), destination_types(scene))
        if not vessel.ok or not all(takes_objects(n, scene) and is_graspable(n, scene) for n in vessel.names):
            continue
        place = ground_noun_phrase(words[k + found[1] :], _with_mentions(context), destination_types(scene))
        if place.ok and all(takes_objects(n, scene) and n not in vessel.names for n in place.names):
            return vessel, place
    return None


def _place_by(landmark: Grounding, relation: str, context: ClauseContext) -> Grounding:
    """ "put the apple next to the bowl": on or in what holds the bowl; next to (or under) furniture, the
    place its scene says things beside (or under) it go ("by the sink": the counter; "under the coffee
    maker": the coffee maker), if it says one. Nothing goes under a graspable thing."""
    scene, state = context.grounding.scene, context.grounding.state
    found = tuple(dict.fromkeys(h for name in landmark.names for h in holders(name, scene, state) if relation == "beside"))
    if not all(is_graspable(n, scene) for n in landmark.names):
        found = _places_said(landmark.names, relation, scene)
    word = _PLACED_BY[relation]
    if not found:
        said = landmark.phrase
        return Grounding(said, error=InvalidGoal(f"cogplan can put things where other things are, not {word} {said}"))
    why = f"{word} {', '.join(landmark.names)}: " + ("where it is" if relation == "beside" else "where its scene puts things")
    return Grounding(landmark.phrase, found, reason=f"{why}, {', '.join(found)}", noun=scene.object(found[0]).noun)


def _place_inside(target: Grounding, context: ClauseContext) -> Grounding:
    """ "put the pen in the desk": in the place its scene says things put in it go (a drawer of it),
    when it says one; anything else is itself."""
    scene = context.grounding.scene
    found = _places_said(target.names, "inside", scene)
    if not found:
        return target
    why = f"in {', '.join(target.names)}: where its scene puts things, {', '.join(found)}"
    return Grounding(target.phrase, found, reason=why, noun=scene.object(found[0]).noun)


def _places_said(names: Sequence[str], key: str, scene: Scene) -> tuple[str, ...]:
    """Where the scene says things put `key` ("beside", "under", "inside") each of `names` go; none
    unless it says so for every one."""
    found = tuple(dict.fromkeys(str(scene.object(n).properties.get(key, "")) for n in names))
    return found if all(n in scene.objects for n in found) else ()


def _what_it_takes(obj: Grounding, target: Grounding, context: ClauseContext) -> Grounding:
    """ "put the cup in the coffee machine": a place its scene says takes only some things (mugs)
    reads a word that names them ("cup") as them, when what the word named first is none of them."""
    scene = context.grounding.scene
    mentioned = {n for mention in (*context.mentions, *context.clause_mentions) for n in mention.names}
    if obj.reason.startswith("pronoun") or set(obj.names) & mentioned:
        return obj  # "chill the cup, put it in the coffee machine": the cup it was
    tables = [scene.object(n).properties for n in target.names]
    if not all("takes" in t for t in tables) or not all(obj.noun in t.get("takes_words", ()) for t in tables):
        return obj
    taken = tuple(dict.fromkeys(n for t in tables for n in t["takes"] if n in scene.objects))
    if not taken or set(obj.names) & set(taken):
        return obj
    # "put the towel in the sink", where the sink takes the hand towel but not the bath towel: those it takes of the noun
    taken = tuple(n for n in taken if scene.object(n).noun == obj.noun) or taken
    why = f"{obj.reason}; {', '.join(target.names)} takes only {', '.join(taken)}"
    return replace(obj, names=taken, reason=why)


def _place_that_takes(obj: Grounding, target: Grounding, context: ClauseContext) -> Grounding:
    """ "put the fork in the cabinet" where cabinets take no cutlery: where its scene says what it does
    not take goes instead (``otherwise``: a drawer), the first kind of place there that takes it."""
    scene = context.grounding.scene
    tables = [scene.object(n).properties for n in target.names]
    if not tables or not all("otherwise" in t for t in tables):
        return target
    if any(set(obj.names) <= set(t.get("takes", ())) for t in tables):
        return target
    for group in tables[0]["otherwise"]:
        places = tuple(p for p in group if p in scene.objects and set(obj.names) <= set(scene.object(p).properties.get("takes", ())))
        if places:
            why = f"{target.reason}; {', '.join(target.names)} take no {obj.noun}: {', '.join(places)}"
            return Grounding(target.phrase, places, reason=why, noun=scene.object(places[0]).noun, indefinite=len(places) > 1)
    return target


def _ground(words: list[Word], sense: VerbSense, context: ClauseContext) -> Grounding:
    role_types = object_types(sense, context.grounding.scene)
    found = ground_noun_phrase(words, _with_mentions(context, context.elided_noun), role_types)
    meant = context.meant.get(found.noun or "") if found.ok and not found.reason.startswith("pronoun") else None
    if meant and not set(found.names) & set(meant):
        return replace(found, names=meant, reason=f"{found.reason}; where it goes takes only {', '.join(meant)}")
    return found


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
            args = _read_group(list(group), clause.sense, context)
            for grounding, role in ((args.obj, "object"), (args.target, "target")):
                if grounding is not None and grounding.ok and not grounding.ambiguous and not grounding.reason.startswith("pronoun"):
                    if grounding.landmarks:
                        found.append((group[0].i, Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark")))
                    found.append((group[0].i, Mention(grounding.names, grounding.plural, role, grounding.indefinite)))
    return tuple(found)


def _score(args: _Arguments, position: int, context: ClauseContext, sense: VerbSense) -> tuple:
    """How good a split is: no errors, a destination found, then one that can take the object ("the
    table in the living room" over "the living room", "the counter next to the bowl" over "the
    bowl"), one of a type the verb's own intent takes ("throw away the tube on the toilet": not the
    toilet), a settled object and destination, lateness."""
    no_errors = all(g is None or g.error is None for g in (args.obj, args.target))
    target_fits = args.target is not None and args.target.ok
    scene = context.grounding.scene
    holds_things = target_fits and all(takes_objects(n, scene) for n in args.target.names)
    object_settled = args.obj is not None and args.obj.ok and not args.obj.ambiguous
    target_settled = args.target is not None and args.target.ok and not args.target.ambiguous
    # where the object was said to be is kept before where its destination was ("two CDs inside of the
    # safe on the ground": the safe, wherever it stands)
    exact = tuple(g is None or not g.relaxed for g in (args.obj, args.target))
    own_types = scene_intent(sense, context).target_types
    verb_fits = not (target_fits and own_types) or all(scene.is_a(n, *own_types) for n in args.target.names)
    return (no_errors, exact, target_fits, holds_things, verb_fits, object_settled, target_settled, position)


def _share_arguments(arguments: list[_Arguments], sense: VerbSense, clause: Clause, context: ClauseContext) -> list[_Arguments]:
    """Coordinated groups share what they leave out: "the red cup and the blue cup in the sink".

    A group that is only a destination, after one whose destination is a vessel, is where the
    vessel goes ("put a pen in a mug, on the desk"); after one with none, it is that one's
    ("put a plate with a pen on it, on the desk")."""
    arguments = list(arguments)
    scene = context.grounding.scene
    for k in range(len(arguments) - 1, 0, -1):
        args, before = arguments[k], arguments[k - 1]
        if args.obj is not None or args.target is None or sense.kind not in _CARRYING_KINDS:
            continue
        if before.target is None:
            arguments[k - 1] = replace(before, target=args.target, relation=args.relation)
            del arguments[k]
        elif before.target.ok and before.onward is None and all(
                is_graspable(n, scene) and takes_objects(n, scene) for n in before.target.names):
            arguments[k - 1] = replace(before, onward=args.target)
            del arguments[k]
    shared = list(arguments)
    carries = sense.kind in _CARRYING_KINDS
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
        elif obj is None and args.target is not None and (sense.kind in ("put", "act") or _returns_to(sense, args.target, scene)):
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


def _carried_together(arguments: list[_Arguments], sense: VerbSense, context: ClauseContext) -> list[_Arguments]:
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
    chosen = _one_vessel(vessel.obj.names, [n for o in others for n in o.names], context)
    one = replace(vessel.obj, names=(chosen,), indefinite=False)
    return [replace(vessel, obj=one), *(replace(a, target=one, relation=None) for a in arguments if a is not vessel)]


def _more_contents(arguments: list[_Arguments], sense: VerbSense, context: ClauseContext) -> list[_Arguments]:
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


def _two_of_a_kind(arguments: list[_Arguments]) -> list[_Arguments]:
    """ "a cardboard roll and a toilet paper roll" to one place, any of the same things each: any two of them."""
    merged: list[_Arguments] = []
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


def _carries_along(grounding: Grounding | None, scene: Scene) -> bool:
    return grounding is not None and grounding.ok and all(_carries_things_along(n, scene) for n in grounding.names)


def _carries_things_along(name: str, scene: Scene) -> bool:
    """A graspable vessel whose scene says things named with it travel in it."""
    return is_graspable(name, scene) and takes_objects(name, scene) and bool(scene.object(name).properties.get("carries_along"))


def _returns_to(sense: VerbSense, target: Grounding, scene: Scene) -> bool:
    """ "return to the table" after naming an object: the object goes back there (to a room, the robot does)."""
    return (sense.words[0] in RETURNING_VERBS and target.ok and target.names[0] != scene.domain.role("operator")
            and all(takes_objects(n, scene) for n in target.names))


def _holds_last_object(context: ClauseContext) -> bool:
    """Whether the last destination is a graspable vessel: what was put in it goes where it goes."""
    scene, target = context.grounding.scene, context.last_target
    return target is not None and target.ok and context.last_object is not None and all(
        is_graspable(n, scene) and takes_objects(n, scene) for n in target.names)


def _intents_for(sense: VerbSense, args: _Arguments, context: ClauseContext, records: list[PhraseRecord]) -> list[Intent]:
    scene = context.grounding.scene
    kind = sense.kind
    known = sense.intent if kind in ("take", "give", "find", "act") else None
    objects = _resolve(args.obj, "object", context, records, known) if args.obj is not None else ()
    if objects:
        names = tuple(n for group in objects for n in group)
        context.last_object = Grounding(
            args.obj.phrase, names, len(objects) > 1, args.obj.reason, args.obj.noun, indefinite=len(names) > len(objects)
        )
    if args.target is None and kind == "put" and args.obj is not None:
        args = replace(args, target=_unsaid_destination(sense, context))
    targets = _resolve(args.target, "target", context, records) if args.target is not None else ()
    target = targets[0][0] if targets else None
    anywhere = targets[0] if len(targets) == 1 and len(targets[0]) > 1 else ()  # "in a cup"
    if args.target is not None and target is not None:
        # the one settled on: "put the phone in the bowl and place on the desk" moves that bowl
        settled = len(targets) == 1 and len(targets[0]) == 1
        context.last_target = replace(args.target, names=targets[0]) if settled else args.target
    context.last_recipient = args.recipient
    go, take, put, give = (role_intent_name(scene, role) for role in ("go", "take", "put", "give"))
    if (args.recipient or target == scene.domain.role("operator")) and give not in scene.domain.intents:
        raise InvalidGoal(f"the {scene.domain.name} domain has no one to hand things to; it can {context.grounding.command.capabilities}")
    if kind in PLACE_KINDS:
        return [Intent(go, None, target, any_target=anywhere)]
    # "put a chilled apple in the sink": the states its words ask for, not when it is only sought
    states = args.obj.states if args.obj is not None and kind != "find" else ()
    if kind in ("find", "act"):
        relation = args.relation if target is not None else None
        held = []  # "with a book in hand": the book is held as well, in the same stage
        if args.contents is not None and kind == "act":
            take = role_intent_name(scene, "take")
            held = [_intent(take, group) for group in _resolve(args.contents, "object", context, records)]
        acts = [_intent(sense.intent, group, target, relation, states=states) for group in objects] or [Intent(sense.intent, None)]
        return acts + held + _put_afterwards(args, objects, put, context, records)
    if not objects:
        if target is not None and kind in ("take", "carry"):  # "move to the kitchen", "get to the sofa"
            return [Intent(go, None, target, any_target=anywhere)]
        return [Intent(give if args.recipient else _default_intent(sense, scene), None, target, args.relation)]
    intents: list[Intent] = []
    count = args.obj.count if args.obj is not None else 0
    if count > 1 and len(objects) > count and all(len(g) == 1 for g in objects) and target is not None and kind != "give":
        # "put two apples in the sink": any two of them, as one intent
        names = tuple(g[0] for g in objects)
        if takes_objects(target, scene) and target not in names:
            put_relation = _relation(put, target, args.relation, scene)
            return [Intent(put, names[0], target, put_relation, names, anywhere, states, count)]
    carried = _them_in_their_vessel(args, objects, target, context) if kind in ("put", "carry") else None
    if carried is not None:  # "grab the pan and the spatula, put them in the sink": the spatula in the pan
        vessel, rest = carried
        intents.append(_intent(put, (vessel,), target, _relation(put, target, args.relation, scene), anywhere))
        return intents + [_intent(put, group, vessel, _relation(put, vessel, None, scene)) for group in rest]
    for group in objects:
        if args.contents is not None:
            group, held = _contents_intents(args, group, put, context, records)
            intents.extend(held)
            if len(objects) == 1 and context.last_object is not None:  # the vessel settled on is the one named
                context.last_object = replace(context.last_object, names=group, indefinite=False)
        if target is None:
            verb = give if args.recipient else _default_intent(sense, scene)
            intents.append(_intent(verb, group, None, args.relation if verb == put else None, states=states))
        elif target == scene.domain.role("operator"):
            intents.append(_intent(give, group, states=states))
        elif not takes_objects(target, scene) and kind != "put":
            intents.extend([_intent(take, group, states=states), Intent(go, None, target, any_target=anywhere)])  # "to the kitchen"
        elif target in group:
            raise InvalidGoal(f"the {scene.object(target).noun} cannot be put in or on itself")
        else:
            intents.append(_intent(put, group, target, _relation(put, target, args.relation, scene), anywhere, states))
            if args.onward is not None:  # "in the mug on the desk": the mug goes on the desk too
                for place in _resolve(args.onward, "target", context, records):
                    vessels = anywhere or (target,)
                    intents.append(Intent(put, vessels[0], place[0], _relation(put, place[0], None, scene),
                                          vessels if len(vessels) > 1 else (), place if len(place) > 1 else ()))
    return intents


def _put_afterwards(
    args: _Arguments, objects: tuple[tuple[str, ...], ...], put: str, context: ClauseContext, records: list[PhraseRecord]
) -> list[Intent]:
    """The act's objects put where the words said they are, when they are not there yet."""
    if args.afterwards is None:
        return []
    scene = context.grounding.scene
    places = _resolve(args.afterwards, "target", context, records)
    if not places:
        return []
    place = places[0]
    return [_intent(put, group, place[0], _relation(put, place[0], None, scene), place if len(place) > 1 else ())
            for group in objects if place[0] not in group]


def scene_intent(sense: VerbSense, context: ClauseContext):
    return context.grounding.scene.domain.intents[sense.intent]


def _them_in_their_vessel(
    args: _Arguments, objects: tuple[tuple[str, ...], ...], target: str | None, context: ClauseContext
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


def _unsaid_destination(sense: VerbSense, context: ClauseContext) -> Grounding | None:
    """ "throw away the can": where the verb's declared destination noun names, any one will do."""
    phrase = scene_intent(sense, context).destination
    if not phrase:
        return None
    vocabulary, scene = context.grounding.command.vocabulary, context.grounding.scene
    noun = vocabulary.noun_for(phrase)
    names = vocabulary.name_phrases.get(phrase) or (vocabulary.nouns.get(noun, ()) if noun else ())
    verb = " ".join(sense.words)
    if not names:
        return Grounding(phrase, error=UnknownObject(
            f"'{verb}' puts things in the {phrase}, and scene {scene.name!r} has none; say where", []))
    why = f"'{verb}' puts it in the {phrase}" + ("; any one will do" if len(names) > 1 else "")
    return Grounding(phrase, names, reason=why, noun=noun or scene.object(names[0]).noun, indefinite=len(names) > 1)


def _one_vessel(vessels: Sequence[str], contents: Sequence[str], context: ClauseContext) -> str:
    """Of vessels any one of which will do, one that holds some of `contents` already, else the first."""
    scene, state = context.grounding.scene, context.grounding.state
    holding = [v for v in vessels if any(state.matching(p, c, v) for p in scene.domain.position for c in contents)]
    return (holding or list(vessels))[0]


def _contents_intents(
    args: _Arguments, group: tuple[str, ...], put: str, context: ClauseContext, records: list[PhraseRecord]
) -> tuple[tuple[str, ...], list[Intent]]:
    """ "a mug with a fork in it": one mug (one that holds a fork already, else the first) and the fork in it."""
    scene = context.grounding.scene
    assert args.contents is not None
    contents = _resolve(args.contents, "object", context, records)
    if len(group) > 1:
        group = (_one_vessel(group, [c for g in contents for c in g], context),)
    vessel = group[0]
    intents = [
        _intent(put, held, vessel, _relation(put, vessel, args.contents_relation, scene), states=args.contents.states)
        for held in contents if vessel not in held
    ]
    return group, intents


def _intent(
    verb: str, group: tuple[str, ...], target: str | None = None, relation: str | None = None,
    anywhere: tuple[str, ...] = (), states: tuple[str, ...] = (),
) -> Intent:
    """One intent on the object `group` names, or on any one of them when it holds several."""
    return Intent(verb, group[0], target, relation, group if len(group) > 1 else (), anywhere, states)


def _default_intent(sense: VerbSense, scene: Scene) -> str:
    """What a verb means with nothing said about where: "take the apple" is the take role."""
    if sense.kind == "carry":
        return role_intent_name(scene, "take")
    return sense.intent


def _relation(put: str, target: str, said: str | None, scene: Scene) -> str | None:
    """The position the put intent's goal gives for `target` ("on" for a surface) when its predicate is
    a preposition, else the relation the words said."""
    spec = scene.domain.intents.get(put)
    for template in spec.goals if spec is not None else ():
        if all(scene.is_a(target, kind) for role, kind in template.when.items() if role == "target"):
            for atom in template.atoms:
                predicate = template_predicate(atom)
                if predicate in scene.domain.position and (predicate,) in TARGET_PREPOSITIONS:
                    return predicate
    return said


def _resolve(
    grounding: Grounding, role: str, context: ClauseContext, records: list[PhraseRecord], intent: str | None = None
) -> tuple[tuple[str, ...], ...]:
    """Settle a phrase (settling.py), record why, and remember what it named for later pronouns."""
    groups, why = settle_grounding(grounding, context.grounding, context.choose, intent)
    settled = tuple(n for group in groups for n in group)
    records.append(PhraseRecord(grounding.phrase, role, settled, why))
    if grounding.landmarks:  # "the ball from the sofa ... put it there": the sofa is a place mentioned
        context.mentions.append(Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark"))
    any_one = len(groups) == 1 and len(settled) > 1
    context.mentions.append(Mention(settled, (grounding.plural or len(settled) > 1) and not any_one, role, any_one))
    return groups
