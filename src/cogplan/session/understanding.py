"""`understand`: a command read by the language layer and turned into goal stages, as an `Understanding`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Sequence

from cogplan.errors import CogplanError
from cogplan.goals import GoalStages, intent_to_atoms, intents_to_goals
from cogplan.world import Scene, WorldState

if TYPE_CHECKING:
    from cogplan.language import ParsedCommand, Reading
    from cogplan.language.readers.constraints import Constraints
    from cogplan.language.readers.habits import Habit
    from cogplan.language.readers.questions import Answer
    from cogplan.language.records.references import Mention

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
    reading: Reading | None = None  # what the readers and the passes found, and what each did (cogplan parse)

    @property
    def mentions(self) -> tuple[Mention, ...]:
        """What this command named, for "it" in the next one (a session's)."""
        return self.reading.mentions if self.reading is not None else ()

    def robots(self, scene: Scene) -> tuple[str, ...] | None:
        """The robots that may do the work: those the command does not keep out ("robot 2, …" keeps out
        the others); None with one robot."""
        if not scene.robots:
            return None
        kept_out = set(self.constraints.untouched) if self.constraints else set()
        return tuple(robot for robot in scene.robots if robot not in kept_out)

    def reader_fields(self) -> dict:
        """What the JSON output says of the reader."""
        return {"reader": self.reader, **({"reader_note": self.reader_note} if self.reader_note else {})}


def understand(
    command: str, scene: Scene, state: WorldState | None = None, choose: Chooser | None = None, mentions: Sequence = (),
    nlu: str = "spacy", habits: Sequence = (), places: Sequence = (), preferred: Sequence = (),
) -> Understanding:
    """Read a command (the language layer's `read_command`), then make goal stages of what was read;
    `mentions` are an earlier command's, for "it"; `habits` the household's habits said before (the
    understanding carries those in force after it), `places` the names it gave things, `preferred` the
    one of each kind it prefers (what the command told of those is its reading's `told`).

    `nlu` names the reader: ``spacy`` the rules; ``llm`` the language model first, the rules when its
    goals fail the checks; ``auto`` the model only for a command the rules refuse as unparseable or
    naming an unknown object. Whenever the model's goals are not taken, the rules' answer (or
    error) stands, with a `reader_note` saying why. An error carries what was read (its `reading`).
    """
    from cogplan.language import read_command
    from cogplan.language.readers.constraints import check_goals

    reading = read_command(command, scene, state, goals_of=lambda intent: intent_to_atoms(intent, scene),
                           choose=choose, mentions=mentions, habits=habits, places=places,
                           preferred=preferred, nlu=nlu)
    try:
        goals = GoalStages(reading.atoms, scene) if reading.atoms is not None else intents_to_goals(reading.intents, scene)
        if scene.robots:  # "(holding apple)": any robot the command lets act may hold it
            from cogplan.goals.robots import robot_goals

            kept_out = set(reading.constraints.untouched) if reading.constraints else set()
            robots = [robot for robot in scene.robots if robot not in kept_out]
            goals = GoalStages(tuple(tuple(robot_goals(stage, scene, robots)) for stage in goals.stages), scene)
        if reading.constraints:
            check_goals(reading.constraints, [goal for stage in goals.stages for goal in stage])
    except CogplanError as refusal:
        refusal.reading = refusal.reading or reading
        raise
    return Understanding(command, reading.parsed, goals, reading.reader, reading.reader_note, reading.answer,
                         reading.named, reading.constraints, reading.habits, reading.noted, reading)
