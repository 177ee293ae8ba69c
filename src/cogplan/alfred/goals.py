"""The goal of each ALFRED task type over a final state, lenient and strict.

A task's ``goal`` names ALFRED types: O (``object``), R (``receptacle``), M (``movable``) and
L (``toggle``); "some O" is any object of the task of that type. An item is at a receptacle
when ``(on ITEM R)`` or ``(in ITEM R)`` holds; with ``sliced`` the O must also be
``(sliced O)``. Strict also asks that no openable receptacle is left ``(open ...)``. An empty
final state (nothing was run) achieves nothing.
"""

from __future__ import annotations

from typing import Any, Callable, Collection, Mapping

State = Collection[str]  # atom strings: "(on cup_1 counter_top_1)"


def _names_by_type(task: Mapping[str, Any]) -> dict[str, list[str]]:
    kinds: dict[str, list[str]] = {}
    for entry in (*task["items"], *task["receptacles"]):
        kinds.setdefault(entry["type"], []).append(entry["name"])
    return kinds


class _Goal:
    """The sets of names a task's goal ranges over, and the tests every task type is made of."""

    def __init__(self, task: Mapping[str, Any], state: State) -> None:
        goal = task["goal"]
        kinds = _names_by_type(task)
        self.objects = kinds.get(goal.get("object", ""), [])
        self.receptacles = kinds.get(goal.get("receptacle", ""), [])
        self.movables = kinds.get(goal.get("movable", ""), [])
        self.toggles = kinds.get(goal.get("toggle", ""), [])
        self.sliced = bool(goal.get("sliced"))
        self.state = state

    def at(self, item: str, receptacle: str) -> bool:
        return f"(on {item} {receptacle})" in self.state or f"(in {item} {receptacle})" in self.state

    def fits(self, item: str, prop: str | None = None) -> bool:
        """The O is sliced if the goal says so, and has `prop` if one is asked for."""
        return ((not self.sliced or f"(sliced {item})" in self.state)
                and (prop is None or f"({prop} {item})" in self.state))

    def placed(self, prop: str | None = None) -> bool:
        return any(self.at(o, r) and self.fits(o, prop) for o in self.objects for r in self.receptacles)


def _simple(g: _Goal) -> bool:
    return g.placed()


def _two(g: _Goal) -> bool:
    return any(sum(g.at(o, r) and g.fits(o) for o in g.objects) >= 2 for r in g.receptacles)


def _movable(g: _Goal) -> bool:
    return any(g.at(o, m) and g.at(m, r) and g.fits(o) for o in g.objects for m in g.movables for r in g.receptacles)


def _with(prop: str) -> Callable[[_Goal], bool]:
    return lambda g: g.placed(prop)


def _look(g: _Goal) -> bool:
    return (any(f"(holding {o})" in g.state and g.fits(o) for o in g.objects)
            and any(f"(switched-on {lamp})" in g.state for lamp in g.toggles))


TASK_TYPES: dict[str, Callable[[_Goal], bool]] = {
    "pick_and_place_simple": _simple,
    "pick_two_obj_and_place": _two,
    "pick_and_place_with_movable_recep": _movable,
    "pick_clean_then_place_in_recep": _with("clean"),
    "pick_heat_then_place_in_recep": _with("hot"),
    "pick_cool_then_place_in_recep": _with("cold"),
    "look_at_obj_in_light": _look,
}


def achieved(task: Mapping[str, Any], state: State) -> bool:
    """Whether the task's goal holds in `state` (lenient); ValueError for an unknown task type."""
    state = set(state)
    task_type = task["goal"]["task_type"]
    test = TASK_TYPES.get(task_type)
    if test is None:
        raise ValueError(f"unknown ALFRED task type {task_type!r}; known: {', '.join(TASK_TYPES)}")
    return bool(state) and test(_Goal(task, state))


def left_closed(task: Mapping[str, Any], state: State) -> bool:
    """No openable receptacle of the task is left open."""
    return not any(f"(open {r['name']})" in state for r in task["receptacles"] if r.get("openable"))


def achieved_strict(task: Mapping[str, Any], state: State) -> bool:
    """The goal holds and every openable receptacle is closed again."""
    state = set(state)
    return achieved(task, state) and left_closed(task, state)
