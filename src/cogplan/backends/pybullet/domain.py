"""What the backend reads from the domain's declaration: skill names, perception tests, static predicates.

`domain_of(scene)` gives `scene.domain` when the world layer provides it, and otherwise reads
`domain.toml` beside the scene's `domain.pddl` into the same shape, so the backend runs either way.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from typing import Any, Mapping


@dataclass(frozen=True)
class _Action:
    skill: str
    recover: bool = False


@dataclass(frozen=True)
class _Domain:
    perception: Mapping[str, str] = field(default_factory=dict)
    actions: Mapping[str, _Action] = field(default_factory=dict)
    static: tuple[str, ...] = ()


def domain_of(scene: Any) -> Any:
    """The scene's domain spec: `.perception`, `.actions[name].skill` and `.static`."""
    spec = getattr(scene, "domain", None)
    if spec is not None and hasattr(spec, "perception"):
        return spec
    path = scene.domain_path.with_name("domain.toml") if scene.domain_path else None
    if path is None or not path.is_file():
        return _Domain()
    data = tomllib.loads(path.read_text())
    actions = {
        name: _Action(table.get("skill", name), bool(table.get("recover", False)))
        for name, table in data.get("actions", {}).items()
    }
    static = tuple(data.get("predicates", {}).get("static", ()))
    return _Domain(dict(data.get("perception", {})), actions, static)


def skill_name(scene_domain: Any, action_name: str) -> str:
    """The skill behind an action: the domain's [actions] entry, or the action's own name."""
    spec = scene_domain.actions.get(action_name) if scene_domain is not None else None
    return spec.skill if spec is not None else action_name
