"""What a place does to what passes through it: "put the tomato in the fridge, then in the bin" chills it.

An object put somewhere that a later stage moves it from was put there for what the place does:
where the place meets the static needs an ``act`` intent declares of its target (the fridge
``cools``, so the ``cool`` intent can act with it), that intent's goals over ?object are asked of
the object too. An object left where it was put asks nothing more ("put the apple in the fridge").
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

from cogplan.language.intent import Intent
from cogplan.language.words.senses import role_intent_name
from cogplan.world import Scene, parse_atom


def with_what_places_do(stages: Sequence[tuple[Intent, ...]], scene: Scene) -> list[tuple[Intent, ...]]:
    """The stages, each put whose object a later stage moves on asking what its destination does."""
    put = role_intent_name(scene, "put")
    result = []
    for index, stage in enumerate(stages):
        moved_later = {name for later in stages[index + 1 :] for intent in later if intent.target for name in _objects(intent)}
        result.append(tuple(
            _passing(intent, scene) if intent.verb == put and intent.target and set(_objects(intent)) & moved_later else intent
            for intent in stage
        ))
    return result


def _objects(intent: Intent) -> tuple[str, ...]:
    return intent.any_of or ((intent.obj,) if intent.obj else ())


def _passing(intent: Intent, scene: Scene) -> Intent:
    done = _done_by(intent.target, scene) if not intent.any_target else ()
    return replace(intent, states=tuple(dict.fromkeys((*intent.states, *done)))) if done else intent


def _done_by(place: str, scene: Scene) -> tuple[str, ...]:
    """The goals over ?object of the act intents whose every need of their target `place` meets."""
    found: list[str] = []
    for spec in scene.domain.intents.values():
        needs = [r.replace("?target", place) for r in spec.requires if "?target" in r]
        if spec.kind != "act" or not needs or any("?" in n or parse_atom(n) not in scene.initial_state for n in needs):
            continue
        found.extend(a for g in spec.goals if not g.when for a in g.atoms if "?object" in a and "?target" not in a)
    return tuple(found)
