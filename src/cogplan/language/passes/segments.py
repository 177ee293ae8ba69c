"""Splitting a command's words into segments, each a verb (if one starts it) and the words after it.

A segment starts where a known verb phrase stands at the start (after a join or sequence word),
whatever tag the model gave it: the small model reads "Clean the counter" as an adjective. A
sequence word opening a preposition ("next to the bowl") is no marker; "and" right after a verb before
a noun is a slip for "an" ("slice and apple"); a comma between a determiner's adjectives joins them
("the small, black shelf"). "to" (or "to be") and a verb after more objects opens a purpose segment. A
two-word verb whose particle ends the segment ("turn the lamp on", "switch it off") is that verb, also
where its first word is a verb of the same kind alone ("throw the can away"); a segment opening with a
preposition ("left of the mug") starts with no verb. An opening "with" phrase is read after its verb's
words ("with a clock in hand, turn on the lamp"); a passive clause after "after" acts on its pronoun
("put it in the fridge after it is cut and washed").
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cogplan.language.records.annotated import AnnotatedCommand, Word, preposition_at
from cogplan.language.words.function_words import (
    ANY_ITEM_NOUNS,
    COLOURS,
    DETERMINERS,
    INSTRUMENT_PREPOSITIONS,
    JOIN_WORDS,
    PARTICLES,
    PASSIVE_AUXILIARIES,
    RELATION_PREPOSITIONS,
    SENTENCE_ENDS,
    SEQUENCE_PHRASES,
    SEQUENCE_WORDS,
    SUBORDINATE_SUBJECT,
    TARGET_PREPOSITIONS,
)
from cogplan.language.words.senses import VerbSense

# How strongly a marker separates clauses; the strongest marker between two segments wins.
MAX_PASSIVE_SUBJECT = 5  # words of a phrase that can be a passive clause's subject: "once the small red apple is chilled"
_MARKER_STRENGTH = {"and": 0, "while": 1, "then": 1, "first": 2, "after": 2, "before": 2}
# Words that may follow a particle set after its verb's object: "turn the lamp on in the corner".
_AFTER_PARTICLE = frozenset({"that", "which", "in", "with", "while", "using", "by", "near", "for", "and", "then",
                             "behind", "beside", "next", "under", "above", "at"})
OBJECT_STARTS = DETERMINERS | {"it", "them", "both", "all", "every", "each", "me"}


@dataclass
class Segment:
    """A run of words with the verb that opens it, if any; built word by word while splitting, then read into clauses."""

    marker: str
    sense: VerbSense | None = None
    verb_words: list[Word] = field(default_factory=list)
    args: list[Word] = field(default_factory=list)
    # Two-word verbs whose first word alone is no verb, settled by a particle ending the segment: "turn it on".
    split: tuple[tuple[str, VerbSense], ...] = ()
    alone: bool = False  # the first verb word is a verb without its particle too: "throw" (the can away)
    purpose: bool = False  # opened by "to" after the words of another verb: "pick up the cup to put it away"
    # The subject and marker of a passive subordinate clause it falls in: "after it is cut and washed",
    # "once the apple is chilled".
    subject: tuple[tuple[Word, ...], str] | None = None

    @property
    def empty(self) -> bool:
        return self.sense is None and not self.args


def unit_words(command: AnnotatedCommand) -> list[Word]:
    """The words without fillers, but for a filler opening a sequence phrase: "as well" of "as well as" joins."""
    words = command.words
    kept = set()
    for k in range(len(words)):
        for phrase in SEQUENCE_PHRASES:
            if tuple(w.lower for w in words[k : k + len(phrase)]) == phrase:
                kept.update(w.i for w in words[k : k + len(phrase)])
    return [w for w in words if w.i not in command.fillers or w.i in kept]


def leading_with_moved(units: list[Word], command: AnnotatedCommand) -> list[Word]:
    """ "With a clock in hand, turn the lamp on": the opening "with" phrase said after its verb's words, where
    the act reads what it is done with ("turn the lamp on with a clock in hand")."""
    if not units or units[0].lower not in INSTRUMENT_PREPOSITIONS:
        return units
    verb = next((k for k in range(2, len(units)) if _verb_follows(units, k, command)
                 and (units[k].pos == "VERB" or units[k - 1].lower == ",")), None)  # not "hand" of "in hand"
    if verb is None:
        return units
    phrase = units[1 if units[0].lower == "using" else 0 : verb]
    phrase = phrase[:-1] if phrase and phrase[-1].lower == "," else phrase
    end = next((k for k in range(verb + 1, len(units)) if units[k].lower in SENTENCE_ENDS or units[k].lower in JOIN_WORDS), len(units))
    return [*units[verb:end], *phrase, *units[end:]]


def _verb_at(units: list[Word], k: int, command: AnnotatedCommand) -> tuple[VerbSense, int] | None:
    """The longest verb sense whose words are exactly units[k:k+n]."""
    if k >= len(units):
        return None
    for end, sense in command.verb_senses.get(units[k].i, ()):
        length = end - units[k].i
        if k + length <= len(units) and all(units[k + j].i == units[k].i + j for j in range(length)):
            return sense, length
    return None


def _is_state_modifier(units: list[Word], k: int, segments: list, command: AnnotatedCommand) -> bool:
    """ "put the knife and cooked potato in the fridge": after a join, a state word inflected from a verb
    and followed by a noun describes the next object; it is no new verb. Nor is one followed by "of" or
    by another state word: "put the knife and slice of bread in the pan", "the knife and cool slice of tomato"."""
    word = units[k]
    following = units[k + 1].lower if k + 1 < len(units) else ""
    if not (segments and word.lower in command.states and following and k > 0 and units[k - 1].lower in ("and", ",")):
        return False
    if _marker_at(units, k + 1) is not None:
        return False  # "after it is cut and washed.": no noun follows
    if following == "of" or following in command.states:
        return True
    return word.lower != word.lemma and following not in DETERMINERS and following not in ("it", "them")


def _verb_follows(units: list[Word], k: int, command: AnnotatedCommand) -> bool:
    """Whether a verb starts at units[k], one a later particle completes too: "to turn it off"."""
    return _verb_at(units, k, command) is not None or (k < len(units) and bool(command.split_senses.get(units[k].i)))


def _marker_at(units: list[Word], k: int) -> tuple[str, int] | None:
    for length in (4, 3, 2):
        phrase = tuple(w.lower for w in units[k : k + length])
        if len(phrase) == length and phrase in SEQUENCE_PHRASES:
            return SEQUENCE_PHRASES[phrase], length
    word = units[k].lower
    if word in SEQUENCE_WORDS:
        return SEQUENCE_WORDS[word], 1
    if word in JOIN_WORDS or word in SENTENCE_ENDS:
        return "and", 1
    return None


def segments(units: list[Word], command: AnnotatedCommand) -> list[Segment]:
    """The segments of `units` in text order, split at join and sequence words and at new verbs."""
    segments: list[Segment] = []
    current: Segment | None = None
    pending: str | None = None
    subject: tuple[tuple[Word, ...], str] | None = None
    k = 0
    while k < len(units):
        word = units[k]
        marker = _marker_at(units, k)
        if marker is not None and _is_slip_for_article(units, k, current, command):
            k += 1  # "grab and knife": "an"
            continue
        if marker is not None and (_joins_states(units, k, command) or _joins_modifiers(units, k, command)):
            k += 1  # "a cooked, sliced piece of bread", "a cut and washed apple": one phrase
            continue
        if marker is not None and not _is_ordinal_adjective(units, k) and not starts_preposition(units, k):
            name, length = marker
            if name == "first" and current is not None and current.sense is not None and current.args and _ends_clause(units, k + length):
                current.marker = "first"  # "pick up the cup first": the clause it ends goes first
                k += length
                continue
            if current is not None and not current.empty:
                segments.append(current)
                current = None
            if pending is None or _MARKER_STRENGTH[name] >= _MARKER_STRENGTH[pending]:
                pending = name
            k += length
            if name in ("after", "before", "while"):
                k = _past_subordinate_subject(units, k)
                size = _passive_subject_size(units, k)
                subject = (tuple(units[k : k + size]), name) if size else None
                k = _past_subordinate_subject(units, k + size + 1) if subject else k
            elif name != "and":
                subject = None
            continue
        if current is None:
            current = Segment(marker=pending or ("start" if not segments else "and"), subject=subject)
            pending = None
        if current.empty and (word.lower == "to" or _is_manner_adverb(word)) and _verb_follows(units, k + 1, command):
            k += 1  # an infinitive stating the task, an adverb before the verb: "To cool the bread.", "Briefly chill it"
            continue
        if current.empty or is_bare_go(current):
            # A verb, or the verb after a bare "go": "go get the ball" gets it where it is.
            # "left of the computer" opens a preposition, not the verb "leave"
            found = _verb_at(units, k, command) if not starts_preposition(units, k) and not _is_state_modifier(units, k, segments, command) else None
            # A verb may be completed by a later particle: "turn the lamp on", "throw the can away".
            split = command.split_senses.get(units[k].i, ()) if found is None or found[1] == 1 else ()
            if found is not None:  # one with a sense alone only to a sense read alike: not "get the ball over"
                split = tuple((particle, other) for particle, other in split if other.kind == found[0].kind)
            if found or split:
                sense, length = found or (split[0][1], 1)
                current.sense, current.verb_words, current.split = sense, units[k : k + length], split
                current.alone = found is not None
                k += length
                continue
        elif current.sense is None and _purpose_at(units, k, command) and (segments or names_instrument(current, command)):
            # "gather the glass & the fork to place them in the sink": more objects, then what they are for;
            # "use the knife to slice the apple": the instrument, then the act
            segments.append(current)
            current = Segment(marker="then", purpose=True)
            k += _purpose_at(units, k, command)
            continue
        elif current.sense is not None and current.args:
            # A new verb without a join word: "go to the kitchen to get the apple", "pick it up put it ...".
            purpose = _purpose_at(units, k, command)
            bare = _verb_at(units, k, command)
            object_pronoun = k + 1 < len(units) and units[k + 1].lower in ("it", "them")  # "... to the fridge chill it"
            if bare and bare[1] == 1 and not (word.pos == "VERB" and word.tag in ("VB", "VBP", "VBD")) and not object_pronoun:
                bare = None  # a one-word verb only where tagged one or followed by its object pronoun; "turn on" whatever the tag
            after = k + (bare[1] if bare else 1)  # "pick up the laptop turn on the lamp": after "turn on"
            next_word = units[after].lower if after < len(units) else ""
            if purpose or (bare and next_word in OBJECT_STARTS and units[k - 1].lower not in DETERMINERS):
                segments.append(current)
                current = Segment(marker="then", purpose=purpose)
                k += purpose
                continue
        current.args.append(word)
        k += 1
    if current is not None and not current.empty:
        segments.append(current)
    for segment in segments:
        _settle_split_verb(segment)
        _give_passive_subject(segment)
    return segments


def _past_subordinate_subject(units: list[Word], k: int) -> int:
    while k < len(units) and units[k].lower in SUBORDINATE_SUBJECT:
        k += 1
    return k


def _passive_subject_size(units: list[Word], k: int) -> int:
    """How many words at units[k] are the subject of a passive clause: "after it is cut", "once they have
    been rinsed" (a pronoun), "once the apple is chilled" (a phrase a determiner opens); 0 for none."""
    if k + 1 < len(units) and units[k].lower in ("it", "they") and units[k + 1].lower in PASSIVE_AUXILIARIES:
        return 1
    if k >= len(units) or units[k].lower not in DETERMINERS:
        return 0
    for size in range(2, MAX_PASSIVE_SUBJECT + 1):
        end = k + size
        if end >= len(units) or units[end - 1].pos in ("VERB", "AUX", "PUNCT"):
            return 0
        if units[end].lower in PASSIVE_AUXILIARIES and _participle_follows(units, end + 1):
            return size
    return 0


