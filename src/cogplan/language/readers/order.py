"""The readers that run before the passes, in the order they run, and `read_command`, which runs them, then the passes.

`READERS_IN_ORDER` is the one list. Each reader is given what is left of the command to read and
what the readers before it found (a `Draft`), and returns the draft it leaves and what it did (JSON
data, for `cogplan parse`), or ends the reading (a question answered, a statement noted, a shorthand).
With ``--nlu llm`` the language model reads the whole command first; when its goals fail the checks,
the rules read on, and a `reader_note` says why. With ``auto`` it is asked only when the rules refuse
the command as unparseable or naming an unknown object (`ASKED_KINDS`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Sequence

from cogplan.errors import CogplanError, ModelReaderFailed, UnparseableCommand, UsageError
from cogplan.language.readers import READERS
from cogplan.language.intent import Intent
from cogplan.language.passes.parse import ParsedCommand, parse_command
from cogplan.language.passes.trace import JsonValue, PassesSoFar
from cogplan.language.readers.clearing import read_clearing
from cogplan.language.readers.constraints import Constraints, split_constraints
from cogplan.language.readers.conditions import drop_used_clause, read_conditions
from cogplan.language.readers.corrections import apply_corrections
from cogplan.language.readers.habit_destinations import place_by_habit
from cogplan.language.readers.habits import Habit, acknowledgement, in_force, read_statements
from cogplan.language.readers.llm import ASKED_KINDS, read_with_model
from cogplan.language.readers.naming import NamedPlace, read_naming, with_names
from cogplan.language.readers.preferences import acknowledged, chosen_by_preference, mention_of, read_preference
from cogplan.language.readers.questions import Answer, looking_first, read_question
from cogplan.language.readers.reading import ReaderOutput, Reading
from cogplan.language.readers.shorthand import read_shorthand
from cogplan.language.records.discourse import Chooser, GoalsOf, Preferred
from cogplan.language.records.references import Mention
from cogplan.world import Scene, WorldState


@dataclass(frozen=True)
class Draft:
    """A command as the readers have read it so far: what is left to read, what they found, what each did."""

    command: str
    text: str  # what is left to read
    scene: Scene
    state: WorldState
    choose: Chooser | None
    mentions: tuple[Mention, ...]  # for "it": an earlier command's, then what the statements named
    habits: tuple[Habit, ...]
    places: tuple[NamedPlace, ...] = ()  # the names the household gives the room's things
    preferred: tuple[Preferred, ...] = ()  # the one of a kind the household prefers
    noted: tuple[Habit, ...] = ()
    told: tuple[NamedPlace | Preferred, ...] = ()  # a name or a preference the command stated
    constraints: Constraints | None = None
    reader_note: str | None = None
    ask_model: bool = False
    readers: tuple[ReaderOutput, ...] = ()
    done: Reading | None = None  # set by a reader that read the rest of the command
    first: tuple[tuple[Intent, ...], ...] = ()  # stages a reader read off the front ("take everything off …")
    notes: tuple[str, ...] = ()  # what a reader decided that the account says (where each thing went)
    look: bool = False  # a condition asked as a question: the robot may have to go and look first
    asked: str | None = None  # the question to answer once the robot has looked

    def finished(self, *, parsed: ParsedCommand | None = None, intents: Sequence[Sequence[Intent]] = (),
                 answer: Answer | None = None, named: Sequence[Mention] = ()) -> Reading:
        """The reading, with what the readers found and what is given."""
        return Reading(self.command, reader_note=self.reader_note, parsed=parsed,
                       intents=(*self.first, *(tuple(stage) for stage in intents)), answer=answer,
                       named=tuple(named),
                       constraints=self.constraints, habits=self.habits, noted=self.noted, readers=self.readers,
                       passes=parsed.explanation.passes if parsed is not None else (), notes=self.notes,
                       asked=self.asked, told=self.told, chosen=chosen_by_preference(parsed))


Reader = Callable[[Draft], "tuple[Draft, JsonValue] | None"]


def _by_model(draft: Draft) -> tuple[Draft, JsonValue] | None:
    """The language model's goal atoms for the whole command, when it is to be asked (None when it is not)."""
    if not draft.ask_model:
        return None
    try:
        atoms = read_with_model(draft.command, draft.scene, draft.state)
    except ModelReaderFailed as failure:
        note = f"the language model's goals were not used: {failure.message}"
        return replace(draft, reader_note=note, ask_model=False), {"not used": failure.message}
    done = Reading(draft.command, reader="llm", atoms=atoms, habits=draft.habits, readers=draft.readers)
    return replace(draft, done=done), {"goals": [[str(atom) for atom in stage] for stage in atoms]}


