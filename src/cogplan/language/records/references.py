"""What noun phrases refer to, and what they are read against: the records grounding passes on.

A `Grounding` is a phrase's candidate objects (or the error it would raise), with whether it is
plural, indefinite ("a cup": any one will do) and the landmarks its relations matched; a
`Mention` is what an earlier phrase named, for pronouns; a `GroundingContext` is the command,
scene and state a phrase is grounded against, with the mentions before it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.language.records.annotated import AnnotatedCommand
from cogplan.world import Scene, WorldState


@dataclass(frozen=True)
class Mention:
    """Objects named earlier in the command, for pronouns: "it", "them", "there"."""

    names: tuple[str, ...]
    plural: bool
    role: str  # "object", "target" or "landmark"
    indefinite: bool = False  # "a cup ... put it in the sink": any of `names`


@dataclass(frozen=True)
class Grounding:
    """What a noun phrase refers to: candidate objects, or the error it would raise."""

    phrase: str
    names: tuple[str, ...] = ()
    plural: bool = False
    reason: str = ""
    noun: str = "object"  # for questions: "Which cup: ..."
    fits_role: bool = True  # some candidate has a type the role accepts
    error: CogplanError | None = None
    landmarks: tuple[str, ...] = ()  # what its relations matched, for a later "there": "from the sofa"
    indefinite: bool = False  # "a cup": any of `names` will do
    states: tuple[str, ...] = ()
    count: int = 0  # how many the phrase asks for: "two apples"
    relaxed: bool = False  # where it was said to be fits none: "the watch from the tv stand" with the watch elsewhere  # goal templates its words ask for (the domain's [states]): "a chilled apple"

    @property
    def ok(self) -> bool:
        return self.error is None and bool(self.names)

    @property
    def ambiguous(self) -> bool:
        """Several candidates where one is meant and any will not do: "the cup" needs a question."""
        return self.ok and not self.plural and not self.indefinite and len(self.names) > 1


@dataclass(frozen=True)
class GroundingContext:
    """The scene and state phrases are grounded against, and the mentions before this phrase."""

    command: AnnotatedCommand
    scene: Scene
    state: WorldState
    mentions: Sequence[Mention] = field(default_factory=tuple)
    # Phrases by where they start in the text, for a pronoun whose antecedent runs later:
    # "put the apple on the table after taking it out of the fridge".
    text_mentions: Sequence[tuple[int, Mention]] = field(default_factory=tuple)
    # The noun a phrase without one borrows: "the red [cup] and the blue cup", "the blue one".
    elided_noun: str | None = None


def noun_of(name: str, scene: Scene) -> str:
    return scene.object(name).noun if name in scene.objects else "object"
