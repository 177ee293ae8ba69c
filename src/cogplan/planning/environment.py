"""Unified-planning's environment as cogplan uses it: set up once, with cogplan's engines registered."""

from __future__ import annotations

import warnings

import unified_planning as up


def planning_environment() -> up.environment.Environment:
    """The UP environment, set up once: quiet, and allowing an action and a predicate one name."""
    env = up.environment.get_environment()
    if not getattr(env, "_cogplan_ready", False):
        env.credits_stream = None
        # PDDL keeps actions and predicates apart: `open` and `clean` are both.
        env.error_used_name = False
        warnings.filterwarnings("ignore", message="Name .* already defined", category=UserWarning)
        _register_engines(env)
        env._cogplan_ready = True
    return env


def _register_engines(env: up.environment.Environment) -> None:
    """Put cogplan's subclasses of installed engines (cogplan.planning.engines) in their place."""
    try:
        from cogplan.planning.engines import ENGINES
    except ImportError:  # an engine's package is missing: UP's own engines stay as they are
        return
    for name, class_name in ENGINES.items():
        env.factory.add_engine(name, "cogplan.planning.engines", class_name)
