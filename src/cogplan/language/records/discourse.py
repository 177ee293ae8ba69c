"""The discourse state passed from pass to pass: what was named, what "it" is, the choices made.

It is a frozen value; a pass returns a new one rather than changing it. The records of the explanation
(phrases grounded, verb frames read) are kept beside it.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Mapping, Sequence

from cogplan.language.intent import Intent
from cogplan.language.records.references import Grounding, GroundingContext, Mention
from cogplan.world import Goal

# choose(question, names, descriptions) -> the name the user picked
Chooser = Callable[[str, Sequence[str], Sequence[str]], str]
# The goal atoms an intent asks for, raising CogplanError for one that makes no sense: the goal layer's
# `intent_to_atoms`, handed in by whoever reads the command (the language layer imports no goals).
GoalsOf = Callable[[Intent], Sequence[Goal]]


@dataclass(frozen=True)
class PhraseRecord:
    """One noun phrase of the explanation: its words, its role, what it grounded to and why."""

    text: str
    role: str  # object or target
    names: tuple[str, ...]
    why: str


@dataclass(frozen=True)
class FrameRecord:
    """One clause of the explanation: the verb words, their sense, and the intents it gave."""

    verb: str
    sense: str  # "pick up -> pick": the verb words and the intent they name
    order: str  # the clause's marker: start, and, then, first, after, before, while
    intents: tuple[str, ...]
    inherited_verb: bool


@dataclass(frozen=True)
class Preferred:
    """The one of a kind a household prefers: `thing` of the things called `about` ("cup"); `said` the statement."""

    about: str
    thing: str
    said: str = ""

    @property
    def text(self) -> str:
        return f"your preferred {self.about} is the {self.thing.replace('_', ' ')}"

    @property
    def why(self) -> str:
        """What the account says when it chose `thing`: "the blue cup: your preferred cup"."""
        return f"the {self.thing.replace('_', ' ')}: your preferred {self.about}"

    def settles(self, names: Sequence[str], nouns: Sequence[str]) -> bool:
        """Whether it decides between `names` (whose nouns are `nouns`): it is one of them, all of its kind."""
        return self.thing in names and all(noun == self.about for noun in nouns)

    def to_json(self) -> dict:
        return {"about": self.about, "thing": self.thing, "said": self.said, "text": self.text}


@dataclass(frozen=True)
class Discourse:
    """What later clauses need from earlier ones: mentions for pronouns, the last object and destination.

    A frozen value: each pass that learns something returns a new one (`with_mention`, `replace`)."""

    grounding: GroundingContext
    choose: Chooser | None
    mentions: tuple[Mention, ...] = ()
    last_target: Grounding | None = None
    last_object: Grounding | None = None
    last_recipient: bool = False  # the last clause named a recipient: "get me ..."
    text_mentions: tuple[tuple[int, Mention], ...] = ()
    elided_noun: str | None = None  # for the group being read: the noun it may leave out
    # Objects the clause's earlier groups name, for "other" in a later one: "... and the other cup".
    clause_mentions: tuple[Mention, ...] = ()
    # Noun -> what it means in this command, from where a later clause puts it: "chill a cup, put it in
    # the coffee machine" (which takes only mugs): the cup is a mug.
    meant: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    # What an intent's goal is, for settling which of several candidates it makes sense for (None: no goal
    # layer to ask, and every candidate is kept).
    goals_of: GoalsOf | None = None
    # The household's preferences: of several candidates of a kind where one is meant, the preferred one.
    preferred: tuple[Preferred, ...] = ()

    def with_mention(self, *mentions: Mention) -> Discourse:
        """This discourse with `mentions` named last."""
        return replace(self, mentions=(*self.mentions, *mentions))
