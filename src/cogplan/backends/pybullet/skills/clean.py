"""clean: wipe a surface's dirt marks off with a held sponge, pressing it down on each mark."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import approach, furniture_named, held, hold_offset
from cogplan.backends.pybullet.motion import move_hand, tuck
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.robot import top_down
from cogplan.backends.pybullet.world import FurnitureBody
from cogplan.backends.pybullet.items import ItemBody


def wipe_marks(ctx: SimContext, surface: FurnitureBody, sponge: ItemBody) -> None:
    """Remove the marks under the sponge's footprint when its bottom is at the surface."""
    c = ctx.client
    lo, hi = p.getAABB(sponge.body, physicsClientId=c)
    if lo[2] - surface.shape.top > 0.012:
        return
    reach = ctx.skill.mark_reach
    kept = []
    for mark in ctx.world.marks.get(surface.name, []):
        x, y, _ = p.getBasePositionAndOrientation(mark, physicsClientId=c)[0]
        if lo[0] - reach <= x <= hi[0] + reach and lo[1] - reach <= y <= hi[1] + reach:
            p.removeBody(mark, physicsClientId=c)
        else:
            kept.append(mark)
    ctx.world.marks[surface.name] = kept


@skill("clean")
def clean(ctx: SimContext, surface_name: str, tool_name: str) -> Program:
    sponge = held(ctx, tool_name)
    surface = furniture_named(ctx, surface_name)
    c = ctx.client
    top = surface.shape.top
    if ctx.world.marks.get(surface_name):
        centre = surface.to_world((surface.depth / 2 - 0.15, 0.0, 0.0))
        yield from approach(ctx, surface, centre[:2], top, top + 0.2, reach=0.4)
    offset = hold_offset(ctx, sponge)
    orn = top_down(p.getEulerFromQuaternion(ctx.robot.hand_pose()[1])[2])
    travel = top + offset + 0.13
    wipe = top + offset + ctx.skill.wipe_height
    lateral = np.array([-math.sin(surface.yaw), math.cos(surface.yaw)])  # along the front edge
    while ctx.world.marks.get(surface_name):
        mark = ctx.world.marks[surface_name][0]
        x, y, _ = p.getBasePositionAndOrientation(mark, physicsClientId=c)[0]
        yield from move_hand(ctx, (x, y, travel), orn, f"moving the {tool_name} over a mark")
        yield from move_hand(ctx, (x, y, wipe), orn, f"pressing the {tool_name} down", speed=0.2, tolerance=0.02)
        for sign in (1, -1, 1, 0):
            px, py = np.array([x, y]) + lateral * 0.04 * sign
            yield from move_hand(ctx, (px, py, wipe), orn, f"wiping the {surface_name}", speed=0.2, tolerance=0.02)
            wipe_marks(ctx, surface, sponge)
        if mark in ctx.world.marks.get(surface_name, []):
            raise SkillFailed(f"the {tool_name} did not reach a mark on the {surface_name}")
        yield from move_hand(ctx, (x, y, travel), orn, f"lifting the {tool_name}", tolerance=0.03)
    yield from tuck(ctx, "withdrawing the arm")
    ctx.note_place(surface_name)
    if not perception.item_held(ctx.world, ctx.robot, sponge):
        raise SkillFailed(f"the {tool_name} was lost while wiping")
    return not ctx.world.marks.get(surface_name)
