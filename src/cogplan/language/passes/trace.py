"""What each language pass gave, in the order they run, for `cogplan parse` to show where a reading went wrong.

Each pass's output is a `PassOutput` with plain JSON data: the normalised words, the clauses in the
order they run, each group's verb frame (the object and destination words), what its phrases grounded
to, the vessels and contents inferred, the places resolved, the arguments after coordination shared
them, and the intents of each stage.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

from cogplan.language.intent import Intent
from cogplan.language.passes.clauses import Clause
from cogplan.language.passes.order import ClauseReading
from cogplan.language.records.annotated import AnnotatedCommand
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.references import Grounding

# The passes in the order they run; the frame pass grounds, infers vessels and resolves places for
# each way of splitting a group's words, so those three report what the chosen split found.
PASS_ORDER = ("normalise", "clauses", "frames", "ground", "vessels", "places", "share", "intents")


@dataclass(frozen=True)
class PassOutput:
    """One pass and what it gave (JSON data)."""

    name: str
    output: Any

    def to_json(self) -> dict:
        return {"pass": self.name, "output": self.output}


def pass_outputs(
    command: AnnotatedCommand,
    clauses: Sequence[Clause],
    notes: Sequence[str],
    readings: Sequence[ClauseReading],
    stages: Sequence[tuple[Intent, ...]],
) -> tuple[PassOutput, ...]:
    """Every pass's output for one parse, in PASS_ORDER."""
    outputs = {
        "normalise": _normalised(command),
        "clauses": {"clauses": [_clause(c) for c in clauses], "notes": list(notes)},
        "frames": [_per_group(r, r.read, _frame) for r in readings],
        "ground": [_per_group(r, r.read, _grounded) for r in readings],
        "vessels": [_per_group(r, r.read, _vessels) for r in readings],
        "places": [_per_group(r, r.read, _places) for r in readings],
        "share": [_per_group(r, r.shared, _shared) for r in readings],
        "intents": [[str(intent) for intent in stage] for stage in stages],
    }
    return tuple(PassOutput(name, outputs[name]) for name in PASS_ORDER)


def passes_before_error(
    outputs: Sequence[PassOutput], failed: str, error: Exception, clause: int | None = None
) -> tuple[PassOutput, ...]:
    """The passes up to `failed` (their output for the clauses read before the error), then the error it raised."""
    before = tuple(found for found in outputs[: PASS_ORDER.index(failed)])
    said = {"error": str(error), **({"clause": clause} if clause is not None else {})}
    return (*before, PassOutput(failed, said))


def describe_passes(outputs: Sequence[PassOutput]) -> str:
    """The passes' outputs as text: one heading per pass, one line per item."""
    lines: list[str] = []
    for number, found in enumerate(outputs, 1):
        lines.append(f"pass {number} {found.name}:")
        lines.extend(f"  {line}" for line in _lines(found.output))
    return "\n".join(lines)


def _lines(output: Any) -> list[str]:
    if isinstance(output, dict) and "error" in output:
        where = f"clause {output['clause']}: " if "clause" in output else ""
        return [f"{where}failed: {output['error']}"]
    if isinstance(output, dict) and "clauses" in output:
        return [_clause_line(c) for c in output["clauses"]] + [f"note: {n}" for n in output["notes"]]
    if isinstance(output, dict):  # the normalised words: words and skipped fillers by spaces, the rest by commas
        return [f"{key}: {(' ' if key in ('words', 'skipped') else ', ').join(value) or '-'}" for key, value in output.items()]
    lines = []
    for index, item in enumerate(output, 1):
        if isinstance(item, dict):  # a clause's groups
            groups = [_said(g) for g in item["groups"]] or ["nothing"]
            lines.append(f"clause {index} '{item['verb']}': " + " | ".join(groups))
        else:  # a stage's intents
            lines.append(f"stage {index}: " + ("; ".join(item) or "nothing"))
    return lines


def _said(value: Any) -> str:
    if isinstance(value, dict):
        return ", ".join(f"{k} {_said(v)}" for k, v in value.items() if v not in (None, [], (), "", False)) or "-"
    if isinstance(value, (list, tuple)):
        return " ".join(str(v) for v in value) or "-"
    return str(value)


def _clause_line(clause: dict) -> str:
    groups = " | ".join(clause["groups"]) or "-"
    inherited = " (verb repeated)" if clause["inherited_verb"] else ""
    return f"{clause['marker']}: '{clause['verb']}' [{clause['sense']}]{inherited}: {groups}"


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


def _per_group(reading: ClauseReading, arguments: Sequence[Arguments], view) -> dict:
    return {"verb": reading.clause.verb_text, "groups": [view(args) for args in arguments]}


def _frame(args: Arguments) -> dict:
    return {"object": _phrase(args.obj), "destination": _phrase(args.target), "relation": args.relation,
            "recipient": args.recipient}


def _grounded(args: Arguments) -> dict:
    """What the words named, before any place rule moved the destination."""
    return {"object": _names(args.obj), "destination": _names(args.said_target or args.target)}


def _vessels(args: Arguments) -> dict:
    return {"contents": _names(args.contents), "contents_relation": args.contents_relation,
            "vessel_goes_to": _names(args.onward), "afterwards": _names(args.afterwards)}


def _places(args: Arguments) -> dict:
    """The destination, and where a place rule decided it, the rules and why."""
    why = args.target.reason if args.placed and args.target is not None else None
    return {"destination": _names(args.target), "rules": list(args.placed), "why": why}


def _shared(args: Arguments) -> dict:
    return {"object": _names(args.obj), "destination": _names(args.target), "relation": args.relation,
            "contents": _names(args.contents), "recipient": args.recipient}


def _phrase(grounding: Grounding | None) -> str | None:
    return grounding.phrase if grounding is not None else None


def _names(grounding: Grounding | None) -> str | None:
    """What a phrase grounded to, or the error it would raise."""
    if grounding is None:
        return None
    if grounding.error is not None:
        return f"{grounding.phrase!r}: {grounding.error}"
    return "/".join(grounding.names) if grounding.names else None
