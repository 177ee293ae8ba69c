"""Reading the keys of a scene object's table that the language passes use, each declared with its meaning.

A scene's tables may carry what the language layer needs beyond facts (the ALFRED importer writes
``beside``, ``under``, ``inside``, ``takes``, ``takes_words``, ``otherwise`` and ``carries_along``).
Those keys are declared, each with what it means, in the catalog ``scene_keys.toml`` beside this
module, and a domain may declare more under ``[scene_keys]`` in its domain.toml. Every pass reads
them through `scene_value`, which refuses a key declared in neither, so what a scene may say to
the language layer is written down.
"""

from __future__ import annotations

import functools
import importlib.resources
import tomllib
from typing import Any, Mapping

from cogplan.errors import UsageError
from cogplan.world import Scene


@functools.lru_cache(maxsize=1)
def catalog() -> Mapping[str, str]:
    """The scene keys cogplan's passes read, with their meanings (scene_keys.toml)."""
    text = importlib.resources.files("cogplan.language.words").joinpath("scene_keys.toml").read_text(encoding="utf-8")
    return dict(tomllib.loads(text)["scene_keys"])


def declared_keys(scene: Scene) -> dict[str, str]:
    """Every key a scene of this domain may set for the language layer: the catalog's and the domain's own."""
    return {**catalog(), **scene.domain.scene_keys}


def scene_value(scene: Scene, name: str, key: str, default: Any = None) -> Any:
    """The value of `key` in the table of `name`, `default` when it has none; an undeclared key is a UsageError."""
    declared_key(scene, key)
    return scene.object(name).properties.get(key, default)


def has_scene_key(scene: Scene, name: str, key: str) -> bool:
    """Whether the table of `name` sets `key` (a declared one)."""
    declared_key(scene, key)
    return key in scene.object(name).properties


def declared_key(scene: Scene, key: str) -> str:
    """`key`, when it is declared; else a UsageError saying where to declare it."""
    if key not in catalog() and key not in scene.domain.scene_keys:
        domain = scene.domain
        raise UsageError(f"the language layer reads scene key {key!r}, which neither cogplan's catalog nor domain "
                         f"{domain.name!r} declares: add it with its meaning to [scene_keys] in {domain.path}")
    return key
