"""Plans remembered while `plans_remembered()` is in force: each thread its own, each scene's apart and held weakly."""

from __future__ import annotations

import contextlib
import threading
import weakref
from typing import Callable, Hashable, TypeVar

from cogplan.errors import PlanningTimeout, Unsolvable
from cogplan.world import Scene

T = TypeVar("T")

# Each thread's remembered plans while plans_remembered() is in force (a server's sessions plan at once):
# a list of (weak reference to a scene, its plans by key); None outside.
_memo = threading.local()


@contextlib.contextmanager
def plans_remembered():
    """Within the block, the same goals from the same state with the same engine are planned once.

    One command plans a problem more than once: choosing which cup costs a plan per candidate,
    and executing the command plans the chosen one's stages again from the same states.
    """
    outer = getattr(_memo, "scenes", None)
    _memo.scenes = [] if outer is None else outer
    try:
        yield
    finally:
        _memo.scenes = outer


def remembered(scene: Scene, key: Hashable, plan: Callable[[], T]) -> T:
    """`plan()`, or within plans_remembered() what it gave for `scene` and `key` before: the same
    plan, or the Unsolvable or PlanningTimeout raised again."""
    scenes = getattr(_memo, "scenes", None)
    if scenes is None:
        return plan()
    plans = _plans_of(scenes, scene)
    if key not in plans:
        try:
            plans[key] = plan()
        except (Unsolvable, PlanningTimeout) as failure:
            plans[key] = failure
    found = plans[key]
    if isinstance(found, Exception):
        raise found
    return found


def _plans_of(scenes: list, scene: Scene) -> dict:
    """The plans remembered for this very scene. It is held by a weak reference, not by its id: a
    scene freed within the block, whose id a later one may take, is forgotten with its plans."""
    for ref, plans in scenes:
        if ref() is scene:
            return plans
    scenes[:] = [(ref, plans) for ref, plans in scenes if ref() is not None]
    plans: dict = {}
    scenes.append((weakref.ref(scene), plans))
    return plans
