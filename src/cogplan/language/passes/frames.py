"""The frame pass: the ways one group of a clause's words can be read, each a `Candidate` for the passes after it.

How the words are read depends on the verb's kind (senses.py). Where a group has several
prepositions ("put the cup on the counter in the sink"), each split into object and destination is a
candidate; the ground, places and vessels passes read every one, and the choice keeps the split whose
destination fits the verb and whose object is found (choice.py). A put verb that names no place goes
to its intent's declared destination ("throw away the can": a bin). "take X" is the ``take`` role,
"take X to the table" ``put``, "take X to me" ``give``, "take X to the kitchen" ``take`` then ``go``,
"move to the kitchen" ``go``; "for me" after most verbs is politeness, after the domain's fetching
verbs a recipient. "into pieces" after an act says what it makes of the object; "a slice of it" is
the pronoun's object, sliced; "where it came from", "in its original spot" and "put it back" say the
place is where the object was; "place to cups in a drawer" is two cups. An act's candidates are the
prepositions that may say where or with what it is done, then its object alone (acts.py).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.acts import act_candidates
from cogplan.language.passes.phrases import pronoun_at, with_mentions
from cogplan.language.passes.readings import ANOTHER, Candidate, DESTINATION, GroupReading, OBJECT, SOUGHT, SPLIT
from cogplan.language.passes.vessels import split_contents
from cogplan.language.records.annotated import Word, preposition_at, says_relation, without_instrument
from cogplan.language.records.discourse import Discourse
from cogplan.language.words.function_words import (
    BARE_DESTINATION_WORDS,
    ANY_ITEM_NOUNS,
    CARRYING_PREPOSITIONS,
    CONTENT_STATE_WORDS,
    DATIVE_KINDS,
    DETERMINERS,
    ORIGIN_CLAUSES,
    ORIGIN_NOUNS,
    ORIGIN_OWNERS,
    OTHER_WORDS,
    QUANTIFIERS,
    RECIPIENT_PREPOSITIONS,
    RECIPIENT_WORDS,
    SOURCE_WORDS,
    TARGET_PREPOSITIONS,
)
from cogplan.language.words.senses import CARRYING_KINDS, PLACE_KINDS, VerbSense, declared_intent
from cogplan.world import Scene
from cogplan.world.queries import is_graspable


def propose_readings(group: GroupReading, context: Discourse) -> GroupReading:
    """The group with its candidate readings, the states its words ask of its object ("a bowl of water"),
    and whether they say it goes back where it was."""
    scene = context.grounding.scene
    words = _without_result(list(group.said), scene)
    words, said_states = _contents_states(words, scene)
    words, part_states = _part_of_pronoun(words, scene)
    words, origin = _without_origin(words)
    says_back = origin or _puts_back(words, group.sense, scene)
    words, recipient, candidates = _candidates(words, group.sense, context)
    return replace(group, words=tuple(words), recipient=recipient, states=(*said_states, *part_states),
                   says_back=says_back, candidates=tuple(candidates))


def _candidates(words: list[Word], sense: VerbSense, context: Discourse) -> tuple[list[Word], bool, list[Candidate]]:
    """The words as read, whether they name a recipient, and the readings to try, by the verb's kind."""
    kind = sense.kind
    scene = context.grounding.scene
    recipient = False
    if words and words[-2:] and [w.lower for w in words[-2:]] == ["for", "me"] and not _names_recipient(sense, scene):
        words = words[:-2]  # "for me" after most verbs is politeness
    if len(words) > 1 and words[0].lower in RECIPIENT_WORDS and kind in DATIVE_KINDS:
        recipient, words = True, words[1:]
    if kind == "act":
        return words, recipient, act_candidates(words, sense, scene)
    if kind in ("take", "carry") and _names_only_a_source(words, context):
        words = [pronoun_at(words[0]), *words]  # "put it in the fridge, remove from fridge": remove it
    words, held, held_relation = split_contents(words) if kind in CARRYING_KINDS | {"take"} else (words, [], None)
    words = without_instrument(_to_for_two(words) if kind in CARRYING_KINDS else words)
    if kind in PLACE_KINDS:
        return words, recipient, [_destination(words)]
    candidates = [] if kind not in CARRYING_KINDS or (another := _from_one_to_another(words)) is None else [another]
    if kind == "find":
        if len(words) > 1 and words[0].lower in ("at", "for"):
            words = words[1:]  # "look at the book"
        sought = next((k for k, w in enumerate(words) if w.lower == "for" and k > 0), None)
        if sought is not None:  # "search the kitchen for the spoon": what is sought follows "for"
            words = words[sought + 1 :]
        return words, recipient, [*candidates, Candidate(SOUGHT, object_words=tuple(words))]
    if words and preposition_at(words, 0, TARGET_PREPOSITIONS):
        return words, recipient, [*candidates, _split(words, 0)]  # no object: "move to the kitchen"
    splits = _splits(words, sense, context)
    return words, recipient, [*candidates, *(_split(words, split, held, held_relation) for split in splits)]