def _participle_follows(units: list[Word], k: int) -> bool:
    """ "chilled", "been rinsed": a past participle, after "been" if need be."""
    k += k < len(units) and units[k].lower == "been"
    return k < len(units) and units[k].tag in ("VBN", "VBD")


def _give_passive_subject(segment: Segment) -> None:
    """ "put the lettuce in the fridge after it is cut and washed": each participle acts on the pronoun, first."""
    if segment.subject is None or segment.sense is None or segment.verb_words[0].tag not in ("VBN", "VBD"):
        return
    if not segment.args or segment.args[0].lower in PARTICLES or preposition_at(segment.args, 0, TARGET_PREPOSITIONS):
        words, marker = segment.subject
        segment.args, segment.marker = [*words, *segment.args], marker


def _purpose_at(units: list[Word], k: int, command: AnnotatedCommand) -> int:
    """How many words ("to", "to be") open a purpose verb at units[k]: "to place it", "to be placed" (a verb
    of putting: "chill the tomato to be sliced" says what it is for); none where "to" opens a place ("to trash
    can": a longer name starts at the verb)."""
    if units[k].lower != "to":
        return 0
    if 0 < k < len(units) - 1 and units[k - 1].lower in ANY_ITEM_NOUNS and units[k + 1].lemma in command.vocabulary.purposes:
        return 0  # "something to read": what the thing is for (a category), no act of the robot's
    if k + 2 < len(units) and units[k + 1].lower == "be" and units[k + 2].tag == "VBN":
        found = _verb_at(units, k + 2, command)
        return 2 if found is not None and found[0].kind in ("put", "carry") else 0
    return 1 if _verb_follows(units, k + 1, command) and not _opens_name(units, k + 1, command) else 0


