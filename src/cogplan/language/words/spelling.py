"""Close misspellings of known words put right before parsing ("clened" is cleaned, "plce" place, "fridg" fridge),
and the participles of the domain's verbs read as its state words ("wiped" is cleaned).

A word is known when symspellpy's English frequency dictionary (82,765 words), the domain's words
(its verbs and their forms, its state and condition words) or the scene's words (names, nouns,
synonyms) have it. An unknown word of four letters or more one edit (a letter left out, added,
changed or two swapped) from words of the domain or the scene becomes one of them; where several
are that close, the one that fits the word's place: a verb where a clause begins ("coold a
slice": cool), any other word after a determiner ("a heatd tomato": heated), else the most
frequent. An unknown word of six letters or more with no domain word that close becomes the most
frequent English word one edit from it. Words with an apostrophe or a digit are left as they are.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Mapping

from cogplan.language.words.function_words import DETERMINERS, JOIN_WORDS, SENTENCE_ENDS, SEQUENCE_WORDS
from cogplan.language.words.scene_words import KeyedScene, build_vocabulary
from cogplan.language.words.verb_forms import domain_word_forms
from cogplan.world import Scene

_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)*")
# Words after which a clause's verb comes: "then plce", "could you rinsse".
_CLAUSE_OPENERS = frozenset({*JOIN_WORDS, *SENTENCE_ENDS, *SEQUENCE_WORDS, "please", "you", "to", "and"})
_MIN_DOMAIN, _MIN_ENGLISH = 4, 6


@dataclass(frozen=True)
class Speller:
    """What one scene's commands are spelled against."""

    known: frozenset[str]  # the domain's and the scene's words, every one
    verbs: frozenset[str]  # base forms of the domain's verbs
    rewrites: Mapping[str, str]  # participles read as state words: "wiped" -> "cleaned"

    @property
    def symspell(self):
        """A SymSpell of the known words, built the first time a word is not one of them."""
        return _symspell(self.known)

    def correct(self, word: str, opens_clause: bool, after_determiner: bool) -> str:
        """`word` as it was meant: itself when known, else the closest known word that fits its place."""
        if word in self.rewrites:
            return self.rewrites[word]
        if len(word) < _MIN_DOMAIN or word in self.known or _english_count(word) or not word.isalpha():
            return word
        from symspellpy import Verbosity

        close = [s.term for s in self.symspell.lookup(word, Verbosity.ALL, max_edit_distance=1)]
        if close:
            verbs = [c for c in close if c in self.verbs]
            others = [c for c in close if c not in self.verbs]
            fitting = verbs if opens_clause and verbs else others if after_determiner and others else close
            return self.rewrites.get(best := max(fitting, key=_english_count), best)
        if len(word) < _MIN_ENGLISH:
            return word
        english = [c for c in _one_edit(word) if _english_count(c)]
        return max(english, key=_english_count) if english else word


def correct_spelling(text: str, scene: Scene) -> str:
    """`text` (lower case, as annotate.normalise gives it) with each misspelt word put right."""
    speller = speller_for(scene)
    words = list(_WORD.finditer(text))
    pieces, end = [], 0
    for k, match in enumerate(words):
        before = text[words[k - 1].end() if k else 0 : match.start()]
        previous = words[k - 1].group() if k else ""
        opens = k == 0 or previous in _CLAUSE_OPENERS or any(mark in before for mark in ",.;:!?")
        fixed = speller.correct(match.group(), opens, previous in DETERMINERS)
        pieces.append(text[end : match.start()] + fixed)
        end = match.end()
    return "".join(pieces) + text[end:]


def speller_for(scene: Scene) -> Speller:
    return _speller(KeyedScene.of(scene))


@functools.lru_cache(maxsize=16)
def _speller(keyed: KeyedScene) -> Speller:
    scene = keyed.scene
    domain = scene.domain
    forms = domain_word_forms(domain)
    vocabulary = build_vocabulary(scene)
    phrases = [*vocabulary.name_phrases, *vocabulary.nouns, *vocabulary.synonyms, *vocabulary.colours,
               *domain.states, *getattr(domain, "conditions", {}),
               *(word for category in domain.categories.values() for word in (*category.words, *category.purposes)),
               *(" ".join(words) for intent in domain.intents.values() for words in intent.words)]
    known = {word for phrase in phrases for word in phrase.split() if word.isalpha()}
    known |= forms.inflections | set(forms.state_participles)
    return Speller(frozenset(known), forms.verbs, dict(forms.state_participles))


@functools.lru_cache(maxsize=16)
def _symspell(known: frozenset[str]):
    from symspellpy import SymSpell

    spell = SymSpell(max_dictionary_edit_distance=1, prefix_length=8)
    for word in sorted(known):
        spell.create_dictionary_entry(word, max(1, _english_count(word)))
    return spell


@functools.lru_cache(maxsize=1)
def _frequencies() -> dict[str, int]:
    from importlib.resources import files

    text = files("symspellpy").joinpath("frequency_dictionary_en_82_765.txt").read_text(encoding="utf-8")
    return {word: int(count) for word, count in (line.split() for line in text.splitlines() if line)}


def _english_count(word: str) -> int:
    return _frequencies().get(word, 0)


def _one_edit(word: str) -> set[str]:
    """Every string one letter left out, added, changed or two swapped from `word`."""
    letters = "abcdefghijklmnopqrstuvwxyz"
    splits = [(word[:k], word[k:]) for k in range(len(word) + 1)]
    return ({a + b[1:] for a, b in splits if b} | {a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1}
            | {a + c + b[1:] for a, b in splits if b for c in letters} | {a + c + b for a, b in splits for c in letters})
