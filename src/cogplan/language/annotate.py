"""Running spaCy once over a command and marking, with its rule matchers, what the parser needs.

The pipeline gives each token its lemma, tag and dependency; a `Matcher` marks verb phrases and
politeness fillers, a `PhraseMatcher` marks the scene's names, a `DependencyMatcher` spots verbs
with objects that cogplan does not know (to name them in an error). Everything after this module
works on plain `Word`s, not on spaCy objects.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Mapping

from cogplan.language.lexicon import FILLER_PHRASES, VERB_SENSES, VerbSense
from cogplan.language.model import language_model
from cogplan.language.vocabulary import SceneVocabulary, build_vocabulary, scene_key
from cogplan.world import Scene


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
    name_spans: Mapping[tuple[int, int], tuple[str, ...]]  # (start, end) -> object names
    unknown_actions: tuple[str, ...]  # lemmas of verbs with an object that no verb sense covers
    vocabulary: SceneVocabulary


def normalise(text: str) -> str:
    """Lower case with single spaces: the small model tags lower-case imperatives more reliably."""
    text = re.sub(r"[\u2018\u2019]", "'", text)
    return " ".join(text.lower().split())


def annotate_command(text: str, scene: Scene) -> AnnotatedCommand:
    nlp = language_model()
    matchers = _scene_matchers(scene)
    doc = nlp(normalise(text))
    words = tuple(
        Word(t.i, t.text, t.lower_, t.lemma_.lower(), t.pos_, t.tag_, t.dep_, t.head.i) for t in doc
    )
    fillers: set[int] = set()
    verb_senses: dict[int, list[tuple[int, VerbSense]]] = {}
    for match_id, start, end in matchers.phrases(doc):
        label = nlp.vocab.strings[match_id]
        verb_senses.setdefault(start, []).append((end, matchers.senses[label]))
    for span in matchers.fillers(doc, as_spans=True, with_alignments=False):
        fillers.update(range(span.start, span.end))
    name_spans: dict[tuple[int, int], tuple[str, ...]] = {}
    for match_id, start, end in matchers.names(doc):
        name_spans[(start, end)] = matchers.vocabulary.name_phrases[nlp.vocab.strings[match_id]]
    unknown = []
    for _, (verb_i, _obj_i) in matchers.actions(doc):
        token = doc[verb_i]
        if token.lemma_.lower() not in matchers.known_verbs and token.lower_ not in matchers.known_verbs and token.i not in verb_senses:
            unknown.append(token.lemma_.lower())
    return AnnotatedCommand(
        text=text,
        words=words,
        fillers=frozenset(fillers),
        verb_senses={
            start: tuple(sorted(set(found), key=lambda f: -(f[0] - start))) for start, found in verb_senses.items()
        },
        name_spans=name_spans,
        unknown_actions=tuple(unknown),
        vocabulary=matchers.vocabulary,
    )


@dataclass(frozen=True)
class _Matchers:
    phrases: Any  # Matcher: verb senses
    fillers: Any  # Matcher: politeness, greedy longest
    names: Any  # PhraseMatcher: scene names
    actions: Any  # DependencyMatcher: verb with a direct object
    senses: Mapping[str, VerbSense]
    known_verbs: frozenset[str]
    vocabulary: SceneVocabulary


_MATCHERS_BY_SCENE: dict[tuple, _Matchers] = {}


def _scene_matchers(scene: Scene) -> _Matchers:
    """The matchers of a scene, built once per scene content (scenes themselves are unhashable)."""
    key = scene_key(scene)
    if key not in _MATCHERS_BY_SCENE:
        _MATCHERS_BY_SCENE[key] = _build_matchers(scene)
    return _MATCHERS_BY_SCENE[key]


def _build_matchers(scene: Scene) -> _Matchers:
    from spacy.matcher import DependencyMatcher, Matcher, PhraseMatcher

    nlp = language_model()
    vocabulary = build_vocabulary(scene)
    verbs = Matcher(nlp.vocab)
    senses: dict[str, VerbSense] = {}
    for sense in VERB_SENSES:
        label = "VERB:" + " ".join(sense.words)
        tokens = [t.lower_ for t in nlp.make_doc(" ".join(sense.words))]
        rest = [{"LOWER": word} for word in tokens[1:]]
        verbs.add(label, [[{"LOWER": tokens[0]}, *rest], [{"LEMMA": tokens[0]}, *rest]])
        senses[label] = sense
    fillers = Matcher(nlp.vocab)
    fillers.add(
        "FILLER",
        [[{"LOWER": t.lower_} for t in nlp.make_doc(" ".join(phrase))] for phrase in FILLER_PHRASES],
        greedy="LONGEST",
    )
    names = PhraseMatcher(nlp.vocab, attr="LOWER")
    for phrase in vocabulary.name_phrases:
        names.add(phrase, [nlp.make_doc(phrase)])
    actions = DependencyMatcher(nlp.vocab)
    actions.add(
        "ACTION",
        [[
            {"RIGHT_ID": "verb", "RIGHT_ATTRS": {"POS": "VERB", "DEP": {"IN": ["ROOT", "conj", "xcomp"]}}},
            {"LEFT_ID": "verb", "REL_OP": ">", "RIGHT_ID": "object", "RIGHT_ATTRS": {"DEP": {"IN": ["dobj", "dative"]}}},
        ]],
    )
    known = frozenset(sense.words[0] for sense in VERB_SENSES)
    return _Matchers(verbs, fillers, names, actions, senses, known, vocabulary)
