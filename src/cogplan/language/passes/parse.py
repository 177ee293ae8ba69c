"""`parse_command`: a plain-English command to ordered stages of grounded intents, with the reasons.

It runs the passes in their order (order.py; docs/language.md): the command passes once, then each
clause's passes, threading the discourse from clause to clause; after the clauses, what a place does
to something put there and moved on (what_places_do.py). It records what each pass gave (trace.py);
a refusal carries the passes up to the one that refused (`PassesSoFar`, as the error's `reading`).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.language.intent import Intent
from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.order import (
    COMMAND_PASSES,
    mentions_in_text,
    pass_outputs,
    passes_before_error,
    read_clause_or_refusal,
)
from cogplan.language.passes.readings import ClauseReading, ClauseRefusal, ParseSoFar
from cogplan.language.passes.trace import PassOutput, PassesSoFar, describe_passes
from cogplan.language.passes.what_places_do import with_what_places_do
from cogplan.language.records.discourse import Chooser, Discourse, FrameRecord, GoalsOf, PhraseRecord, Preferred
from cogplan.language.records.references import GroundingContext, Mention
from cogplan.language.words.scene_keys import scene_value
from cogplan.language.words.senses import PLACE_KINDS
from cogplan.world import Scene, WorldState


@dataclass(frozen=True)
class TokenRecord:
    """One token as the pipeline read it; `filler` marks politeness the parser skipped."""

    text: str
    lemma: str
    pos: str
    dep: str
    filler: bool = False


@dataclass(frozen=True)
class Explanation:
    """Why the command parsed as it did: tokens, verb frames, grounded phrases, ordering notes."""

    tokens: tuple[TokenRecord, ...]
    frames: tuple[FrameRecord, ...]
    phrases: tuple[PhraseRecord, ...]
    notes: tuple[str, ...] = ()
    # What each pass gave, in the order they ran (order.PASSES): where a reading went wrong.
    passes: tuple[PassOutput, ...] = ()


@dataclass(frozen=True)
class ParsedCommand:
    """A command's intents in the order the user wants them: one stage per clause."""

    text: str
    stages: tuple[tuple[Intent, ...], ...]
    explanation: Explanation
    # What the command named, in order, for pronouns in the next command: "now put it on the table".
    mentions: tuple[Mention, ...] = ()

    def to_json(self) -> dict:
        return {
            "text": self.text,
            "stages": [[asdict(intent) for intent in stage] for stage in self.stages],
            "explanation": {
                "tokens": [asdict(t) for t in self.explanation.tokens],
                "frames": [asdict(f) for f in self.explanation.frames],
                "noun_phrases": [asdict(p) for p in self.explanation.phrases],
                "notes": list(self.explanation.notes),
            },
            "passes": [found.to_json() for found in self.explanation.passes],
        }

    def describe(self, before_passes: Sequence[str] = ()) -> str:
        """The parse as text; `before_passes` are lines to show before the passes (what the readers did)."""
        lines = [f"command: {self.text}"]
        for number, stage in enumerate(self.stages, 1):
            lines.append(f"stage {number}: " + "; ".join(str(intent) for intent in stage))
        lines.append("tokens: " + " ".join(
            f"{t.text}/{t.pos}/{t.dep}" + ("(skipped)" if t.filler else "") for t in self.explanation.tokens
        ))
        for frame in self.explanation.frames:
            inherited = " (verb repeated from before)" if frame.inherited_verb else ""
            lines.append(f"verb '{frame.verb}' [{frame.sense}, {frame.order}]{inherited}: {', '.join(frame.intents)}")
        for phrase in self.explanation.phrases:
            lines.append(f"  {phrase.role} '{phrase.text}' -> {', '.join(phrase.names)}: {phrase.why}")
        lines.extend(f"note: {note}" for note in self.explanation.notes)
        lines.extend(before_passes)
        if self.explanation.passes:
            lines.append(describe_passes(self.explanation.passes))
        return "\n".join(lines)


def _first_word(clause: Clause) -> int:
    return min((w.i for group in clause.groups for w in group), default=0)


