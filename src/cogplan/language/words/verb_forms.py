"""Word forms of the domain's verbs, from lemminflect's English lexicon: each verb's inflections, and the
past participles that name the state an intent brings about ("scrubbed", "wiped", "reheated").

An intent whose goal is one [states] template over its object (clean: ``(clean ?object)``) makes the
past participles of its verbs words for that state, read as the state word the domain declares for
it (the intent's ``refusal`` participle when that is one: "cleaned"). A participle that is itself one
of the domain's verbs ("cut") or state words, or that the lexicon reads its own way ("filled with"), is
left as it is.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Mapping

from cogplan.caching import cached
from cogplan.language.words.function_words import CONTENT_STATE_WORDS, PARTICLES
from cogplan.world import DomainSpec

_VERB_TAGS = ("VB", "VBD", "VBG", "VBN", "VBZ")


@dataclass(frozen=True)
class DomainWordForms:
    """The base form of each domain verb, every inflection of them, and participles read as state words."""

    verbs: frozenset[str]  # "rinse", "heat": the first word of each verb phrase
    inflections: frozenset[str]  # "rinsed", "heating", "heats"
    state_participles: Mapping[str, str]  # "wiped" -> "cleaned", "reheated" -> "heated"


@functools.lru_cache(maxsize=256)
def inflections(verb: str) -> tuple[str, ...]:
    """Every inflected form lemminflect knows of an English verb (the verb itself excluded)."""
    from lemminflect import getInflection

    forms = {form for tag in _VERB_TAGS for form in getInflection(verb, tag=tag)}
    return tuple(sorted(forms - {verb}))


def past_participles(verb: str) -> tuple[str, ...]:
    from lemminflect import getInflection

    return tuple(getInflection(verb, tag="VBN"))


def domain_word_forms(domain: DomainSpec) -> DomainWordForms:
    """The word forms of `domain`'s verbs, worked out once per declaration of its verbs and states.

    Kept on disk too (see cogplan.caching): lemminflect's lexicon takes half a second to load, more
    than a one-shot command spends on anything else of the language layer.
    """
    key = (domain.name, str(domain.path), tuple((i.name, i.words) for i in domain.intents.values()),
           tuple(sorted(domain.states.items())))
    if key not in _FORMS:
        lexicon = (sorted(CONTENT_STATE_WORDS), sorted(PARTICLES))  # what _forms reads besides the domain
        _FORMS[key] = cached("word-forms", (key, lexicon), lambda: _forms(domain), _forms_to_json, _forms_from_json,
                             libraries=("lemminflect",))
    return _FORMS[key]


def _forms_to_json(forms: DomainWordForms) -> dict:
    return {"verbs": sorted(forms.verbs), "inflections": sorted(forms.inflections),
            "state_participles": dict(forms.state_participles)}


def _forms_from_json(data: dict) -> DomainWordForms:
    participles = data["state_participles"]
    if not isinstance(participles, dict):
        raise TypeError("state_participles is not a mapping")
    return DomainWordForms(frozenset(map(str, data["verbs"])), frozenset(map(str, data["inflections"])),
                           {str(k): str(v) for k, v in participles.items()})


_FORMS: dict[tuple, DomainWordForms] = {}


def _forms(domain: DomainSpec) -> DomainWordForms:
    verbs = {words[0] for intent in domain.intents.values() for words in intent.words if words}
    forms = {form for verb in verbs for form in inflections(verb)}
    participles: dict[str, str] = {}
    for intent in domain.intents.values():
        state = _state_word(intent, domain.states)
        if state is None:
            continue
        for words in intent.words:
            if len(words) > 2 or (len(words) == 2 and not _particle(words[1])):
                continue  # "take hold of": no participle of it names a state
            for form in past_participles(words[0]):
                if form not in domain.states and form not in verbs and form not in CONTENT_STATE_WORDS:
                    participles.setdefault(form, state)
    return DomainWordForms(frozenset(verbs), frozenset(forms), participles)


def _state_word(intent, states: Mapping[str, str]) -> str | None:
    """The state word for what `intent` brings about, when its goal is one [states] template."""
    if intent.kind != "act" or len(intent.goals) != 1 or len(intent.goals[0].atoms) != 1:
        return None
    template = intent.goals[0].atoms[0]
    words = [word for word, said in states.items() if said == template]
    if not words:
        return None
    return intent.refusal if intent.refusal in words else words[0]


def _particle(word: str) -> bool:
    return word in PARTICLES
