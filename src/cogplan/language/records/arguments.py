"""What the group passes find in one group of words: `Arguments`, its object, destination and what rules added.

An `Arguments` is a frozen value: each later pass (places, vessels, sharing, intents) returns a changed copy.
"""

from __future__ import annotations

from dataclasses import dataclass

from cogplan.language.records.references import Grounding

@dataclass(frozen=True)
class Arguments:
    """One group's arguments: its object, destination, relation and recipient, and what vessels and places added."""

    obj: Grounding | None
    target: Grounding | None
    relation: str | None
    recipient: bool
    # What the object, a vessel, holds or is to hold: "a mug with a fork in it", and how ("in").
    contents: Grounding | None = None
    contents_relation: str | None = None
    # Where the destination, a vessel, goes in turn: "put the pen in the mug on the desk" (mug on desk).
    onward: Grounding | None = None
    # Where an act verb's object ends up: "heat the egg inside the bin", said of an egg not in the bin.
    afterwards: Grounding | None = None
    # The target is the verb's declared destination, none being said: "put away the sponge".
    unsaid_target: bool = False
    # The rules that decided the destination, for the explanation: "beside", "inside", "otherwise", "back".
    placed: tuple[str, ...] = ()
