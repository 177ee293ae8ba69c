"""Named places: a name a household gives one of the room's things ("the bowl is our fruit bowl", "we call the
bowl the fruit bowl", "call the coffee table the reading table"), read off a command, and the names used.

A naming is a whole command. What is named is grounded in the room as any phrase is (`ground_phrase`)
and must be one thing: a thing the room lacks is UnknownObject, several a question. A name that
already names something here ("call the bowl the red cup") would shadow that thing's own name, so it
is refused (InvalidGoal), never taken. Once named, the name in a command ("put the apple in the fruit
bowl") is written as the thing's own name before the passes read it, and `cogplan parse` shows that.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from cogplan.errors import AmbiguousReference, CogplanError, InvalidGoal, UnknownObject
from cogplan.world import Scene, WorldState

_DETERMINER = r"(?:the|our|my|a|an)"
_WORDS = r"[a-z0-9' -]+?"  # a name or a thing is words alone: "the apple is our dessert, put it away" names nothing
_NAMINGS = tuple(re.compile(pattern) for pattern in (
    rf"^(?P<thing>{_DETERMINER}\s{_WORDS}) is (?:called |known as |what we call |what i call )?"
    rf"(?P<name>(?:our|my) {_WORDS})$",
    rf"^(?P<thing>{_DETERMINER}\s{_WORDS}) is (?:called|known as|what we call|what i call) (?P<name>{_WORDS})$",
    rf"^(?:(?:in|at) (?:our|this|my) (?:house|home|kitchen|household),?\s+)?(?:we|i) (?:usually |always )?"
    rf"(?:call|name) (?P<both>{_WORDS})$",
    rf"^(?:please |let's |let us )?(?:call|name) (?P<both>{_WORDS})$",
))
_LEADING = re.compile(rf"^(?:{_DETERMINER}\s+)+")
_PREFERRING = re.compile(r"\b(?:favou?rite|preferred)\b")  # "the blue cup is my favourite": a preference


@dataclass(frozen=True)
class NamedPlace:
    """`thing`, an object of the room, as this household calls it: `name` ("the fruit bowl"); `said` the statement.

    A name is matched by its words alone (`words`), so "our fruit bowl" and "the fruit bowl" are one name."""

    name: str
    thing: str
    said: str = ""

    @property
    def words(self) -> str:
        """The name without its determiner, as it is matched: "fruit bowl"."""
        return name_words(self.name)

    @property
    def text(self) -> str:
        return f"'the {self.words}' is the {self.thing.replace('_', ' ')}"

    def to_json(self) -> dict:
        return {"name": self.name, "thing": self.thing, "said": self.said, "text": self.text}


def name_words(name: str) -> str:
    """A name's words, lower case, without "the", "our" …: "Our Fruit Bowl": "fruit bowl"."""
    return _LEADING.sub("", " ".join(re.findall(r"[a-z0-9']+", name.lower())))


def read_naming(text: str, scene: Scene, state: WorldState) -> NamedPlace | None:
    """The name `text` gives one of the room's things, when it only gives one (None when it does something else)."""
    said = text.strip().rstrip(".!").strip()
    lowered = said.lower()
    if _PREFERRING.search(lowered):
        return None
    for pattern in _NAMINGS:
        match = pattern.match(lowered)
        if match is None:
            continue
        if "both" in match.groupdict():
            split = _split_thing_and_name(match.group("both"), scene, state)
            if split is None:
                continue
            thing_said, name = split
        else:
            thing_said, name = match.group("thing"), match.group("name")
        thing = one_thing(thing_said, scene, state, f"to call 'the {name_words(name)}'")
        _check_unshadowed(name, thing, scene)
        return NamedPlace(f"the {name_words(name)}", thing, said)
    return None


def with_names(text: str, places: Sequence[NamedPlace], scene: Scene, state: WorldState) -> tuple[str, tuple[NamedPlace, ...]]:
    """`text` with each household name in it ("the fruit bowl") written as its thing's own name, and the names used."""
    used: list[NamedPlace] = []
    for place in sorted(places, key=lambda p: -len(p.words)):  # "the big fruit bowl" before "the fruit bowl"
        if place.thing not in scene.objects or not place.words:
            continue
        pattern = re.compile(rf"\b(?:{_DETERMINER}\s+)?{re.escape(place.words)}\b", re.IGNORECASE)
        if pattern.search(text):
            text = pattern.sub(spoken_name(place.thing, scene, state), text)
            used.append(place)
    return text, tuple(used)


def spoken_name(thing: str, scene: Scene, state: WorldState) -> str:
    """How a command names `thing` alone: "the coffee table" when those words ground to it, else its own name."""
    from cogplan.language.readers.phrases import ground_phrase

    spoken = f"the {thing.replace('_', ' ')}"
    try:
        alone = ground_phrase(spoken, scene, state).names == (thing,)
    except CogplanError:
        alone = False
    return spoken if alone else thing


def one_thing(phrase: str, scene: Scene, state: WorldState, why: str) -> str:
    """The one object of the room `phrase` names; UnknownObject for none, a question for several."""
    from cogplan.language.readers.phrases import ground_phrase

    grounding = ground_phrase(phrase, scene, state)
    if grounding.error is not None:
        if isinstance(grounding.error, UnknownObject):
            raise UnknownObject(f"{grounding.error.message} ({why})", grounding.error.candidates)
        raise grounding.error
    names = grounding.names
    if not names:
        raise UnknownObject(f"there is no {_quoted(phrase)} here {why}")
    if len(names) > 1:
        raise AmbiguousReference(f"Which {grounding.noun} {why}: {', '.join(names[:-1])} or {names[-1]}?", names)
    return names[0]


def _split_thing_and_name(both: str, scene: Scene, state: WorldState) -> tuple[str, str] | None:
    """ "the bowl the fruit bowl": the thing, then its name, split where the thing's words ground to one object."""
    from cogplan.language.readers.phrases import ground_phrase

    words = both.split()
    splits = [i for i in range(1, len(words)) if re.fullmatch(_DETERMINER, words[i])]
    for i in splits:
        thing, name = " ".join(words[:i]), " ".join(words[i:])
        try:
            if len(ground_phrase(thing, scene, state).names) == 1:
                return thing, name
        except CogplanError:
            continue
    return (" ".join(words[:splits[0]]), " ".join(words[splits[0]:])) if splits else None


def _check_unshadowed(name: str, thing: str, scene: Scene) -> None:
    """Refuse a name that is already another thing's own name here ("the red cup", "the cup"): it would hide it."""
    words = name_words(name)
    if not words:
        raise InvalidGoal(f"{_quoted(name)} is no name: say what to call the {thing.replace('_', ' ')}")
    named = [other for other in scene.objects if other != thing and words in own_names(other, scene)]
    if named:
        raise InvalidGoal(f"'the {words}' is already what {', '.join(named)} is called here: calling the "
                          f"{thing.replace('_', ' ')} so would hide it; choose a name nothing in the room has",
                          named)


def own_names(thing: str, scene: Scene) -> set[str]:
    """What the room itself calls `thing`: its name, noun, colour and noun, whole names, the noun's synonyms."""
    obj = scene.object(thing)
    nouns = {obj.noun, *(word for word, noun in scene.synonyms.items() if noun == obj.noun)}
    coloured = {f"{obj.colour} {noun}" for noun in nouns} if obj.colour else set()
    return {thing.replace("_", " "), *nouns, *coloured, *(name.lower() for name in obj.names)}


def _quoted(phrase: str) -> str:
    return repr(phrase.strip())
