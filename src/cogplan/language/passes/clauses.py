"""The clause pass: a command's segments (segments.py) into clauses, each a verb sense with its argument words, in execution order.

A segment without a verb continues the previous clause after "and" or a comma (more objects, or a
gapped verb: "... and the blue cup on the counter"), and repeats its verb after "then".
"after X"/"before X"/"but first X"/"X first" move clauses into the order they must happen in. A
bare "go" before another verb ("go get the ball", "go and find it") is part of it, and another verb
with no words of its own shares the object of the verb it is joined to ("slice and heat the tomato";
"slice, chill and place the apple" slices and chills it too). A purpose clause naming only where after
a verb of taking puts what was taken ("gather a glass and a fork to place in the sink"); "use X to ..."
leaves the instrument to the act, and "use it" between acts is left to them.
"""

from __future__ import annotations

from dataclasses import dataclass

from cogplan.errors import UnparseableCommand
from cogplan.language.passes.segments import (
    OBJECT_STARTS,
    Segment,
    is_bare_go,
    names_instrument,
    names_something,
    segments_of,
    starts_preposition,
)
from cogplan.language.records.annotated import AnnotatedCommand, Word, preposition_at
from cogplan.language.words.function_words import CONTENT_WORDS, PHRASE_STARTS, TARGET_PREPOSITIONS
from cogplan.language.words.senses import OBJECT_KINDS, VerbSense


@dataclass(frozen=True)
class Clause:
    """One verb frame: the verb sense, the words that named it and its argument groups."""

    sense: VerbSense
    verb_text: str
    groups: tuple[tuple[Word, ...], ...]  # one per coordinated object/destination pair
    marker: str  # start, and, then, first, after, before: how it was joined to the text before
    inherited_verb: bool = False  # the verb was gapped and repeated from the clause before
    # The verb whose words `groups` are, when this verb shares its object: "slice and heat the tomato".
    object_of: VerbSense | None = None


def split_clauses(command: AnnotatedCommand) -> tuple[list[Clause], list[str]]:
    """The clauses in the order they must run, and notes on how the order was decided."""
    clauses = _clauses(segments_of(command), command)
    return _execution_order(clauses)


def _clauses(segments: list[Segment], command: AnnotatedCommand) -> list[Clause]:
    clauses: list[Clause] = []
    for index, segment in enumerate(segments):
        following = segments[index + 1] if index + 1 < len(segments) else None
        if is_bare_go(segment) and following is not None and following.sense is not None and following.marker == "and":
            continue  # "go and grab the ball": the going is part of grabbing it
        if segment.sense is not None:
            verb_text = " ".join(w.text for w in segment.verb_words)
            giver = _object_giver(segments, index)
            if _shares_object(segment, giver):  # "slice and heat the tomato", "slice, chill and heat it": slice it too
                clauses.append(Clause(segment.sense, verb_text, (tuple(giver.args),), segment.marker, False, giver.sense))
                continue
            if clauses and _puts_what_was_taken(segment, clauses[-1]):
                last = clauses[-1]  # "gather the glass and the fork to place (them) in the sink": place them there
                where = tuple(_without_pronoun(segment.args))
                clauses[-1] = Clause(segment.sense, verb_text, (*last.groups, where), last.marker, last.inherited_verb)
                continue
            clauses.append(Clause(segment.sense, verb_text, (tuple(segment.args),), segment.marker))
            continue
        if not segment.args:
            continue
        if names_instrument(segment, command) and any(s.sense is not None for s in segments):
            continue  # "use the knife to slice the apple", "pick up the soap, use it, ...": the acts take what they need
        if not clauses:
            if any(s.sense is not None for s in segments) and not names_something(segment.args, command):
                continue  # a leading interjection: "hmm, pick up the bowl"
            raise unparseable(command, segment.args)
        if segment.marker == "and" and not _could_be_a_phrase(segment.args, command):
            raise unparseable(command, segment.args)  # "pick up the bowl and dance"
        last = clauses[-1]
        if segment.marker == "and":
            clauses[-1] = Clause(last.sense, last.verb_text, (*last.groups, tuple(segment.args)), last.marker, last.inherited_verb)
        else:
            clauses.append(Clause(last.sense, last.verb_text, (tuple(segment.args),), segment.marker, True))
    if not clauses:
        raise unparseable(command, [w for w in command.words if w.i not in command.fillers])
    return clauses


