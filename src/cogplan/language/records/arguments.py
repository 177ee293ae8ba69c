"""What the frame pass finds in one group of words (`Arguments`), and the word helpers the clause passes share.

An `Arguments` is a frozen value: each later pass (sharing, vessels, intents) returns a changed copy.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from cogplan.language.passes.normalise import Word
from cogplan.language.records.discourse import Discourse
from cogplan.language.words.function_words import INSTRUMENT_PREPOSITIONS, TARGET_PREPOSITIONS
from cogplan.language.records.references import Grounding, preposition_at
from cogplan.language.words.senses import VerbSense

# Prepositions that make a take verb carry its object somewhere: "get the cup to the table".
CARRYING_PREPOSITIONS = {("to",), ("into",), ("onto",), ("towards",), ("toward",), ("over", "to"), ("back", "to"), ("on", "to"), ("in", "to")}
# Prepositions that name who receives the object, after a verb of giving or fetching: "fetch the bowl for me".
RECIPIENT_PREPOSITIONS = {("for",)}
# Kinds whose clause can carry an object to a destination.
CARRYING_KINDS = frozenset({"put", "carry", "give"})
# Words that open where a carried object comes from: "move the book from the shelf to the bed".
SOURCE_WORDS = frozenset({"from", "off"})
# What "with X in ..." ends on when it says what holds X, not where: "with keys on it", "with a plate in hand".
_HELD_WORDS = frozenset({"it", "them", "hand", "hands"})


@dataclass(frozen=True)
class Arguments:
    """One group's arguments: its object, destination, relation and recipient, and what vessels and places added."""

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
    # The place rules that decided the destination, for the explanation: "beside", "inside", "otherwise", "back".
    placed: tuple[str, ...] = ()
    # The destination as its words grounded, before a place rule moved it: "next to the bowl" is the bowl.
    said_target: Grounding | None = None


def says_relation(words: Sequence[Word], k: int, relation: str) -> bool:
    """Whether a preposition of `relation` ("in", "beside") starts at words[k]."""
    found = preposition_at(words, k, TARGET_PREPOSITIONS)
    return found is not None and TARGET_PREPOSITIONS[found[0]] == relation


def without_instrument(words: list[Word]) -> list[Word]:
    """The words without "with the sponge", and without a description of what an object holds:
    "the bowl with a spoon in it" is the bowl (whether the spoon is in it yet or not)."""
    for k, word in enumerate(words):
        if word.lower in INSTRUMENT_PREPOSITIONS and k > 0:
            rest = words[k + 1 :]
            for j in range(len(rest)):
                found = preposition_at(rest, j, TARGET_PREPOSITIONS)
                if found and j + found[1] < len(rest) and rest[j + found[1]].lower in _HELD_WORDS:
                    return words[:k] + without_instrument(rest[j + found[1] + 1 :])  # "with keys on it"
                if found:
                    return words[:k] + rest[j:]
            return words[:k]
    return words


def scene_intent(sense: VerbSense, context: Discourse):
    """The domain's declaration of the intent `sense` names."""
    return context.grounding.scene.domain.intents[sense.intent]