def _splits(words: list[Word], sense: VerbSense, context: Discourse) -> list[int | None]:
    """Where the words may split into object and destination (None: no destination said), in order."""
    kind = sense.kind
    scene = context.grounding.scene
    # A put verb needs a place in the words, unless it declares where things go: "throw away the tube on the toilet"
    splits: list[int | None] = [None] if kind != "put" or declared_intent(sense, scene).destination else []
    if len(words) > 1 and words[-1].lower in BARE_DESTINATION_WORDS and kind != "take":
        splits.append(len(words) - 1)  # "put the ball there"
    inside_preposition = 0  # "to" of "next to" is no preposition of its own
    for k in range(len(words)):
        found = preposition_at(words, k, TARGET_PREPOSITIONS) if k >= inside_preposition else None
        if found is None:
            continue
        key, length = found
        inside_preposition = k + length
        loose = kind == "take" or (kind in ("carry", "give") and sense.words[0] not in scene.domain.verbs("putting"))
        if loose and key not in CARRYING_PREPOSITIONS and key not in RECIPIENT_PREPOSITIONS:
            continue  # "take the mug on the table": "on" says which mug, not where it goes
        if key in RECIPIENT_PREPOSITIONS and not _names_recipient(sense, scene):
            continue
        if k == 0 and kind != "put":
            continue
        if _says_what_for(words, k, context):
            continue  # "something to drink": what the thing is for, not where it goes
        if k > 1 and words[0].lower in ("it", "them") and says_relation(words, 1, "in"):
            continue  # "put it inside the pot onto the sink": a pronoun takes no place after it to say which
        splits.append(k)
    return splits or [None]


def _says_what_for(words: list[Word], k: int, context: Discourse) -> bool:
    """Whether "to" at `k`, after a word for any thing, says what it is for ("something to drink", "a thing to eat")."""
    purposes = context.grounding.command.vocabulary.purposes
    return (0 < k < len(words) - 1 and words[k].lower == "to" and words[k - 1].lower in ANY_ITEM_NOUNS
            and (words[k + 1].lemma in purposes or words[k + 1].lower in purposes))


def _split(words: list[Word], split: int | None, held: Sequence[Word] = (), held_relation: str | None = None) -> Candidate:
    """The reading that splits the words at `split` (a preposition; None: no destination said)."""
    if split is None:
        return Candidate(OBJECT, object_words=tuple(words), held=tuple(held), held_relation=held_relation)
    found = preposition_at(words, split, TARGET_PREPOSITIONS) if split < len(words) - 1 else None
    if found is None:  # a bare destination: "there", "here", "inside"
        key, object_words, target_words = (), words[:split], words[split:]
    else:
        key, length = found
        object_words, target_words = words[:split], words[split + length :]
    return Candidate(SPLIT, tuple(object_words), tuple(target_words), key, TARGET_PREPOSITIONS.get(key),
                     held=tuple(held), held_relation=held_relation)


def _destination(words: list[Word]) -> Candidate:
    """A place verb's words: the place, after its preposition ("go to the sofa")."""
    found = preposition_at(words, 0, TARGET_PREPOSITIONS) if words else None
    return Candidate(DESTINATION, target_words=tuple(words[found[1] :] if found is not None else words))


def _from_one_to_another(words: list[Word]) -> Candidate | None:
    """ "move the phones from one table to another": the object's words, the kind of place, and the phrase."""
    start = next((k for k in range(1, len(words) - 3) if [w.lower for w in words[k : k + 2]] == ["from", "one"]), None)
    to = next((j for j in range(start + 3, len(words) - 1) if words[j].lower == "to"), None) if start is not None else None
    if to is None or not _says_another(words[to + 1 :]):
        return None
    return Candidate(ANOTHER, tuple(words[:start]), tuple(words[start + 2 : to]),
                     phrase=" ".join(w.text for w in words[start:]))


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


def _puts_back(words: list[Word], sense: VerbSense, scene: Scene) -> bool:
    """ "put it back", "return the knife", "replace it": to where it was."""
    said_back = any(w.lower == "back" for w in words) or sense.words[0] in scene.domain.verbs("returning")
    return sense.kind in ("put", "carry") and said_back


def _to_for_two(words: list[Word]) -> list[Word]:
    """ "place to cups in a drawer", "move to white rags to a shelf": "to" before a plural noun with a place
    still to come is a slip for "two"."""
    if len(words) < 4 or words[0].lower != "to" or not any(w.is_plural_noun for w in words[1:3]):
        return words
    if words[1].lower in DETERMINERS or not any(preposition_at(words, k, TARGET_PREPOSITIONS) for k in range(2, len(words))):
        return words
    return [replace(words[0], text="two", lower="two", lemma="two", pos="NUM", tag="CD"), *words[1:]]


def _names_only_a_source(words: list[Word], context: Discourse) -> bool:
    """ "from the fridge": where the object comes from, and nothing graspable; not "from the fridge the egg".

    The frame asks the grounder whether the words name a place only, to know whether the object is left
    out; it keeps nothing of that grounding."""
    if len(words) < 2 or words[0].lower not in SOURCE_WORDS:
        return False
    place = ground_noun_phrase(words[1:], with_mentions(context))
    scene = context.grounding.scene
    return place.ok and not any(is_graspable(n, scene) for n in place.names)


def _names_recipient(sense: VerbSense, scene: Scene) -> bool:
    """Whether a trailing "for me" names who receives the object rather than being polite."""
    return sense.kind == "give" or sense.words[0] in scene.domain.verbs("fetching")
