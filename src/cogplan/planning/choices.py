"""AnyOf goals as planning meets them: a choice made stays made, each way to choose listed, the cheapest planned."""

from __future__ import annotations

import itertools
import time
from typing import TYPE_CHECKING, Callable, Sequence

from cogplan.errors import PlanningTimeout, Unsolvable
from cogplan.world import AnyOf, Atom, Goal, Scene, WorldState
from cogplan.world.queries import situation

if TYPE_CHECKING:
    from cogplan.planning.oneshot import PlanResult


def settle_choices(goals: Sequence[Goal], state: WorldState, scene: Scene | None = None) -> tuple[Goal, ...]:
    """A choice made stays made: an AnyOf one of whose options holds in `state` is that option, and
    of the options of one linked to an earlier stage, those furthest along (most atoms holding)
    remain: after "heat an egg", "... and put it on the table" plans only the egg heated. With the
    `scene`, of options alike but for objects in the same situation (two eggs on one counter) only
    the first is kept: they cost the same."""
    settled: list[Goal] = []
    for goal in goals:
        if not isinstance(goal, AnyOf):
            settled.append(goal)
            continue
        held = next((option for option in goal.options if state.holds_all(option)), None)
        if held is not None:
            settled.extend(a for a in held if a not in settled)
            continue
        done = [sum(state.holds(atom) for atom in option) for option in goal.options]
        furthest = [k for k, count in enumerate(done) if count == max(done) > 0] or list(range(len(done)))
        if scene is not None and goal.over:
            furthest = _unlike(goal, furthest, state, scene)
        options = tuple(goal.options[k] for k in furthest)
        over = tuple(goal.over[k] for k in furthest) if goal.over else ()
        settled.extend(_one_choice(list(options), over))
    return tuple(settled)


def _unlike(goal: AnyOf, indices: list[int], state: WorldState, scene: Scene) -> list[int]:
    """The first of each set of options that differ only by objects in the same situation."""
    seen, kept = set(), []
    for k in indices:
        chosen = sorted(goal.over[k])
        marks = {name: repr(situation(name, scene, state)) for name in chosen}
        shape = tuple(sorted((a.predicate, a.negated, tuple(marks.get(arg, arg) for arg in a.args)) for a in goal.options[k]))
        key = (tuple(sorted(marks.values())), shape)
        if key not in seen:
            seen.add(key)
            kept.append(k)
    return kept


def expand_choices(goals: Sequence[Goal], limit: int = 16) -> list[tuple[Atom, ...]] | None:
    """Every concrete goal set the AnyOf goals allow, in order; None when there are more than `limit`."""
    choices = [goal.options if isinstance(goal, AnyOf) else ((goal,),) for goal in goals]
    count = 1
    for options in choices:
        count *= len(options)
    if count > limit:
        return None
    return [tuple(dict.fromkeys(a for option in combo for a in option)) for combo in itertools.product(*choices)]


def cheapest(choices: Sequence[tuple[Atom, ...]], plan: Callable[[tuple[Atom, ...], float], PlanResult],
             timeout: float, planner: str) -> PlanResult:
    """The shortest of the plans `plan(goals, seconds left)` gives for each choice (the first on a
    tie), within `timeout` seconds; a choice that cannot be reached in time is passed over."""
    started = time.monotonic()
    best: PlanResult | None = None
    failure: Exception | None = None
    for goals in choices:
        remaining = timeout - (time.monotonic() - started)
        if remaining <= 0:
            break
        try:
            result = plan(goals, remaining)
        except (Unsolvable, PlanningTimeout) as exc:
            failure = failure or exc
            continue
        if best is None or len(result.actions) < len(best.actions):
            best = result
    if best is None:
        raise failure or PlanningTimeout(f"{planner} found no plan within {timeout:g} s")
    return best


def _one_choice(options: list[tuple[Atom, ...]], over: tuple[frozenset[str], ...] = ()) -> list[Goal]:
    # as goals.one_choice does; planning does not import the goal layer
    if len(options) == 1:
        return list(options[0])
    return [AnyOf(tuple(options), over)]
