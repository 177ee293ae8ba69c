"""What the manipulation skills share: finding bodies by name, approaching, grasping, lifting, setting down.

Each helper is a generator over ticks like the motion primitives it is made of, and raises
`SkillFailed` when the physics does not do what it needs (the fingers miss, the item does not rise).
"""

from __future__ import annotations

import math
from typing import Callable, Generator, Sequence, Union

import numpy as np
import pybullet as p

from cogplan.backends.pybullet import grasp, perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed, Unreachable
from cogplan.backends.pybullet.motion import (
    floor_stance,
    go_to,
    let_go,
    lift,
    mount_for,
    move_hand,
    set_fingers,
    stance_for,
    tuck,
    wait,
)
from cogplan.backends.pybullet.params import XY, XYZ, Pose2D
from cogplan.backends.pybullet.robot import top_down, wrap_angle
from cogplan.backends.pybullet.traffic import stance_past_robots
from cogplan.backends.pybullet.world import Floor, FurnitureBody
from cogplan.backends.pybullet.items import ItemBody

Ticks = Generator[str, None, None]
Support = Union[FurnitureBody, Floor]


def item_named(ctx: SimContext, name: str) -> ItemBody:
    if name not in ctx.world.items:
        raise SkillFailed(f"there is no {name} in the simulation")
    return ctx.world.items[name]


def furniture_named(ctx: SimContext, name: str) -> FurnitureBody:
    if name not in ctx.world.furniture:
        raise SkillFailed(f"there is no {name} in the simulation")
    return ctx.world.furniture[name]


def support_named(ctx: SimContext, name: str) -> Support:
    """A surface to act on: a piece of furniture or a room's floor."""
    if name in ctx.world.floors:
        return ctx.world.floors[name]
    return furniture_named(ctx, name)


def held(ctx: SimContext, name: str) -> ItemBody:
    item = item_named(ctx, name)
    if not perception.item_held(ctx.world, ctx.robot, item):
        raise SkillFailed(f"the robot is not holding the {name}")
    return item


def require_empty_hand(ctx: SimContext) -> None:
    if perception.held_item(ctx.world, ctx.robot) is not None:
        raise SkillFailed("the hand is not empty")


def require_open(ctx: SimContext, container: FurnitureBody) -> None:
    if not perception.is_open(ctx.world, container, ctx.skill):
        raise SkillFailed(f"the {container.name} is closed")


def support_of(ctx: SimContext, item: ItemBody) -> Support | None:
    """What the item really rests on or lies in now, whatever the plan says (a vessel's support for
    an item in a vessel)."""
    world = ctx.world
    vessel = perception.vessel_holding(world, item)
    if vessel is not None:
        item = vessel
    for furn in world.furniture.values():
        if perception.rests_on(world, item, furn) or perception.lies_in(world, item, furn):
            return furn
    for floor in world.floors.values():
        if perception.rests_on_floor(world, item, floor):
            return floor
    return None


def centre_of(ctx: SimContext, body: int) -> tuple[float, float, float]:
    return p.getBasePositionAndOrientation(body, physicsClientId=ctx.client)[0]


def hold_offset(ctx: SimContext, item: ItemBody) -> float:
    """Height of the hand's grasp point above the held item's bottom."""
    lo, _ = p.getAABB(item.body, physicsClientId=ctx.client)
    return ctx.robot.hand_pose()[0][2] - lo[2]


