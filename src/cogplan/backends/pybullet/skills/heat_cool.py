"""heat and cool: the appliance's own work, waited for, the robot not needed: the item's temperature reached.

heat follows switch-on: the running microwave heats the item and its timer stops it (appliances.py);
cool is the closed fridge chilling it. Neither moves the robot, so they run beside the robot's
steps. Both read the temperature appliances.py simulates, and fail at once if the door is open or
the item is not inside.
"""

from __future__ import annotations

from typing import Callable

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.appliances import Appliances, appliances_of
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import furniture_named, item_named
from cogplan.backends.pybullet.motion import Ticks, tick
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.world import FurnitureBody

WAIT_LIMIT_S = 60.0  # simulated seconds an item may take to get hot or cold (about 28 s to chill)


def _inside_closed(ctx: SimContext, state: Appliances, name: str, container: FurnitureBody) -> None:
    if not perception.lies_in(ctx.world, item_named(ctx, name), container):
        raise SkillFailed(f"the {name.replace('_', ' ')} is not in the {container.name}")
    if not state.is_closed(container):
        raise SkillFailed(f"the {container.name}'s door is open")


def _closed_with(ctx: SimContext, name: str, container_name: str, kind: str, verb: str):
    """The simulation and the container, checked to be one that does `verb` and to hold the item, shut."""
    state = appliances_of(ctx)
    container = furniture_named(ctx, container_name)
    if container_name not in getattr(state, kind):
        raise SkillFailed(f"the {container_name} does not {verb}")
    _inside_closed(ctx, state, name, container)
    return state, container


def wait_for(
    ctx: SimContext, state: Appliances, name: str, container: FurnitureBody, done: Callable[[], bool], verb: str
) -> Ticks:
    """Tick until `done()`, failing if the door opens or the item leaves the container meanwhile.

    The limit is on the simulated clock: with other skills running beside it, one of its ticks may
    see none of the world's steps (`tick`)."""
    label = name.replace("_", " ")
    until = ctx.sim_time_s + WAIT_LIMIT_S
    while ctx.sim_time_s < until:
        if done():
            return
        _inside_closed(ctx, state, name, container)
        yield from tick(ctx, f"{verb} the {label} ({state.temperature(name):.0f} °C)")
    raise SkillFailed(f"the {label} is still at {state.temperature(name):.0f} °C after {WAIT_LIMIT_S:.0f} s")


@skill("heat")
def heat(ctx: SimContext, name: str, oven_name: str) -> Program:
    state, oven = _closed_with(ctx, name, oven_name, "heaters", "heat")
    if not state.is_on(oven_name) and not state.is_hot(name):
        raise SkillFailed(f"the {oven_name.replace('_', ' ')} is not running")
    yield from wait_for(ctx, state, name, oven, lambda: not state.is_on(oven_name), "heating")
    return state.is_hot(name)


@skill("cool")
def cool(ctx: SimContext, name: str, fridge_name: str) -> Program:
    state, fridge = _closed_with(ctx, name, fridge_name, "coolers", "cool")
    target = state.params.cool_to
    yield from wait_for(ctx, state, name, fridge, lambda: state.temperature(name) <= target, "chilling")
    return state.is_cold(name)
