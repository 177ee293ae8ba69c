"""put-in-vessel and take-from-vessel: an item into a bowl where the bowl stands, and out of it.

The bowl is a body with a bottom and a wall (world.py), so what is put in it stays there by
contact alone, and goes with the bowl when the bowl is carried.
"""

from __future__ import annotations

import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import (
    approach,
    centre_of,
    held,
    hold_offset,
    item_named,
    pick_up,
    release_at,
    support_named,
    support_of,
)
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill


def _vessel(ctx: SimContext, name: str):
    vessel = item_named(ctx, name)
    if vessel.hollow is None:
        raise SkillFailed(f"the {name} has no room inside to hold things")
    return vessel


def _inner_bottom(ctx: SimContext, vessel) -> tuple[float, float, float]:
    """The middle of the vessel's inner bottom in the world (the vessel stands upright)."""
    x, y, z = centre_of(ctx, vessel.body)
    return (x, y, z + vessel.hollow.bottom)


@skill("put-in-vessel")
def put_in_vessel(ctx: SimContext, name: str, vessel_name: str, surface_name: str) -> Program:
    item = held(ctx, name)
    vessel = _vessel(ctx, vessel_name)
    surface = support_of(ctx, vessel) or support_named(ctx, surface_name)
    spot = _inner_bottom(ctx, vessel)
    rim = p.getAABB(vessel.body, physicsClientId=ctx.client)[1][2]
    yield from approach(ctx, surface, spot[:2], spot[2], rim + hold_offset(ctx, item) + 0.08)
    yield from release_at(ctx, item, _inner_bottom(ctx, vessel), name)
    ctx.note_place(surface_name)
    if not perception.lies_in_vessel(ctx.world, item, vessel):
        raise SkillFailed(f"the {name} did not end up in the {vessel_name}")
    return True


@skill("take-from-vessel")
def take_from_vessel(ctx: SimContext, name: str, vessel_name: str, surface_name: str) -> Program:
    item = item_named(ctx, name)
    vessel = _vessel(ctx, vessel_name)
    if not perception.lies_in_vessel(ctx.world, item, vessel):
        raise SkillFailed(f"the {name} is not in the {vessel_name}")
    surface = support_of(ctx, vessel) or support_named(ctx, surface_name)
    yield from pick_up(ctx, item, surface, name)
    ctx.note_place(surface_name)
    return True