def _object_giver(segments: list[Segment], index: int) -> Segment | None:
    """The first later verb with words of its own, past joined verbs with none: "slice, chill and place the apple"."""
    for later in segments[index + 1 :]:
        if later.sense is None or later.marker not in ("and", "then"):
            return None
        if later.args:
            return later
    return None


def _shares_object(segment: Segment, following: Segment | None) -> bool:
    """A verb with no words of its own joined to one with an object: "wash and rinse the cup", "chill then place the egg"."""
    return (
        not segment.args and following is not None and following.sense is not None and following.marker in ("and", "then")
        and bool(following.args) and segment.sense is not None
        and segment.sense.kind in OBJECT_KINDS and following.sense.kind in (*OBJECT_KINDS, "carry")  # "chill and return the egg"
    )


def _puts_what_was_taken(segment: Segment, taking: Clause) -> bool:
    """A purpose put verb that names only where ("... to place in the sink") after a verb of taking: it puts
    what was taken, every group of it."""
    where = _without_pronoun(segment.args)
    return (segment.purpose and segment.sense is not None and segment.sense.kind == "put" and bool(where)
            and taking.sense.kind in ("take", "carry") and taking.object_of is None
            and preposition_at(where, 0, TARGET_PREPOSITIONS) is not None)


def _without_pronoun(words: list[Word]) -> list[Word]:
    """ "them in the sink": the words after an opening "it"/"them", which point back at what was taken."""
    return words[1:] if len(words) > 1 and words[0].lower in ("it", "them") else words


def _could_be_a_phrase(words: list[Word], command: AnnotatedCommand) -> bool:
    """Whether verb-less words after "and" can be more objects or a gapped clause, not a new action."""
    first = words[0]
    if starts_preposition(words, 0) or first.lower in CONTENT_WORDS:
        return True  # "..., left of the computer", "a cup, containing a spoon, ..."
    if first.pos == "VERB" and not names_something([first], command) and first.lower not in command.states:
        return False  # an action cogplan does not know: "... and eat the apple"; not "... and cooked potato"
    if first.lower in OBJECT_STARTS or first.pos in ("ADP", "DET", "PRON", "ADJ", "NUM") or first.lower in PHRASE_STARTS:
        return True
    return names_something(words, command)


def unparseable(command: AnnotatedCommand, words: list[Word]) -> UnparseableCommand:
    """The error for words that hold no action cogplan knows, naming the verb it does not know where there is one."""
    action = command.unknown_actions[0] if command.unknown_actions else None
    if action is None:
        verbs = [w.lemma for w in words if w.pos == "VERB"]
        action = verbs[0] if verbs else None
    said = " ".join(w.text for w in words) or command.text.strip()
    what = f"cogplan does not know how to '{action}'" if action else f"cogplan found no robot action in {said!r}"
    return UnparseableCommand(f"{what}; it can {command.capabilities}", candidates=[])


def _execution_order(clauses: list[Clause]) -> tuple[list[Clause], list[str]]:
    ordered: list[Clause] = []
    notes: list[str] = []
    deferred: Clause | None = None
    for index, clause in enumerate(clauses):
        if clause.marker == "before" and index == 0:
            deferred = clause
            notes.append(f"'before {clause.verb_text} ...' comes after the clause that follows it")
            continue
        if clause.marker in ("after", "first") and ordered:
            ordered.insert(len(ordered) - 1, clause)
            notes.append(f"'{clause.marker} ... {clause.verb_text}' runs before the clause it follows in the text")
        else:
            ordered.append(clause)
        if deferred is not None:
            ordered.append(deferred)
            deferred = None
    if deferred is not None:
        ordered.append(deferred)
    return ordered, notes