def names_instrument(segment: Segment, command: AnnotatedCommand) -> bool:
    """ "use the knife ...": a verb-less segment naming what a later act is done with."""
    return bool(segment.args) and segment.args[0].lower in command.instrument_verbs


def _opens_name(units: list[Word], k: int, command: AnnotatedCommand) -> bool:
    """Whether a name of more than one word starts at units[k]: "trash can", not the verb "trash"."""
    return k < len(units) and any(start == units[k].i and end - start > 1 for start, end in command.name_spans)


def _settle_split_verb(segment: Segment) -> None:
    """ "turn the lamp on": a particle ending the segment completes its first verb word."""
    if not segment.split:
        return
    args = segment.args
    end = len(args) - 2 if [w.lower for w in args[-2:]] == ["for", "me"] else len(args)  # "turn it on for me"
    last = args[end - 1] if end > 1 else None
    for particle, sense in segment.split:
        if last is not None and last.lower == particle:
            segment.sense, segment.verb_words, segment.args = sense, [*segment.verb_words, last], args[: end - 1] + args[end:]
            return
    for j in range(1, end - 1):  # "turn the lamp on in the corner", "turn the light on that is on the desk"
        for particle, sense in segment.split:
            if args[j].lower == particle and args[j + 1].lower in _AFTER_PARTICLE:
                segment.sense, segment.verb_words, segment.args = sense, [*segment.verb_words, args[j]], args[:j] + args[j + 1 :]
                return
    if segment.alone:
        return  # "throw the can in the bin": the verb alone
    # no particle: "turn" alone is no verb cogplan knows
    segment.sense, segment.args, segment.verb_words = None, [*segment.verb_words, *segment.args], []


