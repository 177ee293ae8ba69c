"""Timing parse and grounding per command, after the spaCy model has loaded.

With no commands given, the commands timed are made from the scene's domain: one per intent,
on an object its types accept, and each pair of them joined by "then".
"""

from __future__ import annotations

import statistics
import time
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.language.words.function_words import TARGET_PREPOSITIONS
from cogplan.language.words.senses import destination_types, object_types, role_intent, verb_senses
from cogplan.world import Scene, parse_atom


def sample_commands(scene: Scene) -> list[str]:
    """A command per intent of the scene's domain, on objects its roles accept, and pairs of them."""
    counts: dict[str, int] = {}
    for obj in scene.objects.values():
        counts[obj.noun] = counts.get(obj.noun, 0) + 1

    operator = scene.domain.role("operator")

    def noun_of(types: Sequence[str] | None, requires: Sequence[str] = (), avoid: str = "") -> str | None:
        fitting = [o for o in scene.objects.values()
                   if (types is None or scene.is_a(o.name, *types)) and o.name not in (avoid, operator)]
        # One its static facts allow and its noun alone names, first.
        fitting.sort(key=lambda o: (not _holds(requires, o.name, scene), counts[o.noun] > 1))
        return fitting[0].noun if fitting else None

    commands: list[str] = []
    seen: set[str] = set()
    for sense in verb_senses(scene.domain):
        if sense.intent in seen:
            continue
        seen.add(sense.intent)
        verb = " ".join(sense.words)
        obj = noun_of(object_types(sense, scene), scene.domain.intents[sense.intent].requires)
        if sense.kind == "come":
            commands.append(f"{verb} here")
        elif sense.kind == "go" and obj:
            commands.append(f"{verb} to the {obj}")
        elif sense.kind in ("put", "carry") and obj:
            put = role_intent(scene, "put")
            target = noun_of(put.target_types if put else destination_types(scene), avoid=obj)
            prep = next((p for p in scene.domain.position if (p,) in TARGET_PREPOSITIONS), "to") if sense.kind == "put" else "to"
            commands.append(f"{verb} the {obj} {prep} the {target}" if target else f"{verb} the {obj}")
        elif sense.kind == "give" and obj:
            commands.append(f"{verb} me the {obj}")
        elif obj:
            commands.append(f"{verb} the {obj}")
    return commands + [f"{a}, then {b}" for a, b in zip(commands, commands[1:])]


def _holds(requires: Sequence[str], name: str, scene: Scene) -> bool:
    try:
        return all(parse_atom(text.replace("?object", name)) in scene.initial_state for text in requires)
    except ValueError:
        return False


def benchmark_parsing(scene: Scene, commands: Sequence[str] | None = None, repeats: int = 20) -> dict:
    """Median and 90th-percentile milliseconds per command over `repeats` passes of `commands`."""
    from cogplan.goals import intent_to_atoms
    from cogplan.language.passes.parse import parse_command
    from cogplan.language.spacy_model import language_model

    def parse(command: str, scene: Scene):
        return parse_command(command, scene, goals_of=lambda intent: intent_to_atoms(intent, scene))

    commands = list(commands or ()) or sample_commands(scene)
    language_model()
    for command in commands:  # warm the per-scene matchers and caches
        _parse_quietly(parse, command, scene)
    times_ms = []
    for _ in range(max(1, repeats)):
        for command in commands:
            start = time.perf_counter()
            _parse_quietly(parse, command, scene)
            times_ms.append((time.perf_counter() - start) * 1000)
    times_ms.sort()
    return {
        "commands": len(commands),
        "repeats": max(1, repeats),
        "median_ms": round(statistics.median(times_ms), 3),
        "p90_ms": round(times_ms[min(len(times_ms) - 1, int(0.9 * len(times_ms)))], 3),
        "max_ms": round(times_ms[-1], 3),
    }


def _parse_quietly(parse, command: str, scene: Scene) -> None:
    try:
        parse(command, scene)
    except CogplanError:
        pass  # refusals are part of the work being timed
