"""Unified-planning's environment as cogplan uses it: set up once, cogplan's engines registered, one planning call at a time."""

from __future__ import annotations

import functools
import logging
import threading
import warnings

import unified_planning as up

# The planner that chooses the engines itself (cogplan.planning.portfolio); any other name is an engine's.
AUTO = "auto"

# unified-planning's environment (its expression manager and caches) is not safe for threads: one planning
# call at a time, which costs a server nothing, as planning holds the interpreter anyway.
PLANNING_LOCK = threading.RLock()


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


def available_planners() -> list[str]:
    """Names of the installed engines that can solve a problem in one shot."""
    return list(_installed_planners())


@functools.lru_cache(maxsize=1)
def _installed_planners() -> tuple[str, ...]:
    factory = planning_environment().factory
    names = []
    for name in factory.engines:
        try:
            if factory.engine(name).is_oneshot_planner():
                names.append(name)
        except Exception as exc:  # an engine whose package is broken is simply not available
            logging.getLogger(__name__).debug("planning engine %s unavailable: %s", name, exc)
            continue
    return tuple(names)