def _joins_states(units: list[Word], k: int, command: AnnotatedCommand) -> bool:
    """A comma or "and" between two of the domain's state words joins modifiers of one noun."""
    states = command.states
    return (0 < k < len(units) - 2 and units[k].lower in (",", "and") and units[k - 1].lower in states
            and units[k + 1].lower in states and _marker_at(units, k + 2) is None)  # not "after it is cut and washed."


def _is_slip_for_article(units: list[Word], k: int, current: Segment | None, command: AnnotatedCommand) -> bool:
    """ "slice and apple", "put and plate with a knife on the counter": "and" right after a verb, before a
    noun that starts no verb, is a slip for "an"."""
    return (current is not None and current.sense is not None and not current.args and units[k].lower == "and"
            and k + 1 < len(units) and not _verb_follows(units, k + 1, command)
            and names_something([units[k + 1]], command))


def _joins_modifiers(units: list[Word], k: int, command: AnnotatedCommand) -> bool:
    """ "the small, black shelf", "a chilled, head of lettuce": a comma after a determiner's adjective, before
    more of the noun phrase, joins modifiers of one noun."""
    if not 1 < k < len(units) - 1 or units[k].lower != ",":
        return False
    before, after = units[k - 1], units[k + 1]
    modifier = before.pos == "ADJ" or before.lower in COLOURS or before.lower in command.states
    in_phrase = units[k - 2].lower in DETERMINERS or units[k - 2].lower == ","
    return modifier and in_phrase and after.pos in ("ADJ", "NOUN", "PROPN") and _verb_at(units, k + 1, command) is None


def _is_manner_adverb(word: Word) -> bool:
    return word.pos == "ADV" and word.lower.endswith("ly") and word.lower not in SEQUENCE_WORDS


def _is_ordinal_adjective(units: list[Word], k: int) -> bool:
    """ "the first cup", "the next one": a sequence word after a determiner names, not orders."""
    return k > 0 and units[k].lower in SEQUENCE_WORDS and units[k - 1].lower in DETERMINERS


def starts_preposition(units: list[Word], k: int) -> bool:
    """ "next to the bowl": a sequence word opening a longer preposition says where, not when."""
    return any(
        len(key) > 1 and tuple(w.lower for w in units[k : k + len(key)]) == key for key in RELATION_PREPOSITIONS
    )


def _ends_clause(units: list[Word], k: int) -> bool:
    return k >= len(units) or _marker_at(units, k) is not None


def is_bare_go(segment: Segment) -> bool:
    """Whether the segment is a "go" with no words of its own: "go get the ball"."""
    return segment.sense is not None and segment.sense.kind == "go" and not segment.args


def names_something(words: list[Word], command: AnnotatedCommand) -> bool:
    """Whether the words name a noun of the scene or a name of one of its objects."""
    vocabulary = command.vocabulary
    return any(vocabulary.noun_for(w.lower) or vocabulary.noun_for(w.lemma) for w in words) or any(
        start in {w.i for w in words} for start, _ in command.name_spans
    )


def segments_of(command: AnnotatedCommand) -> list[Segment]:
    """The command's segments in text order, fillers left out."""
    return segments(leading_with_moved(unit_words(command), command), command)
