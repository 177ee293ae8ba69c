"""The passes in the order they run, each a name, the function and what it shows; and running them over a clause.

`PASSES` is the one list: the order, `PASS_ORDER` and the trace (`pass_outputs`) all derive from it.
The command passes run once (normalise the words, split and order the clauses); then, for each
clause, the group passes run on each coordinated group of its words in turn (a group's reading names
what a later "the other one" leaves out), a reading is kept for each group (choice.py), and the
clause passes run on the clause (share across coordination, emit intents). The discourse is a frozen
value: each pass is given one and the clause returns the one it leaves.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Generic, Sequence, TypeVar

from cogplan.errors import CogplanError
from cogplan.language.passes import trace
from cogplan.language.passes.choice import keep_reading
from cogplan.language.passes.clauses import Clause, split_clauses
from cogplan.language.passes.frames import propose_readings
from cogplan.language.passes.ground import ground_readings
from cogplan.language.passes.intents import emit_intents
from cogplan.language.passes.normalise import annotate_command
from cogplan.language.passes.places import resolve_places
from cogplan.language.passes.readings import ClauseReading, ClauseRefusal, GroupReading, ParseSoFar
from cogplan.language.passes.sharing import nearby_noun, says_which_side, share_coordinated
from cogplan.language.passes.trace import JsonValue, PassOutput, refusal_entry
from cogplan.language.passes.vessels import infer_vessels, with_contents_joined
from cogplan.language.records.annotated import says_relation
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Mention
from cogplan.language.words.function_words import CORRELATIVES
from cogplan.language.words.senses import sense_by_its_light

Run = TypeVar("Run")
CommandPass = Callable[[ParseSoFar], ParseSoFar]
GroupPass = Callable[[GroupReading, Discourse], GroupReading]
ClausePass = Callable[[ClauseReading, Discourse], "tuple[ClauseReading, Discourse]"]


@dataclass(frozen=True)
class Pass(Generic[Run]):
    """One pass: its name, the function that runs it, and its view of the parse for `cogplan parse`."""

    name: str
    run: Run
    shown: Callable[[ParseSoFar], JsonValue]


def _normalise(parse: ParseSoFar) -> ParseSoFar:
    return replace(parse, command=annotate_command(parse.text, parse.scene))


def _order_clauses(parse: ParseSoFar) -> ParseSoFar:
    assert parse.command is not None
    clauses, notes = split_clauses(parse.command)
    return replace(parse, clauses=tuple(clauses), notes=tuple(notes))


def _share(reading: ClauseReading, context: Discourse) -> tuple[ClauseReading, Discourse]:
    return replace(reading, shared=share_coordinated(reading.clause, reading.read, context)), context


def _emit(reading: ClauseReading, context: Discourse) -> tuple[ClauseReading, Discourse]:
    intents, records, context = emit_intents(reading.clause, reading.shared, context)
    return replace(reading, intents=tuple(intents), phrases=tuple(records)), context


COMMAND_PASSES: tuple[Pass[CommandPass], ...] = (
    Pass("normalise", _normalise, trace.normalised),  # words and misspellings put right, tagged (normalise.py)
    Pass("clauses", _order_clauses, trace.ordered_clauses),  # split into clauses, in execution order (clauses.py)
)
GROUP_PASSES: tuple[Pass[GroupPass], ...] = (
    Pass("frames", propose_readings, trace.frames),  # the ways a group's words can be read (frames.py, acts.py)
    Pass("ground", ground_readings, trace.grounded),  # each reading's phrases grounded (ground.py)
    Pass("places", resolve_places, trace.placed),  # its destination by the place rules (places.py)
    Pass("vessels", infer_vessels, trace.carried),  # vessels and their contents (vessels.py); then one is kept
)
CLAUSE_PASSES: tuple[Pass[ClausePass], ...] = (
    Pass("share", _share, trace.shared),  # what coordinated groups leave out, shared (sharing.py)
    Pass("intents", _emit, trace.staged),  # the domain's intents, each phrase settled (intents.py, settling.py)
)
PASSES: tuple[Pass, ...] = (*COMMAND_PASSES, *GROUP_PASSES, *CLAUSE_PASSES)
PASS_ORDER = tuple(step.name for step in PASSES)


def pass_outputs(parse: ParseSoFar, before: str | None = None) -> tuple[PassOutput, ...]:
    """Every pass's view of `parse`, in order; with `before`, only those of the passes that ran before it."""
    steps = PASSES[: PASS_ORDER.index(before)] if before is not None else PASSES
    return tuple(PassOutput(step.name, step.shown(parse)) for step in steps)


