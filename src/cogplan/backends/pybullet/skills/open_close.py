"""open and close: doors and drawers by their handles, the whole robot moving with them.

The hand grasps the handle and the arm then holds still while the base drives: straight back or
forward for a drawer, round the hinge for a door (from one place the arm could not swing a door
through 90 degrees without wrapping round its edge). While the hand holds a handle, a
point-to-point constraint stands in for the grip's friction; the joint itself has no motor.
"""

from __future__ import annotations

import math
from typing import Generator

import pybullet as p

from cogplan.backends.pybullet import grasp, perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import Obstructed, SkillFailed
from cogplan.backends.pybullet.motion import (
    drive,
    go_to,
    move_hand,
    set_fingers,
    stance_for,
    tick,
    tuck,
    wait,
)
from cogplan.backends.pybullet.params import XY, XYZ, Pose2D
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.robot import top_down, wrap_angle
from cogplan.backends.pybullet.world import FurnitureBody


def door_point(furn: FurnitureBody, local: XYZ, angle: float) -> XYZ:
    """A point fixed to the door, in the world, with the hinge at `angle` (the axis points down)."""
    ox, oy, oz = furn.shape.model.moving.origin
    x, y, z = local
    c, s = math.cos(-angle), math.sin(-angle)
    return furn.to_world((ox + c * x - s * y, oy + s * x + c * y, oz + z))


def handle_point(furn: FurnitureBody, position: float) -> XYZ:
    """The handle's grasp point with the joint at `position`."""
    moving = furn.shape.model.moving
    if moving.joint_type == "revolute":
        return door_point(furn, furn.shape.handle, position)
    ox, oy, oz = moving.origin
    hx, hy, hz = furn.shape.handle
    return furn.to_world((ox + position + hx, oy + hy, oz + hz))


def _front_yaw(ctx: SimContext, furn: FurnitureBody, angle: float) -> float:
    """A top-down heading whose fingers close along the door or drawer front, so the hand clears it."""
    along = furn.yaw + math.pi / 2 - (angle if furn.shape.model.moving.joint_type == "revolute" else 0.0)
    yaw = math.atan2(math.cos(along), -math.sin(along))  # fingers close along (sin yaw, -cos yaw)
    natural = ctx.robot.commanded.yaw
    return min((yaw, wrap_angle(yaw + math.pi)), key=lambda a: abs(wrap_angle(a - natural)))


def door_stance(ctx: SimContext, furn: FurnitureBody, angle: float) -> Pose2D:
    """The base pose in front of the door's handle with the door at `angle`, facing the door."""
    hx, hy, _ = furn.shape.handle
    x, y, _ = door_point(furn, (hx + ctx.robot.params.reach + ctx.robot.params.mount_forward, hy, 0.0), angle)
    return Pose2D(x, y, wrap_angle(furn.yaw - angle + math.pi))


def _grasp_handle(
    ctx: SimContext, furn: FurnitureBody, position: float, yaw: float
) -> Generator[str, None, None]:
    handle = handle_point(furn, position)
    orn = top_down(yaw)
    yield from set_fingers(ctx, ctx.robot.params.finger_open, "opening the gripper")
    yield from move_hand(ctx, (handle[0], handle[1], handle[2] + 0.1), orn, f"reaching for the {furn.name}'s handle")
    yield from move_hand(ctx, handle, orn, "grasping the handle", speed=0.2)
    yield from set_fingers(ctx, 0.0, "grasping the handle")
    if not all(ctx.robot.fingers_touching(furn.body, link=0)):
        yield from set_fingers(ctx, ctx.robot.params.finger_open, "opening the gripper")
        raise SkillFailed(f"the fingers did not close on the {furn.name}'s handle")
    grasp.hold_handle(ctx, furn)


def _let_go(ctx: SimContext, lift: float = 0.1) -> Generator[str, None, None]:
    grasp.release_handle(ctx)
    yield from set_fingers(ctx, ctx.robot.params.finger_open, "letting go of the handle")
    hand, orn = ctx.robot.hand_pose()
    yield from move_hand(ctx, (hand[0], hand[1], hand[2] + lift), orn, "withdrawing the hand", tolerance=0.04)


