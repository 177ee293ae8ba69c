"""The words of one scene: the phrases naming each object, its noun and colour, its kind's own name, and the synonyms."""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from typing import Mapping

from cogplan.world import Scene
from cogplan.world.queries import is_graspable


@dataclass(frozen=True)
class SceneVocabulary:
    """How a scene's objects can be named; every key is lower case, words joined by one space."""

    name_phrases: Mapping[str, tuple[str, ...]]  # "kitchen table" -> ("table",)
    nouns: Mapping[str, tuple[str, ...]]  # "cup" -> ("red_cup", "blue_cup")
    synonyms: Mapping[str, str]  # "mug" -> "cup", "lounge" -> "living_room"
    colours: frozenset[str]
    usual: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # "table" -> ("coffee_table_1",): what it usually means
    kinds: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # "knife" -> ("knife_1",): whose kind it names
    purposes: frozenset[str] = frozenset()  # verbs saying what a category's things are for: "eat" in "something to eat"

    def noun_for(self, word: str) -> str | None:
        """The scene noun (or object name) a single word stands for, through the synonyms."""
        if word in self.nouns:
            return word
        target = self.synonyms.get(word)
        if target is not None and (target in self.nouns or target in self.name_phrases):
            return target
        return None

    def closest_names(self, word: str, limit: int = 3) -> list[str]:
        """Object names whose words are spelled most like `word` (for "did you mean")."""
        words: dict[str, tuple[str, ...]] = {}
        for phrase, names in self.name_phrases.items():
            words.setdefault(phrase, names)
        for noun, names in self.nouns.items():
            words.setdefault(noun, names)
        for synonym, target in self.synonyms.items():
            names = self.nouns.get(target) or self.name_phrases.get(target.replace("_", " "))
            if names:
                words.setdefault(synonym, names)
        found: list[str] = []
        for close in difflib.get_close_matches(word, list(words), n=limit, cutoff=0.6):
            for name in words[close]:
                if name not in found:
                    found.append(name)
        return found[:limit]


def build_vocabulary(scene: Scene) -> SceneVocabulary:
    name_phrases: dict[str, list[str]] = {}
    nouns: dict[str, list[str]] = {}
    for obj in scene.objects.values():
        phrases = [" ".join(phrase.lower().split()) for phrase in obj.names]
        if not is_graspable(obj.name, scene):
            # Places are also named by their identifier: "coffee table", "living room".
            phrases.append(obj.name.replace("_", " "))
        for phrase in phrases:
            if obj.name not in name_phrases.setdefault(phrase, []):
                name_phrases[phrase].append(obj.name)
        nouns.setdefault(obj.noun.lower(), []).append(obj.name)
    synonyms = {word.lower(): target.lower() for word, target in scene.synonyms.items()}
    for word, target in synonyms.items():
        # A synonym naming an object ("lounge" -> living_room) is a name phrase of that object.
        if target in scene.objects and target not in nouns and word not in name_phrases:
            name_phrases[word] = [target]
    colours = frozenset(obj.colour.lower() for obj in scene.objects.values() if obj.colour)
    kinds: dict[str, list[str]] = {}
    for obj in scene.objects.values():
        kinds.setdefault(kind_name(obj.name), []).append(obj.name)
    return SceneVocabulary(
        name_phrases={phrase: tuple(names) for phrase, names in name_phrases.items()},
        nouns={noun: tuple(names) for noun, names in nouns.items()},
        synonyms=synonyms,
        colours=colours,
        usual=dict(scene.usual),
        kinds={kind: tuple(names) for kind, names in kinds.items()},
        purposes=frozenset(verb for category in scene.domain.categories.values() for verb in category.purposes),
    )


def kind_name(name: str) -> str:
    """The name of an object's kind: its identifier without its number ("butter_knife_2" is a butter knife)."""
    return re.sub(r"(_\d+)+$", "", name).replace("_", " ")


def scene_key(scene: Scene) -> tuple:
    """A hashable summary of what a scene's language depends on, for caching per scene."""
    domain = scene.domain
    return (
        scene.name,
        (domain.name, str(domain.path), tuple((i.name, i.kind, i.words) for i in domain.intents.values()),
         tuple(sorted(domain.roles.items()))),
        tuple((o.name, o.type, o.noun, o.colour, o.names, o.room) for o in scene.objects.values()),
        tuple(sorted(scene.synonyms.items())),
        tuple(sorted(scene.usual.items())),
    )


@dataclass(frozen=True)
class KeyedScene:
    """A scene compared by what its language depends on (`scene_key`), for caches per scene: scenes
    themselves are unhashable."""

    key: tuple
    scene: Scene = field(compare=False, hash=False)

    @classmethod
    def of(cls, scene: Scene) -> "KeyedScene":
        return cls(scene_key(scene), scene)
