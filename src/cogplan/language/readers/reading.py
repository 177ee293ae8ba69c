"""`Reading`: what the readers and the passes found in one command, and what each reader did, for `cogplan parse`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from cogplan.language.intent import Intent
from cogplan.language.passes.parse import ParsedCommand
from cogplan.language.passes.trace import JsonValue, PassOutput, describe_passes
from cogplan.language.readers.constraints import Constraints
from cogplan.language.readers.habits import Habit
from cogplan.language.readers.llm import mentions_in_goals
from cogplan.language.readers.questions import Answer
from cogplan.language.records.references import Mention
from cogplan.world import Goal


@dataclass(frozen=True)
class ReaderOutput:
    """One reader and what it did (JSON data): what it found, or None when the command held nothing for it."""

    reader: str
    output: JsonValue

    def to_json(self) -> dict:
        return {"reader": self.reader, "output": self.output}


@dataclass(frozen=True)
class Reading:
    """A command as the language layer read it: who read it, and what each reader and the passes found.

    `intents` are the stages of intents, from the parse or a shorthand (none for an answer or a
    statement); `atoms` the stages of goal atoms, only when the language model read the command
    (`reader` "llm"), and then `intents` is empty. The goal layer makes the goal stages from one or
    the other. `reader_note` says why the model's goals were not used, when it was asked; `named`
    what a reading without a parse named, for "it" next (a shorthand's place, then its things);
    `habits` the household's habits in force after the command, `noted` those it stated; `readers`
    what each reader did, in order, and `passes` what each pass gave (up to the one that refused,
    in a reading an error carries); `notes` what a reader decided that the account says (where a
    clearing put each thing, and why).
    """

    command: str
    reader: str = "spacy"
    reader_note: str | None = None
    parsed: ParsedCommand | None = None
    intents: tuple[tuple[Intent, ...], ...] = ()
    atoms: tuple[tuple[Goal, ...], ...] | None = None
    answer: Answer | None = None
    named: tuple[Mention, ...] = ()
    constraints: Constraints | None = None
    habits: tuple[Habit, ...] = ()
    noted: tuple[Habit, ...] = ()
    readers: tuple[ReaderOutput, ...] = ()
    passes: tuple[PassOutput, ...] = ()
    notes: tuple[str, ...] = ()  # what a reader decided for the account to say ("the pen to the table, …")
    asked: str | None = None  # a question answered once the goals, going to look, are reached
    told: tuple = ()  # a name the household gave a thing or a preference it stated (naming.NamedPlace, Preferred)
    chosen: tuple[str, ...] = ()  # why a preference chose a thing: "the blue cup: your preferred cup"

    @property
    def mentions(self) -> tuple[Mention, ...]:
        """What this command named, for "it" in the next one (a session's)."""
        if self.named:
            return self.named
        if self.answer is not None:
            about = self.answer.about
            return (Mention(about, len(about) > 1, "object"),) if about else ()
        if self.parsed is not None:
            return tuple(self.parsed.mentions)
        return mentions_in_goals(self.atoms or ())

    def trace_json(self) -> dict:
        """What each reader did, then what each pass gave."""
        return {"readers": [found.to_json() for found in self.readers], "passes": [found.to_json() for found in self.passes]}

    def describe_trace(self) -> str:
        """The readers, then the passes, as text."""
        return "\n".join(line for line in (describe_readings(self.readers), describe_passes(self.passes)) if line)

    def to_json(self) -> dict:
        """`cogplan parse --json`'s account of the reading: the parse's stages and explanation, the readers, the passes."""
        parsed = self.parsed.to_json() if self.parsed is not None else {"text": self.command, "stages": [], "explanation": None}
        return {**{key: value for key, value in parsed.items() if key != "passes"}, **self.trace_json()}

    def describe(self) -> str:
        """`cogplan parse`'s account of the reading as text (a question's answer aside)."""
        readers = describe_readings(self.readers).splitlines()
        if self.parsed is not None:
            return self.parsed.describe(before_passes=readers)
        said = ("read by the language model" if self.reader == "llm"
                else "read as clearing a place: each thing there moved where it belongs" if self.notes
                else "read as a put-down shorthand: what is held goes where the robot is")
        return "\n".join([f"command: {self.command}", said, *readers])


def describe_readings(readers: Sequence[ReaderOutput]) -> str:
    """What each reader did as text, one line each: "reader 2 habit destinations: put the mug in cabinet_1"."""
    return "\n".join(f"reader {number} {found.reader}: {_said(found.output)}" for number, found in enumerate(readers, 1))


def _said(output: JsonValue) -> str:
    if output is None or output == [] or output == {}:
        return "-"
    if isinstance(output, dict):
        return "; ".join(f"{key} {_said(value)}" for key, value in output.items() if value not in (None, [], {}, ""))
    if isinstance(output, list):
        return ", ".join(_said(item) for item in output)
    return str(output)
