"""pick and place: an item off a surface (a floor included) into the hand, and down onto one."""

from __future__ import annotations

import math

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import (
    approach,
    centre_of,
    held,
    Support,
    hold_offset,
    item_named,
    pick_up,
    release_at,
    support_named,
    support_of,
)
from cogplan.backends.pybullet.placement import free_spot_on, free_spot_on_floor
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.skills.open_close import ajar_door_over, swing_door_wide
from cogplan.backends.pybullet.world import Floor
from cogplan.backends.pybullet.items import ItemBody


@skill("pick")
def pick(ctx: SimContext, name: str, surface_name: str) -> Program:
    """Pick the item up from the surface the action names; fail when it is not there, so that the
    executor replans from what is perceived rather than the skill fetching it from elsewhere."""
    item = item_named(ctx, name)
    support = support_named(ctx, surface_name)
    found = support_of(ctx, item)
    if found is None or found.name != support.name:
        where = f"on the {found.name.replace('_', ' ')}" if found is not None else "nowhere the robot can reach"
        raise SkillFailed(f"the {name.replace('_', ' ')} is not on the {surface_name.replace('_', ' ')}: it is {where}")
    if isinstance(support, Floor):
        x, y, _ = centre_of(ctx, item.body)
        door = ajar_door_over(ctx, x, y, max(item.extents[:2]) / 2)
        if door is not None:
            label = name.replace("_", " ")
            ctx.note_incident("recovery", f"the {door.name.replace('_', ' ')} was opened wider: the {label} lay "
                                          f"between its door and the {door.name.replace('_', ' ')}")
            yield from swing_door_wide(ctx, door)
    yield from pick_up(ctx, item, support, name)
    return True


def resting_on(ctx: SimContext, item: ItemBody, support: Support) -> bool:
    if isinstance(support, Floor):
        return perception.rests_on_floor(ctx.world, item, support)
    return perception.rests_on(ctx.world, item, support)


@skill("place")
def place(ctx: SimContext, name: str, surface_name: str) -> Program:
    item = held(ctx, name)
    surface = support_named(ctx, surface_name)
    if isinstance(surface, Floor):
        pose, ahead = ctx.robot.base_pose(), ctx.robot.params.reach + ctx.robot.params.mount_forward
        near = (pose.x + math.cos(pose.yaw) * ahead, pose.y + math.sin(pose.yaw) * ahead)
        spot = free_spot_on_floor(ctx.client, ctx.world, surface, item, ctx.grid(), near)
    else:
        spot = free_spot_on(ctx.client, ctx.world, surface, item)
    yield from approach(ctx, surface, spot[:2], spot[2], spot[2] + hold_offset(ctx, item) + 0.08)
    yield from release_at(ctx, item, spot, name)
    ctx.note_place(surface_name)
    if perception.item_held(ctx.world, ctx.robot, item):
        raise SkillFailed(f"the {name} stuck to the gripper")
    if not resting_on(ctx, item, surface):
        raise SkillFailed(f"the {name} is not resting on the {surface_name.replace('_', ' ')}")
    return True