def passes_before_error(parse: ParseSoFar, failed: str, error: Exception, clause: int | None = None) -> tuple[PassOutput, ...]:
    """The passes up to `failed` (their view of what was read before the error), then the error it raised."""
    return (*pass_outputs(parse, before=failed), refusal_entry(failed, error, clause))


def read_clause(clause: Clause, context: Discourse) -> tuple[ClauseReading, Discourse]:
    """Run the group passes on each group of `clause`, then the clause passes, and return the discourse they
    leave; the error of a pass that refuses the clause is raised."""
    found = read_clause_or_refusal(clause, context)
    if isinstance(found, ClauseRefusal):
        raise found.error
    return found


def read_clause_or_refusal(clause: Clause, context: Discourse) -> tuple[ClauseReading, Discourse] | ClauseRefusal:
    """As `read_clause`, but a pass's refusal is returned: which pass, and what the clause's passes gave before it."""
    reading, running = ClauseReading(clause), "frames"
    group: GroupReading | None = None
    try:
        clause = _by_its_light(clause, context)
        reading = ClauseReading(clause)
        groups = with_contents_joined(clause.groups)
        clause_mentions: tuple[Mention, ...] = ()
        for index in range(len(groups)):
            words = _group_words(groups, index, reading.read)
            if words is None:
                continue
            grouped = replace(context, elided_noun=nearby_noun(groups, index, context), clause_mentions=clause_mentions)
            group = GroupReading(tuple(words), clause.object_of or clause.sense, only_object=clause.object_of is not None)
            for step in GROUP_PASSES:
                running = step.name
                group = step.run(group, grouped)
            reading, group = replace(reading, groups=(*reading.groups, keep_reading(group, grouped))), None
            args = reading.read[-1]
            if args.obj is not None and args.obj.ok and not args.obj.ambiguous:
                clause_mentions = (*clause_mentions, Mention(args.obj.names, args.obj.plural, "object", args.obj.indefinite))
        for step in CLAUSE_PASSES:
            running = step.name
            reading, context = step.run(reading, context)
    except CogplanError as error:
        partial = replace(reading, groups=(*reading.groups, group)) if group is not None else reading
        return ClauseRefusal(running, partial, error)
    return reading, context


def read_group(words: Sequence, sense, context: Discourse) -> Arguments:
    """One group's arguments as the group passes read it, with no trace kept."""
    group = GroupReading(tuple(words), sense)
    for step in GROUP_PASSES:
        group = step.run(group, context)
    group = keep_reading(group, context)
    assert group.arguments is not None
    return group.arguments


def _group_words(groups: Sequence[tuple], index: int, read: Sequence[Arguments]) -> list | None:
    """The words of group `index` to read, or None when they only say more of the group before."""
    group = list(groups[index])
    if index == 0 and len(groups) > 1 and len(group) > 1 and group[0].lower in CORRELATIVES:
        group = group[1:]  # "both the table and the counter": "both" pairs the phrases
    if read and read[-1].target is not None and (says_relation(group, 0, "beside") or says_which_side(group)):
        return None  # "on the desk, left of the computer", "... one on the left": where on the desk, which no fact tests
    if read and read[-1].target is not None and any(w.lower == "between" for w in groups[index - 1]):
        return None  # "between the mug and the bowl": the second landmark of "between"
    return group


def _by_its_light(clause: Clause, context: Discourse) -> Clause:
    """The clause with its sense as its words settle it: "check the watch in the light of the lamp" examines it."""
    words = [w for group in clause.groups for w in group]
    sense = sense_by_its_light(clause.sense, words, context.grounding.command.name_spans, context.grounding.scene)
    return clause if sense is clause.sense else replace(clause, sense=sense)


def mentions_in_text(clauses: Sequence[Clause], context: Discourse) -> tuple[tuple[int, Mention], ...]:
    """The objects each clause names outright (no pronouns, no questions asked), by text position."""
    found: list[tuple[int, Mention]] = []
    for clause in clauses:
        for group in clause.groups:
            if not group:
                continue
            args = read_group(list(group), clause.sense, context)
            for grounding, role in ((args.obj, "object"), (args.target, "target")):
                if grounding is not None and grounding.ok and not grounding.ambiguous and not grounding.reason.startswith("pronoun"):
                    if grounding.landmarks:
                        found.append((group[0].i, Mention(grounding.landmarks, len(grounding.landmarks) > 1, "landmark")))
                    found.append((group[0].i, Mention(grounding.names, grounding.plural, role, grounding.indefinite)))
    return tuple(found)
