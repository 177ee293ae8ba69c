"""What each pass gave, as plain JSON data, for `cogplan parse` to show where a reading went wrong.

Each pass shows its own work (order.py pairs each pass with its view here): the normalised words,
the clauses in the order they run, each group's frame (the words of its object and destination), what
its phrases grounded to, the places resolved, the vessels and contents inferred, the arguments after
coordination shared them, and the intents of each stage. A group shows the reading it kept; a group
refused on the way, the first it was reading.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Sequence, Union

from cogplan.language.grounding.noun_phrases import without_particles
from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.readings import Candidate, ClauseReading, GroupReading, ParseSoFar
from cogplan.language.records.annotated import AnnotatedCommand, Word, phrase_text
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.references import Grounding

JsonValue = Union[str, int, float, bool, None, list["JsonValue"], dict[str, "JsonValue"]]


@dataclass(frozen=True)
class PassOutput:
    """One pass and what it gave (JSON data)."""

    name: str
    output: JsonValue

    def to_json(self) -> dict:
        return {"pass": self.name, "output": self.output}


@dataclass(frozen=True)
class PassesSoFar:
    """What the passes gave of a command up to the one that refused it, that pass's entry holding the error."""

    passes: tuple[PassOutput, ...]
    reader_note: str | None = None

    def trace_json(self) -> dict:
        return {"passes": [found.to_json() for found in self.passes]}

    def describe_trace(self) -> str:
        return describe_passes(self.passes)


def refusal_entry(name: str, error: Exception, clause: int | None = None) -> PassOutput:
    """The entry of the pass that refused: the error, and the clause it refused when it reads clauses."""
    return PassOutput(name, {"error": str(error), **({"clause": clause} if clause is not None else {})})


def describe_passes(outputs: Sequence[PassOutput]) -> str:
    """The passes' outputs as text: one heading per pass, one line per item."""
    lines: list[str] = []
    for number, found in enumerate(outputs, 1):
        lines.append(f"pass {number} {found.name}:")
        lines.extend(f"  {line}" for line in _lines(found.output))
    return "\n".join(lines)


# --- each pass's view of the parse so far ---------------------------------------------------------


def normalised(parse: ParseSoFar) -> JsonValue:
    command = parse.command
    assert command is not None
    return _normalised(command)


def ordered_clauses(parse: ParseSoFar) -> JsonValue:
    return {"clauses": [_clause(c) for c in parse.clauses], "notes": list(parse.notes)}


def frames(parse: ParseSoFar) -> JsonValue:
    return [_per_group(r, _frame) for r in parse.readings]


def grounded(parse: ParseSoFar) -> JsonValue:
    return [_per_group(r, _grounded) for r in parse.readings]


def placed(parse: ParseSoFar) -> JsonValue:
    return [_per_group(r, _places) for r in parse.readings]


def carried(parse: ParseSoFar) -> JsonValue:
    return [_per_group(r, _vessels) for r in parse.readings]


def shared(parse: ParseSoFar) -> JsonValue:
    return [{"verb": r.clause.verb_text, "groups": [_shared(args) for args in r.shared]} for r in parse.readings]


def staged(parse: ParseSoFar) -> JsonValue:
    return [[str(intent) for intent in stage] for stage in parse.stages]


def _per_group(reading: ClauseReading, view: Callable[[GroupReading, Candidate], dict]) -> dict:
    groups = [(g, g.kept or g.candidates[0]) for g in reading.groups if g.kept is not None or g.candidates]
    return {"verb": reading.clause.verb_text, "groups": [view(group, candidate) for group, candidate in groups]}


def _frame(group: GroupReading, candidate: Candidate) -> dict:
    return {"object": _words(candidate.object_words), "destination": _words(candidate.target_words),
            "relation": candidate.relation, "recipient": group.recipient}


def _grounded(group: GroupReading, candidate: Candidate) -> dict:
    """What the words named, before any place rule moved the destination."""
    args = candidate.grounded
    if args is None:
        return {}
    return {"object": _names(candidate.narrowed or args.obj), "destination": _names(args.target)}