def approach(
    ctx: SimContext, support: Support, target_xy: XY, low: float, high: float, reach: float | None = None,
    tried: Sequence[Pose2D] = (), hand_fits: Callable[[float], bool] | None = None,
) -> Generator[str, None, Pose2D]:
    """Drive to a stance for work at `target_xy` between heights `low` and `high`, and set the
    torso lift for it: closer in when the hand must go high, anywhere free on a floor (unlike the
    stances `tried` there, where `hand_fits`). Returns the stance."""
    params = ctx.robot.params
    mount = mount_for(ctx, low)
    if reach is None and high - mount > 0.45:
        reach = params.reach - 0.1  # the arm reaches higher nearer its base
    label = f"approaching the {support.name.replace('_', ' ')}"
    if isinstance(support, Floor):
        stance = floor_stance(ctx, target_xy, reach, tried, hand_fits)
    else:  # robots that worked here before may stand where this one would: the idle ones make room
        stance = yield from stance_past_robots(ctx, lambda grid: stance_for(ctx, support, target_xy, reach, grid), label)
    yield from go_to(ctx, stance.x, stance.y, stance.yaw, label)
    if abs(mount - ctx.robot.mount) > 1e-3:
        yield from lift(ctx, mount, "lowering the torso" if mount < ctx.robot.mount else "raising the torso")
    ctx.note_place(support.name)
    return stance


NUDGED = 0.15  # an item on the floor this near where a pick failed lies as it did (a failed grasp may push it)
HAND_HALF_LENGTH = 0.105  # the Panda hand's half-length along the fingers' travel
HAND_HALF_WIDTH = 0.03  # and its half-width across it
WRIST_RADIUS = 0.05  # the wrist's, just above the hand


def hand_fits(ctx: SimContext, item: ItemBody, base_yaw: float) -> bool:
    """Whether the open hand, gripping the item as it would with the base facing `base_yaw`,
    comes down round it clear of everything but the item and the floor: rays along the hand's
    footprint at the fingertips' height and at the hand's."""
    if item.hollow is not None:
        return True  # a vessel is pinched at its rim, wherever that is: no heading to prefer
    yaw = _grasp_yaw(ctx, item, base_yaw)
    lo, hi = p.getAABB(item.body, physicsClientId=ctx.client)
    cx, cy, _ = centre_of(ctx, item.body)
    along = np.array([math.sin(yaw), -math.cos(yaw)])  # the fingers close along this
    across = np.array([-along[1], along[0]])
    start = max(item.extents[0], item.extents[1]) / 2 + 0.003
    grip = max(lo[2] + 0.015, hi[2] - 0.035)
    starts, ends = [], []
    levels = (  # the fingers, the hand, the wrist above it: height, half-length along, half-width across
        (grip, ctx.robot.params.finger_open + 0.015, 0.01),
        (grip + 0.06, HAND_HALF_LENGTH, HAND_HALF_WIDTH),
        (grip + 0.14, WRIST_RADIUS, WRIST_RADIUS),
    )
    for z, length, width in levels:
        for side in (1.0, -1.0):
            for offset in (-width, 0.0, width):
                base = np.array([cx, cy]) + across * offset
                starts.append((*(base + along * side * start), z))
                ends.append((*(base + along * side * length), z))
    ignored = {item.body, ctx.world.floor, ctx.robot.body}
    hits = p.rayTestBatch(starts, ends, physicsClientId=ctx.client)
    return all(hit[0] < 0 or hit[0] in ignored for hit in hits)


def _grasp_yaw(ctx: SimContext, item: ItemBody, natural: float) -> float:
    """The hand's heading that closes the fingers across the item's narrowest horizontal side."""
    if item.shape in ("cylinder", "sphere"):
        return natural
    orn = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)[1]
    item_yaw = p.getEulerFromQuaternion(orn)[2]
    ex, ey = item.extents[0], item.extents[1]
    # Fingers close along (sin yaw, -cos yaw): across local x needs yaw = item_yaw + pi/2.
    base = item_yaw + (math.pi / 2 if ex <= ey else 0.0)
    return nearest_heading(base, natural)


def nearest_heading(yaw: float, natural: float) -> float:
    """`yaw` or `yaw + pi` (the same grip), whichever turns the wrist least from `natural`."""
    options = [yaw + k * math.pi for k in (-2, -1, 0, 1, 2)]
    return wrap_angle(min(options, key=lambda a: abs(wrap_angle(a - natural))))