PRESSING_N = 15.0  # a door or drawer pressing an item this hard is stopped by it: the item is pinned, not pushed


def swept_angle(furn: FurnitureBody, x: float, y: float) -> tuple[float, float]:
    """Where the floor at (x, y) lies round a door's hinge: the angle from the door shut towards
    where it opens, and the distance from the hinge."""
    origin = furn.shape.model.moving.origin
    lx, ly = furn.to_local_xy(x, y)
    dx, dy = lx - origin[0], ly - origin[1]
    return math.atan2(dx, dy), math.hypot(dx, dy)


def item_in_the_way(ctx: SimContext, furn: FurnitureBody, closing: bool) -> str | None:
    """The item the moving door or drawer presses on as hard as on something it cannot push aside,
    if any: for a door, on the side it moves towards (an item it swings away from is let go, not pressed)."""
    force: dict[int, float] = {}
    for contact in p.getContactPoints(bodyA=furn.body, linkIndexA=0, physicsClientId=ctx.client):
        force[contact[2]] = force.get(contact[2], 0.0) + contact[9]
    door = furn.shape.model.moving.joint_type == "revolute"
    angle = perception.joint_position(ctx.world, furn) if door else 0.0
    for item in ctx.world.items.values():
        if force.get(item.body, 0.0) <= PRESSING_N:
            continue
        if door:
            x, y, _ = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)[0]
            if (swept_angle(furn, x, y)[0] < angle) != closing:
                continue
        return item.name
    return None


def _stop_if_pressing(ctx: SimContext, furn: FurnitureBody, verb: str) -> None:
    item = item_in_the_way(ctx, furn, closing=verb == "closing")
    if item is not None:
        ctx.robot.halt()
        part = "door" if furn.shape.model.moving.joint_type == "revolute" else "drawer"
        raise Obstructed(f"the {item.replace('_', ' ')} lies in the way of the {furn.name.replace('_', ' ')}'s "
                         f"{part}: {verb} it would crush it")


def ajar_door_over(ctx: SimContext, x: float, y: float, radius: float) -> FurnitureBody | None:
    """The door left ajar whose sweep holds the floor at (x, y): what lies there is between the door
    and its carcass, where the hand cannot come down, and the door could open wider."""
    for furn in ctx.world.furniture.values():
        moving = furn.shape.model.moving
        if moving is None or moving.joint_type != "revolute":
            continue
        angle = perception.joint_position(ctx.world, furn)
        if not 0.03 < angle < moving.limits[1] - 0.4:
            continue
        swept, distance = swept_angle(furn, x, y)
        if -0.05 <= swept <= angle + 0.1 and distance <= furn.shape.handle[1] + 0.07 + radius:
            return furn
    return None


def swing_door_wide(ctx: SimContext, furn: FurnitureBody) -> Generator[str, None, None]:
    """Open a door as far as `open` does, from however far it is open now."""
    yield from _swing_door(ctx, furn, furn.shape.model.moving.limits[1] - 0.25, "opening")


def _swing_door(ctx: SimContext, furn: FurnitureBody, goal: float, verb: str) -> Generator[str, None, None]:
    """Grasp the handle and walk the base round the hinge with the door, the arm holding still; short
    of crushing an item in the door's way, stop and swing it back to where it was."""
    now = perception.joint_position(ctx.world, furn)
    stance = door_stance(ctx, furn, now)
    yield from go_to(ctx, stance.x, stance.y, stance.yaw, f"approaching the {furn.name}")
    yield from _grasp_handle(ctx, furn, now, _front_yaw(ctx, furn, now))
    dt = ctx.sim.steps_per_tick * ctx.sim.time_step

    def swing_to(target: float, feedback: str, watch: bool = True) -> Generator[str, None, None]:
        start = perception.joint_position(ctx.world, furn)
        steps = max(1, int(abs(target - start) / (ctx.skill.door_speed * dt)))
        for i in range(1, steps + 1):
            ctx.robot.drive_to(door_stance(ctx, furn, start + (target - start) * i / steps))
            yield from tick(ctx, feedback)
            if watch:
                _stop_if_pressing(ctx, furn, verb)
        for _ in range(40):
            if ctx.robot.base_arrived(0.02):
                break
            yield from tick(ctx, feedback)
            if watch:
                _stop_if_pressing(ctx, furn, verb)
        yield from wait(ctx, 0.2, feedback)

    def swing() -> Generator[str, None, None]:
        try:
            yield from swing_to(goal, f"{verb} the {furn.name}")
        except Obstructed:  # back to where it was, not left pressing on the item nor ajar
            yield from swing_to(now, f"swinging the {furn.name}'s door back", watch=False)
            raise

    yield from _by_the_handle(ctx, swing())