def _places(group: GroupReading, candidate: Candidate) -> dict:
    """The destination, and where a place rule decided it, the rules and why."""
    args = candidate.placed
    if args is None:
        return {}
    if candidate is group.kept and candidate.goes_back:
        args = replace(args, target=candidate.back, placed=(*args.placed, "back"))
    why = args.target.reason if args.placed and args.target is not None else None
    return {"destination": _names(args.target), "rules": list(args.placed), "why": why}


def _vessels(group: GroupReading, candidate: Candidate) -> dict:
    """What a vessel holds or carries, and what the vessel rules changed of the object or the destination."""
    args, before = candidate.carried, candidate.placed
    if args is None or before is None:
        return {}
    return {"contents": _names(args.contents), "contents_relation": args.contents_relation,
            "vessel_goes_to": _names(args.onward), "afterwards": _names(args.afterwards),
            "object": _names(args.obj) if args.obj is not before.obj else None,
            "destination": _names(args.target) if args.target is not before.target else None,
            "rules": [rule for rule in args.placed if rule not in before.placed]}


def _shared(args: Arguments) -> dict:
    return {"object": _names(args.obj), "destination": _names(args.target), "relation": args.relation,
            "contents": _names(args.contents), "recipient": args.recipient}


def _words(words: Sequence[Word]) -> str | None:
    """The words of a phrase as it is grounded, without the particles and adverbs around it."""
    return phrase_text(without_particles(words)) or None


def _names(grounding: Grounding | None) -> str | None:
    """What a phrase grounded to, or the error it would raise."""
    if grounding is None:
        return None
    if grounding.error is not None:
        return f"{grounding.phrase!r}: {grounding.error}"
    return "/".join(grounding.names) if grounding.names else None


def _normalised(command: AnnotatedCommand) -> dict:
    return {
        "words": [w.lower for w in command.words if w.i not in command.fillers],
        "spelling": [f"{said} -> {read}" for said, read in command.spelling],
        "skipped": [w.lower for w in command.words if w.i in command.fillers],
        "verbs": [" ".join(w.lower for w in command.words[start:end]) + f" -> {sense.intent}"
                  for start, found in sorted(command.verb_senses.items()) for end, sense in found[:1]],
        "names": [" ".join(w.lower for w in command.words[start:end]) + " -> " + "/".join(names)
                  for (start, end), names in sorted(command.name_spans.items())],
    }


def _clause(clause: Clause) -> dict:
    return {
        "verb": clause.verb_text,
        "sense": f"{' '.join(clause.sense.words)} -> {clause.sense.intent}",
        "marker": clause.marker,
        "inherited_verb": clause.inherited_verb,
        "groups": [" ".join(w.text for w in group) for group in clause.groups],
    }


# --- as text --------------------------------------------------------------------------------------


def _lines(output: JsonValue) -> list[str]:
    if isinstance(output, dict) and "error" in output:
        where = f"clause {output['clause']}: " if "clause" in output else ""
        return [f"{where}failed: {output['error']}"]
    if isinstance(output, dict) and "clauses" in output:
        return [_clause_line(c) for c in output["clauses"]] + [f"note: {n}" for n in output["notes"]]
    if isinstance(output, dict):  # the normalised words: words and skipped fillers by spaces, the rest by commas
        return [f"{key}: {(' ' if key in ('words', 'skipped') else ', ').join(value) or '-'}" for key, value in output.items()]
    lines = []
    for index, item in enumerate(output or (), 1):
        if isinstance(item, dict):  # a clause's groups
            groups = [_said(g) for g in item["groups"]] or ["nothing"]
            lines.append(f"clause {index} '{item['verb']}': " + " | ".join(groups))
        else:  # a stage's intents
            lines.append(f"stage {index}: " + ("; ".join(item) or "nothing"))
    return lines


def _said(value: JsonValue) -> str:
    if isinstance(value, dict):
        return ", ".join(f"{k} {_said(v)}" for k, v in value.items() if v not in (None, [], (), "", False)) or "-"
    if isinstance(value, (list, tuple)):
        return " ".join(str(v) for v in value) or "-"
    return str(value)


def _clause_line(clause: dict) -> str:
    groups = " | ".join(clause["groups"]) or "-"
    inherited = " (verb repeated)" if clause["inherited_verb"] else ""
    return f"{clause['marker']}: '{clause['verb']}' [{clause['sense']}]{inherited}: {groups}"