def _corrections(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "in the sink, no wait, on the table": each correction put in place of what it corrects."""
    from cogplan.language.words.verb_forms import domain_word_forms

    text, corrections = apply_corrections(draft.text, domain_word_forms(draft.scene.domain).verbs)
    shown = {"text": text, "corrections": [c.to_json() for c in corrections]} if text != draft.text else None
    return replace(draft, text=text), shown


def _household(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "the bowl is our fruit bowl", "I prefer the blue cup": noted; "the fruit bowl" after: the bowl (readers/naming.py)."""
    told = read_naming(draft.text, draft.scene, draft.state) or read_preference(draft.text, draft.scene, draft.state)
    if told is not None:
        draft = replace(draft, told=(told,))
        noted = Answer(draft.command, acknowledged(draft.told), ())
        return replace(draft, done=draft.finished(answer=noted, named=mention_of(told))), {"told": told.text}
    text, used = with_names(draft.text, draft.places, draft.scene, draft.state)
    shown = {"text": text, "named by the household": [place.text for place in used]} if used else None
    return replace(draft, text=text), shown


def _habits(draft: Draft) -> tuple[Draft, JsonValue]:
    """The habits the command states; a command that only states them is noted, with an acknowledgement."""
    said = read_statements(draft.text, draft.scene, draft.state, draft.mentions, draft.choose)
    draft = replace(draft, habits=in_force(draft.habits, said.stated), noted=said.stated)
    shown = {"stated": [habit.text for habit in said.stated], "rest": said.rest} if said.stated else None
    if not said.rest:  # only statements: noted, nothing to do
        noted = Answer(draft.command, acknowledgement(said.stated), ())
        return replace(draft, done=draft.finished(answer=noted, named=said.named)), shown
    return replace(draft, text=said.rest, mentions=(*draft.mentions, *said.named)), shown


def _habit_destinations(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "put the mug away", "where it goes": the habit's place written into the command."""
    placed = place_by_habit(draft.text, draft.scene, draft.state, draft.mentions, draft.habits, draft.choose)
    shown = {"text": placed.text, "habits": [habit.text for habit in placed.used]} if placed.text != draft.text else None
    return replace(draft, text=placed.text, choose=placed.choose), shown


def _addressee(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "Robot 2, bring me the apple": the other robots kept out of the plan (readers/addressee.py)."""
    from cogplan.language.readers.addressee import split_addressee

    text, constraints = split_addressee(draft.text, draft.scene)
    if constraints is None:
        return draft, None
    return replace(draft, text=text, constraints=constraints), constraints.to_json()


def _constraints(draft: Draft) -> tuple[Draft, JsonValue]:
    """What must not happen on the way ("but leave the red cup where it is"), split off the command."""
    text, constraints = split_constraints(draft.text, draft.scene, draft.state, draft.mentions)
    joined = constraints.joined(draft.constraints) if draft.constraints else constraints
    return replace(draft, text=text, constraints=joined or None), constraints.to_json() if constraints else None


def _conditions(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "make sure the fridge is closed" is "close the fridge"; "check whether it is open" is "is it open?"."""
    ordered = drop_used_clause(draft.text)
    found = read_conditions(ordered or draft.text, draft.scene.domain)
    if found is None:
        return (replace(draft, text=ordered), {"text": ordered, "as": "order"}) if ordered else (draft, None)
    text, kind = found
    return replace(draft, text=text, look=kind == "question"), {"text": text, "as": kind}


def _clearing(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "take everything off the coffee table": each thing there moved to where it belongs, one after another."""
    kept = draft.constraints.untouched if draft.constraints else ()
    cleared = read_clearing(draft.text, draft.scene, draft.state, draft.habits, kept)
    if cleared is None:
        return draft, None
    shown = {"moves": [str(intent) for intent in cleared.intents], "why": list(cleared.notes), "rest": cleared.rest}
    draft = replace(draft, text=cleared.rest, first=(*draft.first, cleared.intents), notes=(*draft.notes, *cleared.notes),
                    mentions=(*draft.mentions, *cleared.named))
    if not cleared.rest:
        return replace(draft, done=draft.finished(named=cleared.named)), shown
    return draft, shown


def _question(draft: Draft) -> tuple[Draft, JsonValue]:
    """A question about the world, answered from the state: nothing is to be done."""
    answer = read_question(draft.text, draft.scene, draft.state, draft.mentions)
    if answer is None:
        return draft, None
    looking = looking_first(draft.text, draft.scene, draft.state) if draft.look else None
    if looking is not None:  # "see if the apple is in the fridge", the fridge shut: open it, then answer
        return replace(draft, text=looking, asked=draft.text), {"look first": looking, "then ask": draft.text}
    return replace(draft, done=draft.finished(answer=answer)), answer.to_json()


def _shorthand(draft: Draft) -> tuple[Draft, JsonValue]:
    """ "put it down": what is held goes where the robot is."""
    put_down = read_shorthand(draft.text, draft.scene, draft.state, draft.mentions)
    if put_down is None:
        return draft, None
    intents, named = put_down
    shown = {"intents": [[str(intent) for intent in stage] for stage in intents]}
    return replace(draft, done=draft.finished(intents=intents, named=named)), shown


READERS_IN_ORDER: tuple[tuple[str, Reader], ...] = (
    ("model", _by_model),  # with --nlu llm, first; with auto, once the rules refuse (read_command)
    ("corrections", _corrections),  # readers/corrections.py
    ("addressee", _addressee),  # readers/addressee.py
    ("household", _household),  # readers/naming.py, readers/preferences.py
    ("habits", _habits),  # readers/habits.py
    ("habit destinations", _habit_destinations),  # readers/habit_destinations.py
    ("constraints", _constraints),  # readers/constraints.py
    ("conditions", _conditions),  # readers/conditions.py
    ("clearing", _clearing),  # readers/clearing.py
    ("question", _question),  # readers/questions.py
    ("shorthand", _shorthand),  # readers/shorthand.py
)


EMPTY_COMMAND = "the command is empty: say what the robot should do"


def read_command(
    command: str,
    scene: Scene,
    state: WorldState | None = None,
    *,
    goals_of: GoalsOf,
    choose: Chooser | None = None,
    mentions: Sequence[Mention] = (),
    habits: Sequence[Habit] = (),
    places: Sequence[NamedPlace] = (),
    preferred: Sequence[Preferred] = (),
    nlu: str = "spacy",
) -> Reading:
    """Read `command` with the readers in order, then the passes (`parse_command`) over what they leave.

    `mentions` are an earlier command's, for "it"; `habits` the household's habits said before (the
    reading carries those in force after it); `places` the names it gives the room's things, `preferred`
    the one of a kind it prefers (the reading carries what the command `told` of either); `goals_of` what goal atoms an intent asks for (the goal
    layer's), for settling which of several candidates is meant; `nlu` who reads: ``spacy`` the
    rules, ``llm`` the language model first, ``auto`` the model for what the rules refuse. An error
    raised on the way carries the reading so far (its `reading`: the readers and passes up to it).
    """
    if nlu not in READERS:
        raise UsageError(f"--nlu takes {', '.join(READERS)}, not {nlu!r}")
    if not command.strip():  # no reader may take silence for a habit, a question or a goal
        raise UnparseableCommand(EMPTY_COMMAND)
    draft = Draft(command, command, scene, state or scene.initial_state, choose, tuple(mentions), tuple(habits),
                  tuple(places), tuple(preferred), ask_model=nlu == "llm")
    running: str | None = None
    try:
        for running, reader in READERS_IN_ORDER:
            draft = _record(draft, running, reader(draft))
            if draft.done is not None:
                return draft.done
        running = None
        parsed = parse_command(draft.text, scene, draft.state, choose=draft.choose, mentions=draft.mentions,
                               goals_of=goals_of, preferred=draft.preferred)
        return draft.finished(parsed=parsed, intents=parsed.stages)
    except CogplanError as refusal:
        if nlu == "auto" and refusal.kind in ASKED_KINDS:
            asked = _record(draft, "model", _by_model(replace(draft, habits=tuple(habits), ask_model=True)))
            if asked.done is not None:
                return asked.done
            draft = replace(draft, reader_note=asked.reader_note, readers=asked.readers)
        refusal.reading = _so_far(draft, refusal, running)
        raise


def _record(draft: Draft, name: str, found: tuple[Draft, JsonValue] | None) -> Draft:
    """The draft a reader left, with what it did recorded; a reading it finished, with every record."""
    if found is None:
        return draft
    after, shown = found
    after = replace(after, readers=(*after.readers, ReaderOutput(name, shown)))
    return replace(after, done=replace(after.done, readers=after.readers)) if after.done is not None else after


def _so_far(draft: Draft, refusal: CogplanError, running: str | None) -> Reading:
    """What was read when `refusal` stopped the reading: the readers (the one that refused with its error), the passes."""
    readers = draft.readers if running is None else (*draft.readers, ReaderOutput(running, {"error": refusal.message}))
    passes = refusal.reading.passes if isinstance(refusal.reading, PassesSoFar) else ()
    return Reading(draft.command, reader_note=draft.reader_note, readers=readers, passes=passes)
