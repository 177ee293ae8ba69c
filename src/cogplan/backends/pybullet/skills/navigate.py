"""navigate: drive to a room's waypoint, a piece of furniture's approach point, a floor or the operator."""

from __future__ import annotations

import math

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.motion import go_to, wait
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill


def destination(ctx: SimContext, goal: str) -> tuple[float, float, float | None, float]:
    """Where the base drives for `goal`: x, y, heading (None: as it arrives), how far short it stops."""
    world = ctx.world
    if goal in world.furniture:
        furn = world.furniture[goal]
        x, y = world.approaches[goal]
        return x, y, math.atan2(furn.center[1] - y, furn.center[0] - x), 0.0
    if goal in world.floors:
        x, y = world.approaches[goal]  # the room's waypoint: free floor in that room
        return x, y, None, 0.0
    if goal == "user" and "user" in world.waypoints:
        x, y = world.waypoints["user"]
        return x, y, None, ctx.skill.hand_over_distance
    if goal in world.waypoints:
        x, y = world.waypoints[goal]
        return x, y, None, 0.0
    raise SkillFailed(f"{goal} has no place to drive to")


@skill("navigate")
def navigate(ctx: SimContext, start: str, goal: str) -> Program:
    x, y, yaw, short = destination(ctx, goal)
    yield from go_to(ctx, x, y, yaw, f"driving to the {goal.replace('_', ' ')}", stop_short=short)
    ctx.note_place(goal)
    yield from wait(ctx, 0.1, "arriving")
    where = perception.robot_place(ctx)
    if where != goal:
        raise SkillFailed(f"the base ended up at {where}, not at {goal}")
    return True
