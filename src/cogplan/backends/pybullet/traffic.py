"""Robots sharing one floor: a robot waits for a spot or a way another takes, and asks an idle one to make room.

A robot at work moves on when its plan says; an idle one (no skill under way, `SimContext.busy`)
is sent a short way aside along free floor. The other robots are in each robot's floor grid
(`SimContext.grid`), so paths go round them; these waits are for when no way round is left.
"""

from __future__ import annotations

import math
from typing import Callable, Generator, Sequence

from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed, Unreachable
from cogplan.backends.pybullet.navigation import Grid, line_free, plan_path
from cogplan.backends.pybullet.params import XY, Pose2D
from cogplan.backends.pybullet.ticks import Ticks, tick, wait

ROOM_WAIT_S = 90.0  # the longest a robot waits for another to leave the spot it drives to
GIVE_WAY_S = 1.0  # a robot whose path another robot crosses waits this long, then plans its way again
GIVE_WAY_TIMES = 40


def wait_for_room(ctx: SimContext, x: float, y: float, feedback: str) -> Ticks:
    """Wait while another robot stands where this one is to stop, so that two never share a spot. A robot
    at work there moves on when its plan says; an idle one is asked to make room (`make_room`). The wait
    is cut off after `ROOM_WAIT_S`."""
    def in_the_way() -> list:
        return [other for other in ctx.others()
                if math.hypot(other.robot.base_pose().x - x, other.robot.base_pose().y - y) < 2.2 * other.robot.params.radius]

    if not in_the_way():
        return
    until = ctx.sim_time_s + ROOM_WAIT_S
    while blockers := in_the_way():
        if ctx.sim_time_s >= until:
            raise SkillFailed(f"{feedback}: another robot has stood there for {ROOM_WAIT_S:.0f} s")
        for other in blockers:
            if not other.busy:
                make_room(other, (x, y), ctx)
        yield from tick(ctx, f"{feedback}: waiting for another robot to make room")


def clear_the_way(ctx: SimContext, way: Sequence[tuple[float, float]]) -> None:
    """Ask each idle robot standing on `way` to make room (a robot at work moves on by its plan)."""
    for other in ctx.others():
        pose = other.robot.base_pose()
        near = min(way, key=lambda point: math.hypot(point[0] - pose.x, point[1] - pose.y), default=None)
        if not other.busy and near is not None and math.hypot(near[0] - pose.x, near[1] - pose.y) < 3 * other.robot.params.radius:
            make_room(other, near, ctx)


def make_room(idle: SimContext, spot: tuple[float, float], asking: SimContext) -> None:
    """Send an idle robot a short way off `spot`, along free floor, clear of the robot asking and the others."""
    robot = idle.robot
    if robot.goal != robot.commanded:
        return  # already on its way
    here = robot.base_pose()
    grid = idle.grid(robots=False)
    others = [other.robot.base_pose() for other in idle.others()]
    for distance in (1.0, 1.4, 1.8):
        for k in range(8):
            angle = math.atan2(here.y - spot[1], here.x - spot[0]) + k * math.pi / 4 * (1 if k % 2 else -1)
            tx, ty = spot[0] + distance * math.cos(angle), spot[1] + distance * math.sin(angle)
            clear = all(math.hypot(tx - o.x, ty - o.y) > 2.5 * robot.params.radius for o in others)
            if clear and grid.free(tx, ty) and line_free(grid, (here.x, here.y), (tx, ty)):
                robot.drive_to(Pose2D(tx, ty, here.yaw))
                idle.note_incident("recovery", f"{idle.name or 'a robot'} stood where {asking.name or 'another'} "
                                   "was going and moved aside")
                return


def path_past_robots(ctx: SimContext, start: XY, goal: XY, feedback: str) -> Generator[str, None, list]:
    """A collision-free path from `start` to `goal`; while only other robots block every way (a doorway one
    drives through), wait for them to move on, up to `ROOM_WAIT_S`."""
    until = ctx.sim_time_s + ROOM_WAIT_S
    while True:
        path = plan_path(ctx.grid(), start, goal)
        if path is not None:
            return path
        if not ctx.other_robots() or plan_path(ctx.grid(robots=False), start, goal) is None:
            raise SkillFailed(f"{feedback}: no collision-free path to ({goal[0]:.2f}, {goal[1]:.2f})")
        if ctx.sim_time_s >= until:
            raise SkillFailed(f"{feedback}: other robots have blocked the way for {ROOM_WAIT_S:.0f} s")
        clear_the_way(ctx, plan_path(ctx.grid(robots=False), start, goal) or [])
        yield from wait(ctx, 0.5, f"{feedback}: waiting for another robot to pass")


def stance_past_robots(ctx: SimContext, stance_at: Callable[[Grid], Pose2D], feedback: str) -> Generator[str, None, Pose2D]:
    """`stance_at(ctx.grid())`, a stance to work from; while only other robots stand on every free one (robots
    that worked there before, at a dock they share), ask the idle ones near it to make room and wait for them,
    up to `ROOM_WAIT_S`."""
    until = ctx.sim_time_s + ROOM_WAIT_S
    while True:
        try:
            return stance_at(ctx.grid())
        except Unreachable:
            if not ctx.other_robots() or ctx.sim_time_s >= until:
                raise
            free = stance_at(ctx.grid(robots=False))  # raises when the robots are not all that is in the way
        for other in ctx.others():
            pose = other.robot.base_pose()
            if not other.busy and math.hypot(pose.x - free.x, pose.y - free.y) < 4 * other.robot.params.radius:
                make_room(other, (free.x, free.y), ctx)
        yield from wait(ctx, 0.5, f"{feedback}: waiting for another robot to make room")
