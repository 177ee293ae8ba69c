"""take-out and put-in: an item out of an open container into the hand, and into one."""

from __future__ import annotations

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import (
    approach,
    furniture_named,
    held,
    item_named,
    pick_up,
    release_at,
    require_open,
    support_of,
)
from cogplan.backends.pybullet.placement import free_spot_in
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill


@skill("take-out")
def take_out(ctx: SimContext, name: str, container_name: str) -> Program:
    container = furniture_named(ctx, container_name)
    require_open(ctx, container)
    item = item_named(ctx, name)
    yield from pick_up(ctx, item, support_of(ctx, item) or container, name)
    ctx.note_place(container_name)
    return True


@skill("put-in")
def put_in(ctx: SimContext, name: str, container_name: str) -> Program:
    item = held(ctx, name)
    container = furniture_named(ctx, container_name)
    require_open(ctx, container)
    spot = free_spot_in(ctx.client, ctx.world, container, item)
    yield from approach(ctx, container, spot[:2], spot[2], spot[2] + 0.2)
    spot = free_spot_in(ctx.client, ctx.world, container, item)  # again: a drawer may have moved
    yield from release_at(ctx, item, spot, name)
    ctx.note_place(container_name)
    if not perception.lies_in(ctx.world, item, container):
        raise SkillFailed(f"the {name} did not end up in the {container_name}")
    return True