def parse_command(
    text: str,
    scene: Scene,
    state: WorldState | None = None,
    choose: Chooser | None = None,
    mentions: Sequence[Mention] = (),
    *,
    goals_of: GoalsOf,
    preferred: Sequence[Preferred] = (),
) -> ParsedCommand:
    """Parse and ground `text` against `scene` (relations against `state`, default the initial one).

    `mentions` are what earlier commands named (their ParsedCommand.mentions), for pronouns.
    `goals_of` says what goal atoms an intent asks for (the goal layer's `intent_to_atoms`, raising
    for an intent that makes no sense): of several candidates, an intent keeps those its goal makes
    sense for and does not hold for yet ("rinse the cup": the one not clean).

    Raises UnparseableCommand, UnknownObject, AmbiguousReference (unless `choose` picks one) or
    InvalidGoal, its `reading` the passes up to the one that refused; `choose(question, names,
    descriptions)` is asked when a phrase fits several objects, unless the household `preferred` one of them.
    """
    parsed = _parse(text, scene, state, choose, mentions, {}, goals_of, tuple(preferred))
    meant = _meant_by_where_it_goes(parsed.stages, scene)
    return _parse(text, scene, state, choose, mentions, meant, goals_of, tuple(preferred)) if meant else parsed


def _parse(
    text: str,
    scene: Scene,
    state: WorldState | None,
    choose: Chooser | None,
    mentions: Sequence[Mention],
    meant: dict[str, tuple[str, ...]],
    goals_of: GoalsOf,
    preferred: tuple[Preferred, ...] = (),
) -> ParsedCommand:
    state = scene.initial_state if state is None else state
    parse = ParseSoFar(text, scene)
    for step in COMMAND_PASSES:
        try:
            parse = step.run(parse)
        except CogplanError as error:
            error.reading = PassesSoFar(passes_before_error(parse, step.name, error))
            raise
    command, clauses = parse.command, parse.clauses
    assert command is not None
    context = Discourse(GroundingContext(command, scene, state), choose, mentions=tuple(mentions), meant=meant,
                        goals_of=goals_of, preferred=preferred)
    if len(clauses) > 1 and parse.notes:  # clauses were reordered: a pronoun may point back in the text
        context = replace(context, text_mentions=mentions_in_text(sorted(clauses, key=_first_word), context))
    stages: list[tuple[Intent, ...]] = []
    readings: list[ClauseReading] = []
    together = False  # "turn on the lamp while holding the book": both hold at once, in one stage
    for clause in clauses:
        found = read_clause_or_refusal(clause, context)
        if isinstance(found, ClauseRefusal):
            done = replace(parse, readings=(*readings, found.partial), stages=tuple(stages))
            found.error.reading = PassesSoFar(passes_before_error(done, found.failed_pass, found.error, len(readings) + 1))
            raise found.error
        reading, context = found
        readings.append(reading)
        intents = list(dict.fromkeys(reading.intents))
        if intents and (together or clause.marker == "while") and stages and clause is not clauses[0]:
            stages[-1] = tuple(dict.fromkeys((*stages[-1], *intents)))
            together = False
            continue
        together = clause.marker == "while" and clause is clauses[0]
        if clause.sense.kind in PLACE_KINDS and len(intents) > 1:
            stages.extend((intent,) for intent in intents)  # "go to the kitchen and the living room": one after the other
        elif intents and (not stages or set(stages[-1]) != set(intents)):
            stages.append(tuple(intents))  # a stage repeating the one before adds nothing: "where is the ball? find it"
    stages = with_what_places_do(stages, scene)
    parse = replace(parse, readings=tuple(readings), stages=tuple(stages))
    tokens = tuple(TokenRecord(w.text, w.lemma, w.pos, w.dep, w.i in command.fillers) for w in command.words)
    frames = tuple(reading.frame for reading in readings)
    phrases = tuple(phrase for reading in readings for phrase in reading.phrases)
    explanation = Explanation(tokens, frames, phrases, parse.notes, pass_outputs(parse))
    return ParsedCommand(text, tuple(stages), explanation, tuple(context.mentions))


def _meant_by_where_it_goes(stages: Sequence[tuple[Intent, ...]], scene: Scene) -> dict[str, tuple[str, ...]]:
    """ "chill a cup and put it in the coffee machine": a place its scene says takes only some things
    (mugs) says which things a word that names them ("cup") meant from the start, when what it was read
    as is none of them. Noun -> the things it means."""
    meant: dict[str, tuple[str, ...]] = {}
    for intent in (intent for stage in stages for intent in stage):
        things = intent.any_of or ((intent.obj,) if intent.obj else ())
        if intent.target is None or not things or intent.target not in scene.objects:
            continue
        taken = tuple(n for n in scene_value(scene, intent.target, "takes", ()) if n in scene.objects)
        nouns = {scene.object(n).noun for n in things if n in scene.objects}
        if (taken and not set(things) & set(taken) and len(nouns) == 1
                and (noun := nouns.pop()) in scene_value(scene, intent.target, "takes_words", ())):
            meant[noun] = tuple(n for n in taken if scene.object(n).noun == noun) or taken  # those of its noun
    return meant
