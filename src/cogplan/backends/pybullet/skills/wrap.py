"""wrap: a timed act at a station on an item resting there, and the perception test `wrapped-up` it leaves.

There is no film to simulate: the station wraps while the item lies still on its top and the robot
stands beside it, and the physics judges both before and after the wrapping time.
"""

from __future__ import annotations

from typing import Iterable

import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import furniture_named, item_named
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import perception_test, skill
from cogplan.backends.pybullet.ticks import wait

WRAP_S = 6.0  # simulated seconds the station takes to wrap an item
AT_REST_SPEED = 0.02  # m/s: an item moving slower lies still
WRAPPED = "wrapped"  # ctx.extras key: the names of the items wrapped so far


def _check_ready(ctx: SimContext, name: str, station_name: str) -> None:
    """Fail unless the item lies still on the station's top and the robot stands beside the station."""
    item, station = item_named(ctx, name), furniture_named(ctx, station_name)
    label, where = name.replace("_", " "), station_name.replace("_", " ")
    if not perception.rests_on(ctx.world, item, station):
        raise SkillFailed(f"the {label} is not resting on the {where}")
    speed = sum(v * v for v in p.getBaseVelocity(item.body, physicsClientId=ctx.client)[0]) ** 0.5
    if speed > AT_REST_SPEED:
        raise SkillFailed(f"the {label} is moving on the {where} ({speed:.2f} m/s)")
    if perception.robot_place(ctx) != station_name:
        raise SkillFailed(f"the robot is not beside the {where}: it is at {perception.robot_place(ctx)}")


@skill("wrap")
def wrap(ctx: SimContext, name: str, station_name: str) -> Program:
    _check_ready(ctx, name, station_name)
    yield from wait(ctx, WRAP_S, f"wrapping the {name.replace('_', ' ')} at the {station_name.replace('_', ' ')}")
    _check_ready(ctx, name, station_name)
    ctx.extras.setdefault(WRAPPED, set()).add(name)
    return True


@perception_test("wrapped-up")
def _wrapped_up(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    return [(name,) for name in sorted(ctx.extras.get(WRAPPED, ()))]