def _slide_drawer(ctx: SimContext, furn: FurnitureBody, goal: float, verb: str) -> Generator[str, None, None]:
    now = perception.joint_position(ctx.world, furn)
    yield from go_to_stance(ctx, furn, handle_point(furn, now)[:2])
    yield from _grasp_handle(ctx, furn, now, _front_yaw(ctx, furn, now))
    # The arm holds still and the base drives, pulling or pushing the drawer along its slide.
    pose = ctx.robot.commanded
    nx, ny = furn.normal
    shift = goal - now

    def slide() -> Generator[str, None, None]:
        try:
            yield from drive(ctx, Pose2D(pose.x + nx * shift, pose.y + ny * shift, pose.yaw),
                             f"{verb} the {furn.name}", watch=lambda: _stop_if_pressing(ctx, furn, verb))
        except Obstructed:  # back to where it was, not left pressing on the item
            yield from drive(ctx, pose, f"sliding the {furn.name} back")
            raise
        yield from wait(ctx, 0.2, f"{verb} the {furn.name}")

    yield from _by_the_handle(ctx, slide())


def _by_the_handle(ctx: SimContext, motion: Generator[str, None, None]) -> Generator[str, None, None]:
    """Run `motion` with the handle held, then let go and withdraw the arm, also when an item in
    the way stopped it (that is then raised); another failure lets go of the handle only."""
    stopped: Obstructed | None = None
    try:
        yield from motion
    except Obstructed as obstructed:
        stopped = obstructed
    finally:
        grasp.release_handle(ctx)
    yield from _let_go(ctx)
    yield from tuck(ctx, "withdrawing the arm")
    if stopped is not None:
        raise stopped


def go_to_stance(ctx: SimContext, furn: FurnitureBody, target_xy: XY) -> Generator[str, None, None]:
    stance = stance_for(ctx, furn, target_xy)
    yield from go_to(ctx, stance.x, stance.y, stance.yaw, f"approaching the {furn.name}")


def _articulated(ctx: SimContext, name: str) -> FurnitureBody:
    furn = ctx.world.furniture.get(name)
    if furn is None:
        raise SkillFailed(f"there is no {name} in the simulation")
    if furn.shape.model.moving is None:
        raise SkillFailed(f"the {name} has nothing to open or close")
    if perception.held_item(ctx.world, ctx.robot) is not None:
        raise SkillFailed("the hand is not empty")
    return furn


@skill("open")
def open_container(ctx: SimContext, name: str) -> Program:
    furn = _articulated(ctx, name)
    moving = furn.shape.model.moving
    if moving.joint_type == "revolute":
        yield from swing_door_wide(ctx, furn)
    else:
        yield from _slide_drawer(ctx, furn, moving.limits[1] - 0.02, "opening")
    position = perception.joint_position(ctx.world, furn)
    if not perception.is_open(ctx.world, furn, ctx.skill):
        raise SkillFailed(f"the {name} is still closed (joint at {position:.2f})")
    ctx.note_place(name)
    return True


@skill("close")
def close_container(ctx: SimContext, name: str) -> Program:
    furn = _articulated(ctx, name)
    if furn.shape.model.moving.joint_type == "revolute":
        yield from _swing_door(ctx, furn, 0.0, "closing")
    else:
        yield from _slide_drawer(ctx, furn, 0.0, "closing")
    position = perception.joint_position(ctx.world, furn)
    if position > 0.03:
        raise SkillFailed(f"the {name} did not shut (joint at {position:.2f})")
    ctx.note_place(name)
    return True
