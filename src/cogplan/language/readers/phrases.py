"""A noun phrase given on its own ("the red cup", "it") grounded as in a command: for the readers of habits,
questions, shorthand and constraints, which find their phrases themselves."""

from __future__ import annotations

from typing import Sequence

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.passes.normalise import annotate_command
from cogplan.language.records.references import Grounding, GroundingContext, Mention
from cogplan.world import Scene, WorldState


def ground_phrase(phrase: str, scene: Scene, state: WorldState, mentions: Sequence[Mention] = ()) -> Grounding:
    """`phrase` annotated and grounded against `scene` as `state` has it, with `mentions` for pronouns."""
    command = annotate_command(phrase, scene)
    return ground_noun_phrase(list(command.words), GroundingContext(command, scene, state, tuple(mentions)))
