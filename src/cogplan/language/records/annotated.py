"""A command's words as the normalise pass leaves them (`Word`, `AnnotatedCommand`), and finding spans in them:
a preposition of a table, a relation's preposition, an instrument phrase ("with the sponge")."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from cogplan.language.words.function_words import HELD_WORDS, INSTRUMENT_PREPOSITIONS, TARGET_PREPOSITIONS
from cogplan.language.words.scene_words import SceneVocabulary
from cogplan.language.words.senses import VerbSense


@dataclass(frozen=True)
class Word:
    """One token of the command as the pipeline read it."""

    i: int
    text: str
    lower: str
    lemma: str
    pos: str
    tag: str
    dep: str
    head: int

    @property
    def is_plural_noun(self) -> bool:
        return self.tag in ("NNS", "NNPS")


@dataclass(frozen=True)
class AnnotatedCommand:
    """A command's words with the spans the matchers found, indexed by word position."""

    text: str
    words: tuple[Word, ...]
    fillers: frozenset[int]
    verb_senses: Mapping[int, tuple[tuple[int, VerbSense], ...]]  # start -> ((end, sense), ...) longest first
    # word -> ((particle, sense), ...): verbs whose particle may come after the object, "turn the lamp on"
    split_senses: Mapping[int, tuple[tuple[str, VerbSense], ...]]
    name_spans: Mapping[tuple[int, int], tuple[str, ...]]  # (start, end) -> object names
    unknown_actions: tuple[str, ...]  # lemmas of verbs with an object that no verb sense covers
    vocabulary: SceneVocabulary
    capabilities: str  # what the domain's verbs can do, for an error that finds none
    states: frozenset[str] = frozenset()  # the domain's state words: "chilled", "sliced"
    # The domain's verbs that only name what a later act is done with ([verbs] instrument): "use".
    instrument_verbs: frozenset[str] = frozenset()
    # The words put right before parsing, as (said, read): ("plce", "place").
    spelling: tuple[tuple[str, str], ...] = ()


def phrase_text(words: Sequence[Word]) -> str:
    return " ".join(w.text for w in words)


def preposition_at(words: Sequence[Word], k: int, table: dict) -> tuple[tuple[str, ...], int] | None:
    """The longest preposition of `table` starting at words[k], and its length."""
    for length in (5, 4, 3, 2, 1):
        key = tuple(w.lower for w in words[k : k + length])
        if len(key) == length and key in table:
            return key, length
    return None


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
                if found and j + found[1] < len(rest) and rest[j + found[1]].lower in HELD_WORDS:
                    return words[:k] + without_instrument(rest[j + found[1] + 1 :])  # "with keys on it"
                if found:
                    return words[:k] + rest[j:]
            return words[:k]
    return words
