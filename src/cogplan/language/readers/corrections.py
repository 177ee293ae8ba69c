"""Self-corrections in a command ("put the ball in the sink, no wait, on the table"): each replaces what it corrects.

A correction is a marker ("no wait", "wait, no", "I mean", "actually", "sorry", "or rather") after some
of the command, and what follows it. What it replaces is read from its first word:

- a verb of the domain: the whole command before it ("put the cup away, actually bring it to me");
- a preposition: the last phrase before it that the same kind of word opens ("in the sink" → "on the table");
- anything else, a noun phrase: the last noun phrase before it, from its determiner; "one" in it stands
  for that phrase's noun ("the red cup, sorry, the blue one" → "the blue cup").

A marker opening the command ("Actually, bring me the ball") corrects nothing and is dropped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

MARKER = re.compile(r"[,;]?\s*\b(?:no,?\s+wait|wait,?\s+no|i\s+mean|actually|sorry|or\s+rather)\b[,:;]?\s*", re.I)
PREPOSITIONS = ("on top of", "next to", "into", "onto", "inside", "under", "beside", "on", "in", "to", "at", "by")
DETERMINERS = ("the", "a", "an", "my", "your", "that", "this", "those", "these")


@dataclass(frozen=True)
class Correction:
    """One correction: the words it replaced and the words put in their place."""

    replaced: str
    by: str

    def to_json(self) -> dict:
        return {"replaced": self.replaced, "by": self.by}


def apply_corrections(text: str, verbs: frozenset[str]) -> tuple[str, tuple[Correction, ...]]:
    """`text` with each correction put in place of what it corrects, and the corrections, in order."""
    done: list[Correction] = []
    while (marker := MARKER.search(text)) is not None:
        before, after = text[:marker.start()].rstrip(" ,;"), text[marker.end():].strip()
        if not before.strip() or not after:  # "Actually, …" opening the command, or a marker left dangling
            text = (before + " " + after).strip()
            continue
        corrected, replaced, by = _replace(before, after.rstrip(" .!"), verbs)
        done.append(Correction(replaced, by))
        text = corrected
    return text, tuple(done)


def _replace(before: str, fix: str, verbs: frozenset[str]) -> tuple[str, str, str]:
    """`before` corrected by `fix`; with the words replaced and those put in."""
    first = fix.split()[0].lower()
    if first in verbs:
        return fix, before, fix
    lowered = before.lower()
    for preposition in PREPOSITIONS:
        if fix.lower().startswith(preposition + " "):
            starts = [m.start() for m in re.finditer(rf"\b(?:{'|'.join(map(re.escape, PREPOSITIONS))})\b", lowered)]
            if starts:
                return before[:starts[-1]] + fix, before[starts[-1]:], fix
            return f"{before} {fix}", "", fix
    starts = [m.start() for m in re.finditer(rf"\b(?:{'|'.join(DETERMINERS)})\b", lowered)]
    if not starts:
        return f"{before} {fix}", "", fix
    start = starts[-1]
    end = next((m.start() for m in re.finditer(rf"\s\b(?:{'|'.join(map(re.escape, PREPOSITIONS))})\b", lowered)
                if m.start() > start), len(before))
    replaced = before[start:end]
    noun = replaced.split()[-1]
    put = re.sub(r"\bones?\b", noun, fix) if len(replaced.split()) > 1 else fix
    return before[:start] + put + before[end:], replaced, put
