"""`understand`: a command read by the language layer and turned into goal stages, as an `Understanding`."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Callable, Sequence

from cogplan.errors import CogplanError, ModelReaderFailed, UsageError
from cogplan.goals import GoalStages, intents_to_goals
from cogplan.world import Scene, WorldState

if TYPE_CHECKING:
    from cogplan.language.constraints import Constraints
    from cogplan.language.habits import Habit
    from cogplan.language.parse import ParsedCommand
    from cogplan.language.questions import Answer
    from cogplan.language.references import Mention

# choose(question, names, descriptions) -> the name picked, for a phrase that fits several objects
Chooser = Callable[[str, Sequence[str], Sequence[str]], str]


@dataclass(frozen=True)
class Understanding:
    """A command as cogplan understood it: what the readers found and the goal stages it yields."""

    command: str
    parsed: ParsedCommand | None  # None when no parse was needed (a question, a shorthand) or the model read it
    goals: GoalStages
    reader: str = "spacy"  # which reader produced the goals: "spacy" (the rules) or "llm"
    reader_note: str | None = None  # why the model's goals were not taken, when it was asked
    answer: Answer | None = None  # a question, answered: nothing is to be done
    named: tuple[Mention, ...] = ()  # what a reading without a parse named, for "it" next
    constraints: Constraints | None = None  # what no plan may do on the way
    habits: tuple[Habit, ...] = ()  # the household's habits in force after this command
    noted: tuple[Habit, ...] = ()  # the habits this command stated

    @property
    def mentions(self) -> tuple[Mention, ...]:
        """What this command named, for "it" in the next one (a session's)."""
        if self.named:
            return self.named
        if self.answer is not None:
            from cogplan.language.references import Mention

            return (Mention(self.answer.about, len(self.answer.about) > 1, "object"),) if self.answer.about else ()
        if self.parsed is not None:
            return tuple(self.parsed.mentions)
        from cogplan.language.llm import mentions_in_goals

        return mentions_in_goals(self.goals)

    def reader_fields(self) -> dict:
        """What the JSON output says of the reader."""
        return {"reader": self.reader, **({"reader_note": self.reader_note} if self.reader_note else {})}


def understand(
    command: str, scene: Scene, state: WorldState | None = None, choose: Chooser | None = None, mentions: Sequence = (),
    nlu: str = "spacy", habits: Sequence = (),
) -> Understanding:
    """Parse and ground a command, then turn it into goal stages; `mentions` are an earlier command's, for "it";
    `habits` the household's habits said before (the understanding carries those in force after it).

    `nlu` names the reader: ``spacy`` the rules; ``llm`` the language model first, the rules when its
    goals fail the checks; ``auto`` the model only for a command the rules refuse as unparseable or
    naming an unknown object. Whenever the model's goals are not taken, the rules' answer (or
    error) stands, with a `reader_note` saying why.
    """
    from cogplan.language.llm import ASKED_KINDS, READERS, read_with_model

    if nlu not in READERS:
        raise UsageError(f"--nlu takes {', '.join(READERS)}, not {nlu!r}")
    state = state or scene.initial_state
    note = None
    if nlu == "llm":
        try:
            return Understanding(command, None, read_with_model(command, scene, state), reader="llm",
                                 habits=tuple(habits))
        except ModelReaderFailed as failure:
            note = f"the language model's goals were not used: {failure.message}"
    try:
        return replace(_read_by_rules(command, scene, state, choose, mentions, habits), reader_note=note)
    except CogplanError as refusal:
        if nlu == "auto" and refusal.kind in ASKED_KINDS:
            try:
                return Understanding(command, None, read_with_model(command, scene, state), reader="llm",
                                     habits=tuple(habits))
            except ModelReaderFailed as failure:
                note = f"the language model's goals were not used: {failure.message}"
        refusal.reader_note = note
        raise


def _read_by_rules(command: str, scene: Scene, state: WorldState, choose: Chooser | None,
                   mentions: Sequence, habits: Sequence = ()) -> Understanding:
    from cogplan.language.constraints import check_goals, split_constraints
    from cogplan.language.habit_places import place_by_habit
    from cogplan.language.habits import in_force, read_statements

    said = read_statements(command, scene, state, mentions, choose)
    habits = in_force(habits, said.stated)
    if not said.rest:  # only statements: noted, nothing to do
        from cogplan.language.habits import acknowledgement
        from cogplan.language.questions import Answer

        noted = Answer(command, acknowledgement(said.stated), ())
        return Understanding(command, None, GoalStages((), scene), answer=noted, named=said.named, habits=habits,
                             noted=said.stated)
    mentions = (*mentions, *said.named)
    placed = place_by_habit(said.rest, scene, state, mentions, habits, choose)
    text, constraints = split_constraints(placed.text, scene, state, mentions)
    understanding = replace(_read_the_rest(command, text, scene, state, placed.choose, mentions),
                            habits=habits, noted=said.stated)
    if not constraints:
        return understanding
    check_goals(constraints, [goal for stage in understanding.goals.stages for goal in stage])
    return replace(understanding, constraints=constraints)


def _read_the_rest(command: str, text: str, scene: Scene, state: WorldState, choose: Chooser | None,
                   mentions: Sequence) -> Understanding:
    from cogplan.language import parse_command
    from cogplan.language.questions import read_question
    from cogplan.language.shorthand import read_shorthand

    answer = read_question(text, scene, state, mentions)
    if answer is not None:
        return Understanding(command, None, GoalStages((), scene), answer=answer)
    put_down = read_shorthand(text, scene, state, mentions)
    if put_down is not None:
        goals, named = put_down
        return Understanding(command, None, goals, named=named)

    parsed = parse_command(text, scene, state, choose=choose, mentions=mentions)
    return Understanding(command, parsed, intents_to_goals(parsed.stages, scene))
