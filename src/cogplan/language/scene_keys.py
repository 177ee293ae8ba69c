"""Reading the keys of a scene object's table that the language passes use, each declared in domain.toml.

A scene's tables may carry what the language layer needs beyond facts (the ALFRED importer writes
``beside``, ``under``, ``inside``, ``takes``, ``takes_words``, ``otherwise`` and ``carries_along``).
Every pass reads them through `scene_value`, which refuses a key the domain's ``[scene_keys]`` does
not declare, so what a scene may say to the language layer is written down in one place.
"""

from __future__ import annotations

from typing import Any

from cogplan.errors import UsageError
from cogplan.world import Scene


def scene_value(scene: Scene, name: str, key: str, default: Any = None) -> Any:
    """The value of `key` in the table of `name`, `default` when it has none; an undeclared key is a UsageError."""
    declared_key(scene, key)
    return scene.object(name).properties.get(key, default)


def has_scene_key(scene: Scene, name: str, key: str) -> bool:
    """Whether the table of `name` sets `key` (a declared one)."""
    declared_key(scene, key)
    return key in scene.object(name).properties


def declared_key(scene: Scene, key: str) -> str:
    """`key`, when the scene's domain declares it in [scene_keys]; else a UsageError saying where to."""
    domain = scene.domain
    if key not in domain.scene_keys:
        raise UsageError(f"the language layer reads scene key {key!r}, which domain {domain.name!r} does not declare: "
                         f"add it with its meaning to [scene_keys] in {domain.path}")
    return key
