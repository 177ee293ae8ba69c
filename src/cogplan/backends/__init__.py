"""Execution backends behind one small interface (base.py), chosen by name and imported on demand.

A backend carries out ground actions as skills stepped tick by tick and reports the state it observes.
It may import the world and the errors only; only `backends.pybullet` imports PyBullet.
"""

from __future__ import annotations

import importlib
from typing import Any

from cogplan.backends.base import Backend, SkillStatus, Skill
from cogplan.errors import BackendUnavailable, UsageError

# name -> "module:factory"; modules are imported only when the backend is chosen.
BACKENDS = {
    "symbolic": "cogplan.backends.symbolic:SymbolicBackend",
    "pybullet": "cogplan.backends.pybullet:PyBulletBackend",
}


def create_backend(name: str, scene: Any, **options: Any) -> Backend:
    """Build the backend called `name` for a scene; options go to its constructor."""
    if name not in BACKENDS:
        raise UsageError(f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)}", list(BACKENDS))
    module_name, factory_name = BACKENDS[name].split(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise BackendUnavailable(f"backend {name!r} cannot be loaded: {exc}. Is it installed (make install)?") from exc
    return getattr(module, factory_name)(scene, **options)


__all__ = ["BACKENDS", "Backend", "Skill", "SkillStatus", "create_backend"]
