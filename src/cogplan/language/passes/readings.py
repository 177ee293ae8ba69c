"""What the passes hand on: a group's candidate readings, a clause's reading, and the parse so far.

The frame pass proposes, for each coordinated group of a clause's words, the ways its words can be
read (`Candidate`s); the ground, places and vessels passes each fill in what they make of every
candidate; then one is kept (choice.py). All of them are frozen values: a pass returns new ones.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.language.intent import Intent
from cogplan.language.passes.clauses import Clause
from cogplan.language.records.annotated import AnnotatedCommand, Word
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import FrameRecord, PhraseRecord
from cogplan.language.records.references import Grounding
from cogplan.language.words.senses import VerbSense
from cogplan.world import Scene

# How a candidate reads its group's words (the frame pass says which):
OBJECT = "object"  # an object, no place said: "throw away the can"
SPLIT = "split"  # an object, then where it goes after a preposition: "the cup | on | the table"
ANOTHER = "another"  # "move the phones from one table to another"
SOUGHT = "sought"  # what a find verb looks for
DESTINATION = "destination"  # a place only: "go to the sofa"
ACT_AT = "act at"  # an act's object and where or with what it is done: "heat the egg | in | the microwave"
ACT = "act"  # an act's object alone, with what is held meanwhile
# Readings that win outright when their passes find them sound, in the order proposed; the others compete by score.
DECISIVE = frozenset({ANOTHER, ACT_AT})


@dataclass(frozen=True)
class Candidate:
    """One way to read a group's words, as the frame pass proposed it, and what each pass after it made of it.

    `object_words` and `target_words` are the words the reading takes to name the object and the
    destination (for an act, what it is done with or in); `preposition` is the one the words split
    at, `relation` what it means. `held` are the words a vessel is said to hold ("a mug with a fork
    in it"), for the vessels pass. The ground, places and vessels passes each leave their arguments
    (`grounded`, `placed`, `carried`); `scored` is what the choice compares; `sound` is false when a
    pass found a decisive reading does not hold. `back` is where the object was, for a reading that
    keeps no place although its words say "back" (places), `narrowed` an act's "it" as the last thing
    mentioned that the act can be done to (ground): both are applied only to the reading kept.
    """

    reading: str
    object_words: tuple[Word, ...] = ()
    target_words: tuple[Word, ...] = ()
    preposition: tuple[str, ...] = ()
    relation: str | None = None
    phrase: str = ""  # the words of "from one table to another", for the destination they name
    held: tuple[Word, ...] = ()
    held_relation: str | None = None
    grounded: Arguments | None = None
    placed: Arguments | None = None
    carried: Arguments | None = None
    scored: Arguments | None = None
    sound: bool = True
    goes_back: bool = False
    back: Grounding | None = None
    narrowed: Grounding | None = None

    @property
    def decisive(self) -> bool:
        return self.reading in DECISIVE

    @property
    def args(self) -> Arguments:
        """What the passes so far made of it."""
        latest = self.carried or self.placed or self.grounded
        assert latest is not None, "the ground pass fills in every candidate"
        return latest


@dataclass(frozen=True)
class GroupReading:
    """One coordinated group of a clause's words through the group passes: its candidates, then the one kept.

    `sense` is the verb's, or for a verb that only shares its object ("slice and heat the tomato")
    the other verb's (`only_object`). The frame pass sets `words` (as it reads them), `states` (what
    the words ask of the object: "a bowl of water"), `says_back` and the candidates.
    """

    said: tuple[Word, ...]
    sense: VerbSense
    only_object: bool = False
    words: tuple[Word, ...] = ()
    recipient: bool = False
    states: tuple[str, ...] = ()
    says_back: bool = False
    candidates: tuple[Candidate, ...] = ()
    kept: Candidate | None = None
    arguments: Arguments | None = None  # the kept reading's, with what was left for it applied

    def with_candidates(self, candidates: Sequence[Candidate]) -> GroupReading:
        return replace(self, candidates=tuple(candidates))


@dataclass(frozen=True)
class ClauseReading:
    """One clause through the passes: each group as read (the reading kept), as shared, and the intents emitted."""

    clause: Clause
    groups: tuple[GroupReading, ...] = ()
    shared: tuple[Arguments, ...] = ()  # after coordinated groups shared what they leave out
    intents: tuple[Intent, ...] = ()
    phrases: tuple[PhraseRecord, ...] = ()

    @property
    def read(self) -> tuple[Arguments, ...]:
        """Each group's arguments as the group passes left them (grounded, places and vessels resolved)."""
        return tuple(group.arguments for group in self.groups if group.arguments is not None)

    @property
    def frame(self) -> FrameRecord:
        clause = self.clause
        return FrameRecord(
            verb=clause.verb_text,
            sense=f"{' '.join(clause.sense.words)} -> {clause.sense.intent}",
            order=clause.marker,
            intents=tuple(str(i) for i in self.intents),
            inherited_verb=clause.inherited_verb,
        )


@dataclass(frozen=True)
class ClauseRefusal:
    """Where a clause's passes refused it: the pass, what the clause's passes gave up to it, and the error."""

    failed_pass: str
    partial: ClauseReading
    error: CogplanError


@dataclass(frozen=True)
class ParseSoFar:
    """What the passes have found of a command: its words, its clauses in order, each clause's reading, the stages."""

    text: str
    scene: Scene
    command: AnnotatedCommand | None = None
    clauses: tuple[Clause, ...] = ()
    notes: tuple[str, ...] = ()
    readings: tuple[ClauseReading, ...] = ()
    stages: tuple[tuple[Intent, ...], ...] = ()
