"""The normalise pass: spaCy run once over a command, and its rule matchers marking what the parser needs.

The pipeline gives each token its lemma, tag and dependency; a `Matcher` marks the domain's verb
phrases (senses.py) and politeness fillers (two-word verbs whose particle may follow the object, "turn the lamp on",
are listed by their first word), a `PhraseMatcher` marks the scene's names, a `DependencyMatcher` spots verbs
with objects that cogplan does not know (to name them in an error). Everything after this module
works on plain `Word`s, not on spaCy objects.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Any, Mapping

from cogplan.language.records.annotated import AnnotatedCommand, Word
from cogplan.language.spacy_model import language_model
from cogplan.language.words.function_words import FILLER_PHRASES, SEPARABLE_PARTICLES
from cogplan.language.words.scene_words import KeyedScene, SceneVocabulary, build_vocabulary
from cogplan.language.words.senses import VerbSense, capabilities, verb_senses
from cogplan.language.words.spelling import correct_spelling
from cogplan.world import Scene


def normalise(text: str) -> str:
    """Lower case with single spaces: the small model tags lower-case imperatives more reliably."""
    text = re.sub(r"[\u2018\u2019]", "'", text)
    text = re.sub(r"[\x00-\x1f\x7f]", " ", text)  # a stray backspace or tab from a copied text
    return " ".join(text.lower().split())


def annotate_command(text: str, scene: Scene) -> AnnotatedCommand:
    nlp = language_model()
    matchers = _scene_matchers(scene)
    said = normalise(text)
    corrected = correct_spelling(said, scene)  # "plce the clened mug": place the cleaned mug
    doc = nlp(corrected)
    words = tuple(
        Word(t.i, t.text, t.lower_, t.lemma_.lower(), t.pos_, t.tag_, t.dep_, t.head.i) for t in doc
    )
    fillers: set[int] = set()
    found_senses: dict[int, list[tuple[int, VerbSense]]] = {}
    for match_id, start, end in matchers.phrases(doc):
        label = nlp.vocab.strings[match_id]
        found_senses.setdefault(start, []).append((end, matchers.senses[label]))
    for span in matchers.fillers(doc, as_spans=True, with_alignments=False):
        fillers.update(range(span.start, span.end))
    name_spans: dict[tuple[int, int], tuple[str, ...]] = {}
    for match_id, start, end in matchers.names(doc):
        name_spans[(start, end)] = matchers.vocabulary.name_phrases[nlp.vocab.strings[match_id]]
    unknown = []
    for _, (verb_i, _obj_i) in matchers.actions(doc):
        token = doc[verb_i]
        if token.lemma_.lower() not in matchers.known_verbs and token.lower_ not in matchers.known_verbs and token.i not in found_senses:
            unknown.append(token.lemma_.lower())
    return AnnotatedCommand(
        text=text,
        words=words,
        fillers=frozenset(fillers),
        verb_senses={
            start: tuple(sorted(set(found), key=lambda f: -(f[0] - start))) for start, found in found_senses.items()
        },
        split_senses={
            w.i: matchers.separable.get(w.lower) or matchers.separable[w.lemma]
            for w in words if w.lower in matchers.separable or w.lemma in matchers.separable
        },
        name_spans=name_spans,
        unknown_actions=tuple(unknown),
        vocabulary=matchers.vocabulary,
        capabilities=matchers.capabilities,
        states=frozenset(scene.domain.states),
        instrument_verbs=scene.domain.verbs("instrument"),
        spelling=tuple((a, b) for a, b in zip(said.split(), corrected.split()) if a != b),
    )


@dataclass(frozen=True)
class _Matchers:
    phrases: Any  # Matcher: verb senses
    fillers: Any  # Matcher: politeness, greedy longest
    names: Any  # PhraseMatcher: scene names
    actions: Any  # DependencyMatcher: verb with a direct object
    senses: Mapping[str, VerbSense]
    known_verbs: frozenset[str]
    separable: Mapping[str, tuple[tuple[str, VerbSense], ...]]  # "turn" -> (("on", turn on), ("off", turn off))
    vocabulary: SceneVocabulary
    capabilities: str


def _scene_matchers(scene: Scene) -> _Matchers:
    """The matchers of a scene, built once per scene content and domain verbs."""
    return _build_matchers(KeyedScene.of(scene))


@functools.lru_cache(maxsize=16)
def _build_matchers(keyed: KeyedScene) -> _Matchers:
    from spacy.matcher import DependencyMatcher, Matcher, PhraseMatcher

    scene = keyed.scene
    nlp = language_model()
    vocabulary = build_vocabulary(scene)
    verbs = Matcher(nlp.vocab)
    senses: dict[str, VerbSense] = {}
    all_senses = verb_senses(scene.domain)
    for sense in all_senses:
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
    known = frozenset(sense.words[0] for sense in all_senses)
    separable: dict[str, list[tuple[str, VerbSense]]] = {}
    for sense in all_senses:
        if len(sense.words) == 2 and sense.words[1] in SEPARABLE_PARTICLES:
            separable.setdefault(sense.words[0], []).append((sense.words[1], sense))
    split = {verb: tuple(options) for verb, options in separable.items()}
    return _Matchers(verbs, fillers, names, actions, senses, known, split, vocabulary, capabilities(scene.domain))