def closing_along(direction_xy: XY, natural: float) -> float:
    """The heading whose fingers close along `direction_xy`."""
    dx, dy = direction_xy
    return nearest_heading(math.atan2(dx, -dy), natural)


def rim_grasp(ctx: SimContext, vessel: ItemBody) -> tuple[tuple[float, float, float], float]:
    """Where to pinch a vessel's wall, and the heading: on the side away from what lies in it,
    else on the side facing the robot, the fingers closing across the wall."""
    world = ctx.world
    cx, cy, _ = centre_of(ctx, vessel.body)
    _, hi = p.getAABB(vessel.body, physicsClientId=ctx.client)
    contents = [centre_of(ctx, i.body) for i in world.items.values() if perception.lies_in_vessel(world, i, vessel)]
    base = ctx.robot.base_pose()
    direction = np.array([base.x - cx, base.y - cy])
    if contents:
        shift = np.array([cx, cy]) - np.mean([c[:2] for c in contents], axis=0)
        if np.linalg.norm(shift) > 0.01:
            direction = shift
    # Pinch the middle of the flat wall piece nearest that side.
    yaw = p.getEulerFromQuaternion(p.getBasePositionAndOrientation(vessel.body, physicsClientId=ctx.client)[1])[2]
    piece = 2 * math.pi / vessel.hollow.segments
    angle = yaw + round((math.atan2(direction[1], direction[0]) - yaw) / piece) * piece
    direction = np.array([math.cos(angle), math.sin(angle)])
    ring = vessel.extents[0] / 2 - vessel.hollow.wall / 2
    point = (cx + direction[0] * ring, cy + direction[1] * ring, hi[2] - 0.015)
    return point, closing_along(direction, ctx.robot.commanded.yaw)


def grasp_item(ctx: SimContext, item: ItemBody, label: str) -> Ticks:
    """Pre-grasp above the item, descend, close the fingers and hold it if both fingers touch.

    A vessel is pinched at its rim; an item lying in a vessel is gripped with the fingers closing
    along the vessel's wall, so that neither finger comes down on it.
    """
    robot, c, params = ctx.robot, ctx.client, ctx.skill
    lo, hi = p.getAABB(item.body, physicsClientId=c)
    if item.hollow is not None:
        target, yaw = rim_grasp(ctx, item)
        width = item.hollow.wall / 2 + 0.016
    else:
        centre = centre_of(ctx, item.body)
        target = (centre[0], centre[1], max(lo[2] + 0.015, hi[2] - 0.035))
        yaw = _grasp_yaw(ctx, item, robot.commanded.yaw)
        vessel = perception.vessel_holding(ctx.world, item)
        if vessel is not None:
            vx, vy, _ = centre_of(ctx, vessel.body)
            offset = (centre[0] - vx, centre[1] - vy)
            if math.hypot(*offset) > 0.005:
                yaw = closing_along((-offset[1], offset[0]), robot.commanded.yaw)
        width = min(robot.params.finger_open, min(item.extents[0], item.extents[1]) / 2 + 0.015)
    orn = top_down(yaw)
    yield from set_fingers(ctx, width, f"opening the gripper for the {label}")
    above = (target[0], target[1], hi[2] + params.pregrasp_height)
    yield from move_hand(ctx, above, orn, f"reaching over the {label}")
    yield from move_hand(ctx, target, orn, f"lowering onto the {label}", speed=0.2)
    yield from set_fingers(ctx, 0.0, f"closing the fingers on the {label}")
    left, right = robot.fingers_touching(item.body)
    if not (left and right):
        yield from set_fingers(ctx, robot.params.finger_open, "opening the gripper")
        yield from move_hand(ctx, above, orn, "backing off")
        raise SkillFailed(f"the fingers did not close on the {label} (left touches: {left}, right: {right})")
    grasp.hold(ctx, item)


