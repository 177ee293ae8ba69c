"""The goal layer as the core hands it to the language layer, for tests that read commands without the core.

The language layer imports nothing of `cogplan.goals`: which goal atoms an intent asks for is given to
it (`goals_of`), and its readers give intents or goal atoms, which the core makes goal stages of.
These helpers do what the core does, so that the language tests can check goals as before.
"""

from __future__ import annotations

from typing import Callable, Sequence

from cogplan.goals import GoalStages, intent_to_atoms, intents_to_goals
from cogplan.language import parse_command as parse_with
from cogplan.language.intent import Intent
from cogplan.language.readers import llm, shorthand
from cogplan.world import Goal, Scene


def goals_of(scene: Scene) -> Callable[[Intent], Sequence[Goal]]:
    """What the core gives the language layer: the goal atoms of an intent in `scene`."""
    return lambda intent: intent_to_atoms(intent, scene)


def parse_command(text, scene, state=None, choose=None, mentions=()):
    """`cogplan.language.parse_command`, given the goal layer as the core gives it."""
    return parse_with(text, scene, state, choose, mentions, goals_of=goals_of(scene))


def read_shorthand(text, scene, state, mentions=()):
    """The shorthand's intents as goal stages, and what it named."""
    found = shorthand.read_shorthand(text, scene, state, mentions)
    if found is None:
        return None
    intents, named = found
    return intents_to_goals(intents, scene), named


def read_with_model(command, scene, state=None, config=None) -> GoalStages:
    """The model's goal atoms as goal stages."""
    return GoalStages(llm.read_with_model(command, scene, state, config), scene)


def goals_from_reply(reply: str, scene: Scene) -> GoalStages:
    """A reply's checked goal atoms as goal stages."""
    return GoalStages(llm.goals_from_reply(reply, scene), scene)
