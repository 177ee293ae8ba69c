"""A domain's verbs as the language layer reads them: each intent's phrases, its kind, its role types.

Every verb phrase comes from the domain's declaration (``domain.toml`` [intents] ``words``).
The intent's ``kind`` says how frames.py reads the clause's arguments:

=======  ====================================================================================
take     an object: "grab the cup"; with "me" or a fetching "for me" it is the ``give`` role
put      an object and where it goes: "put the cup in the sink"
carry    by what follows: the ``take`` role alone, ``put`` with a destination that can take
         the object, ``give`` towards the operator, ``take`` then ``go`` to a place that cannot,
         ``go`` with no object ("move to the kitchen")
go       a place: "go to the sofa"
come     a place, the operator when none is said: "come here"
give     an object for the operator: "bring me the book"
find     an object, what follows "for" when there is one: "search the kitchen for the spoon"
act      an object, and optionally where or with what (the intent's target types): "heat the
         tomato in the microwave"
=======  ====================================================================================

The intents that argument-dependent verbs become are the domain's [roles] ``take``, ``put``,
``give`` and ``go``; their object and target types are what phrases are grounded against.
`capabilities` is the sentence, one phrase per intent, that a command with no known verb is
told.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from cogplan.language.words.function_words import LIGHT_WORDS, TARGET_PREPOSITIONS
from cogplan.world import DomainSpec, IntentSpec, Scene

# Kinds whose argument is an object; the others name a place, or several roles.
OBJECT_KINDS = frozenset({"take", "put", "give", "find", "act"})
PLACE_KINDS = frozenset({"go", "come"})
# Kinds whose clause can carry an object to a destination.
CARRYING_KINDS = frozenset({"put", "carry", "give"})


@dataclass(frozen=True)
class VerbSense:
    """One verb phrase of a domain: its words, the intent it names and that intent's kind."""

    words: tuple[str, ...]
    intent: str
    kind: str


def verb_senses(domain: DomainSpec) -> tuple[VerbSense, ...]:
    """Every verb phrase the domain declares, in declaration order."""
    return tuple(
        VerbSense(words, intent.name, intent.kind) for intent in domain.intents.values() for words in intent.words
    )


def sense_by_its_light(sense: VerbSense, words: Sequence, name_spans, scene: Scene) -> VerbSense:
    """ "check the watch in the light of the floor lamp": a find verb whose words name the light of a thing
    that an act of the domain works by (an act whose goals hold of its target too: examine's lamp switched
    on) is that act; "look for the keys by the lamp's light" still looks for them."""
    if sense.kind != "find" or not any(w.lower in LIGHT_WORDS for w in words) or "for" in (*sense.words, *(w.lower for w in words)):
        return sense
    indices = {w.i for w in words}
    named = {n for (start, end), names in name_spans.items() if set(range(start, end)) & indices for n in names}
    for candidate in verb_senses(scene.domain):
        intent = scene.domain.intents[candidate.intent]
        by_target = any("?target" in atom for goal in intent.goals for atom in goal.atoms)
        if candidate.kind == "act" and by_target and any(scene.is_a(n, *intent.target_types) for n in named):
            return candidate
    return sense


def role_intent(scene: Scene, role: str) -> IntentSpec | None:
    """The intent a [roles] entry (take, put, give, go) names, or None when the domain lacks it."""
    return scene.domain.intents.get(scene.domain.role(role))


def role_intent_name(scene: Scene, role: str) -> str:
    intent = role_intent(scene, role)
    return intent.name if intent is not None else role


def object_types(sense: VerbSense, scene: Scene) -> tuple[str, ...] | None:
    """The types the clause's object may have; None when any will do."""
    intent = scene.domain.intents[sense.intent]
    if sense.kind in PLACE_KINDS:
        return place_types(scene)
    if sense.kind == "carry" or not intent.object_types:
        take = role_intent(scene, "take")
        return (take.object_types or None) if take is not None else None
    return intent.object_types


def place_types(scene: Scene) -> tuple[str, ...] | None:
    go = role_intent(scene, "go")
    return (go.target_types or None) if go is not None else None


def destination_types(scene: Scene) -> tuple[str, ...] | None:
    """Where a putting or carrying verb may send its object: what ``put`` takes or ``go`` reaches."""
    kinds: list[str] = []
    for role in ("put", "go"):
        intent = role_intent(scene, role)
        if intent is not None:
            kinds.extend(t for t in intent.target_types if t not in kinds)
    return tuple(kinds) or None


def takes_objects(name: str, scene: Scene) -> bool:
    """Whether `name` is a destination an object can be left at or handed over at (not just a place)."""
    put = role_intent(scene, "put")
    if put is not None and put.target_types and scene.is_a(name, *put.target_types):
        return True
    return name == scene.domain.role("operator")


def capabilities(domain: DomainSpec) -> str:
    """What to tell a user whose command has no action cogplan knows: one phrase per intent."""
    places = " or ".join(domain.phrase(t) for t in _target_types(domain, "go")) or "a place"
    relations = "/".join(dict.fromkeys(r for r in TARGET_PREPOSITIONS.values() if r in domain.position)) or "at"
    phrases = []
    for intent in domain.intents.values():
        if not intent.words:
            continue
        verb = " ".join(intent.words[0])
        phrase = {
            "take": f"{verb} X",
            "put": f"{verb} X" if intent.destination else f"{verb} X {relations} Y",
            "carry": f"{verb} X to Y",
            "go": f"{verb} to {places}",
            "come": f"{verb} here",
            "give": f"{verb} me X",
            "find": f"{verb} X",
            "act": f"{verb} X",
        }[intent.kind]
        phrases.append(phrase)
    return ", ".join(phrases)


def _target_types(domain: DomainSpec, role: str) -> tuple[str, ...]:
    intent = domain.intents.get(domain.role(role))
    return intent.target_types if intent is not None else ()


def declared_intent(sense: VerbSense, scene: Scene) -> IntentSpec:
    """The domain's declaration of the intent `sense` names."""
    return scene.domain.intents[sense.intent]