def lift_and_check(ctx: SimContext, item: ItemBody, label: str) -> Ticks:
    """Raise the grasped item, check that it rose in both fingers, and carry it tucked."""
    c, params = ctx.client, ctx.skill
    z0 = centre_of(ctx, item.body)[2]
    hand, orn = ctx.robot.hand_pose()
    yield from move_hand(ctx, (hand[0], hand[1], hand[2] + params.lift_height), orn, f"lifting the {label}", speed=0.25)
    yield from wait(ctx, 0.1, f"lifting the {label}")
    z1 = centre_of(ctx, item.body)[2]
    if z1 - z0 < params.min_lift or not all(ctx.robot.fingers_touching(item.body)):
        grasp.release(ctx)
        raise SkillFailed(f"the {label} did not rise with the hand ({(z1 - z0) * 100:.0f} cm)")
    yield from tuck(ctx, f"carrying the {label}")
    if not perception.item_held(ctx.world, ctx.robot, item):
        grasp.release(ctx)
        raise SkillFailed(f"the {label} slipped out of the gripper")


def pick_up(ctx: SimContext, item: ItemBody, support: Support, label: str) -> Ticks:
    """Approach the item where it is, grasp it and lift it.

    An item on the floor is approached from where the hand fits down round it; one that could
    not be picked from a stance is approached from another the next time (a retry or a replan),
    while it lies within `NUDGED` of where it did; when every stance was tried, the skill says
    plainly that the item cannot be reached.
    """
    require_empty_hand(ctx)
    centre = centre_of(ctx, item.body)
    lo, hi = p.getAABB(item.body, physicsClientId=ctx.client)
    failed = ctx.tried_stances.setdefault(item.name, [])
    tried = [stance for (x, y), stance in failed if math.hypot(x - centre[0], y - centre[1]) < NUDGED]
    fits = (lambda yaw: hand_fits(ctx, item, yaw)) if isinstance(support, Floor) else None
    try:
        stance = yield from approach(ctx, support, centre[:2], lo[2], hi[2] + ctx.skill.pregrasp_height, tried=tried,
                                     hand_fits=fits)
    except Unreachable as unreachable:
        where = f"({centre[0]:.2f}, {centre[1]:.2f}) on the {support.name.replace('_', ' ')}"
        raise Unreachable(f"the {label} at {where} cannot be reached: {unreachable}") from None
    if tried and isinstance(support, Floor):
        ctx.note_incident("recovery", f"the {label} was approached from another side, {len(tried)} approach(es) "
                                      f"having failed")
    try:
        yield from grasp_item(ctx, item, label)
        yield from lift_and_check(ctx, item, label)
    except SkillFailed:
        if isinstance(support, Floor):
            failed.append((centre[:2], stance))
        raise
    ctx.note_place(support.name)


def release_at(ctx: SimContext, item: ItemBody, spot: XYZ, label: str) -> Ticks:
    """Lower the held item until its bottom is just over `spot` (x, y, support height), centred on
    it, and let go; then withdraw the hand and tuck the arm."""
    params = ctx.skill
    offset = hold_offset(ctx, item)
    hand, orn = ctx.robot.hand_pose()
    centre = centre_of(ctx, item.body)
    dx, dy = centre[0] - hand[0], centre[1] - hand[1]  # a vessel is held at its rim, off its centre
    orn = top_down(p.getEulerFromQuaternion(orn)[2])
    x, y, z = spot[0] - dx, spot[1] - dy, spot[2]
    yield from move_hand(ctx, (x, y, z + offset + 0.08), orn, f"moving the {label} over its place")
    yield from move_hand(ctx, (x, y, z + offset + params.place_clearance), orn, f"lowering the {label}", speed=0.15)
    grasp.release(ctx)
    yield from let_go(ctx, item.body, f"letting go of the {label}")
    yield from wait(ctx, 0.2, f"letting go of the {label}")
    hand, _ = ctx.robot.hand_pose()
    yield from move_hand(ctx, (hand[0], hand[1], hand[2] + 0.12), orn, "withdrawing the hand", tolerance=0.03)
    yield from tuck(ctx, "withdrawing the arm")
    yield from wait(ctx, 0.3, f"checking the {label}")
