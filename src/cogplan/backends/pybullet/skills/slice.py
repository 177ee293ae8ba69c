"""slice: cut an item lying on a surface with the held knife, into slices that stay on the surface.

The knife is held across its middle, so its blade end reaches past the fingers: the hand brings
that end over the item and moves it straight down through it to the surface (knife and item
pass through one another, as a blade cuts). Once the blade's edge is below the item's middle
with the item's centre under it, the item's body is replaced by round slices lying to either
side of the cut; the item's name then stands for the first slice.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.appliances import appliances_of
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import approach, centre_of, held, item_named, support_named, support_of
from cogplan.backends.pybullet.motion import move_hand, tuck, wait
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.robot import top_down
from cogplan.backends.pybullet.world import FurnitureBody
from cogplan.backends.pybullet.items import ITEM_FRICTION, ItemBody

SLICES = 2
TIP_INSET = 0.03  # the part of the blade that cuts: this far in from the knife's end
FLESH = (0.95, 0.55, 0.45, 1.0)  # the cut face on top of each slice


def _blade_point(ctx: SimContext, knife: ItemBody, sign: int) -> tuple[float, float, float]:
    """A point of the blade's edge near one end, in the hand's frame (fixed while it is held)."""
    c = ctx.client
    long_axis = 0 if knife.extents[0] >= knife.extents[1] else 1
    local = [0.0, 0.0, -knife.extents[2] / 2]
    local[long_axis] = sign * (knife.extents[long_axis] / 2 - TIP_INSET)
    kpos, korn = p.getBasePositionAndOrientation(knife.body, physicsClientId=c)
    world = p.multiplyTransforms(kpos, korn, local, (0, 0, 0, 1))[0]
    hpos, horn = ctx.robot.hand_pose()
    inv = p.invertTransform(hpos, horn)
    return p.multiplyTransforms(inv[0], inv[1], world, (0, 0, 0, 1))[0]


def _hand_for(blade_in_hand, orn, point) -> np.ndarray:
    """Where the hand goes so that the blade point is at `point`, with the hand at `orn`."""
    offset = p.multiplyTransforms((0, 0, 0), orn, blade_in_hand, (0, 0, 0, 1))[0]
    return np.asarray(point) - np.asarray(offset)


def _cut_across(ctx: SimContext, knife: ItemBody) -> np.ndarray:
    """The horizontal unit vector across the blade: the way the slices fall apart."""
    orn = p.getBasePositionAndOrientation(knife.body, physicsClientId=ctx.client)[1]
    yaw = p.getEulerFromQuaternion(orn)[2]
    if knife.extents[0] < knife.extents[1]:
        yaw += math.pi / 2
    return np.array([-math.sin(yaw), math.cos(yaw)])


def _blade_through(ctx: SimContext, knife: ItemBody, item: ItemBody, centre) -> bool:
    """The knife's edge is below the item's middle and the item's centre is under the blade."""
    c = ctx.client
    kpos, korn = p.getBasePositionAndOrientation(knife.body, physicsClientId=c)
    inv = p.invertTransform(kpos, korn)
    local = p.multiplyTransforms(inv[0], inv[1], centre, (0, 0, 0, 1))[0]
    half = np.asarray(knife.extents) / 2
    radius = min(item.extents[0], item.extents[1]) / 2
    inside = abs(local[0]) <= half[0] + radius / 2 and abs(local[1]) <= half[1] + radius / 2
    return inside and p.getAABB(knife.body, physicsClientId=c)[0][2] < centre[2]


def _passing_through(ctx: SimContext, knife: ItemBody, item: ItemBody, passing: bool) -> None:
    """Let the knife and the hand pass through the item while it is cut, or stop them again."""
    c = ctx.client
    p.setCollisionFilterPair(knife.body, item.body, -1, -1, int(not passing), physicsClientId=c)
    for link in range(-1, p.getNumJoints(ctx.robot.body, physicsClientId=c)):
        p.setCollisionFilterPair(ctx.robot.body, item.body, link, -1, int(not passing), physicsClientId=c)


def _slice_bodies(ctx: SimContext, item: ItemBody, surface: FurnitureBody, centre, across) -> list[ItemBody]:
    """Round slices of the item's volume and mass, lying flat on the surface on both sides of the cut."""
    c = ctx.client
    radius = 0.9 * min(item.extents[0], item.extents[1]) / 2
    volume = math.pi / 6 * float(np.prod(item.extents)) if item.shape == "sphere" else float(np.prod(item.extents))
    thickness = max(0.02, volume / SLICES / (math.pi * radius * radius))
    mass = p.getDynamicsInfo(item.body, -1, physicsClientId=c)[0] / SLICES
    rgba = p.getVisualShapeData(item.body, physicsClientId=c)[0][7]
    gap = radius + 0.02
    offsets = [(i - (SLICES - 1) / 2) * 2 * gap for i in range(SLICES)] if SLICES > 1 else [0.0]
    bodies = []
    for k, offset in enumerate(offsets):
        x, y = np.asarray(centre[:2]) + across * (offset if SLICES > 1 else gap)
        collision = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=thickness, physicsClientId=c)
        visual = p.createVisualShapeArray(
            [p.GEOM_CYLINDER, p.GEOM_CYLINDER], radii=[radius, radius * 0.85], lengths=[thickness, 0.002],
            rgbaColors=[rgba, FLESH], visualFramePositions=[[0, 0, 0], [0, 0, thickness / 2 + 0.0008]], physicsClientId=c,
        )
        body = p.createMultiBody(mass, collision, visual, [x, y, surface.shape.top + thickness / 2 + 0.001],
                                 physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=ITEM_FRICTION, spinningFriction=0.002, rollingFriction=0.0005,
                         physicsClientId=c)
        extents = (2 * radius, 2 * radius, thickness)
        bodies.append(ItemBody(item.name if k == 0 else f"{item.name} slice {k + 1}", body, "cylinder", extents))
    return bodies


@skill("slice")
def slice_item(ctx: SimContext, name: str, surface_name: str, knife_name: str) -> Program:
    state = appliances_of(ctx)
    knife = held(ctx, knife_name)
    item = item_named(ctx, name)
    label = name.replace("_", " ")
    if state.is_sliced(name):
        return True
    surface = support_of(ctx, item) or support_named(ctx, surface_name)
    if not isinstance(surface, FurnitureBody) or not perception.rests_on(ctx.world, item, surface):
        raise SkillFailed(f"the {label} is not lying on the {surface_name.replace('_', ' ')}")
    centre = centre_of(ctx, item.body)
    top = p.getAABB(item.body, physicsClientId=ctx.client)[1][2]
    yield from approach(ctx, surface, centre[:2], surface.shape.top, top + 0.15)
    orn = top_down(p.getEulerFromQuaternion(ctx.robot.hand_pose()[1])[2])
    base = ctx.robot.base_pose()
    # Cut with whichever end of the blade leaves the hand nearer the base.
    ends = [_blade_point(ctx, knife, sign) for sign in (1, -1)]
    blade = min(ends, key=lambda e: np.hypot(*(_hand_for(e, orn, centre)[:2] - (base.x, base.y))))
    above = _hand_for(blade, orn, (centre[0], centre[1], top + 0.04))
    bottom = _hand_for(blade, orn, (centre[0], centre[1], surface.shape.top + 0.004))
    yield from move_hand(ctx, above, orn, f"holding the {knife_name} over the {label}")
    _passing_through(ctx, knife, item, True)
    try:
        yield from move_hand(ctx, bottom, orn, f"cutting the {label}", speed=0.08, tolerance=0.01)
        through = _blade_through(ctx, knife, item, centre_of(ctx, item.body))
    finally:
        _passing_through(ctx, knife, item, False)
    if not through:
        raise SkillFailed(f"the {knife_name} did not go through the {label}")
    state.replace_by_pieces(name, _slice_bodies(ctx, item, surface, centre_of(ctx, item.body), _cut_across(ctx, knife)))
    yield from move_hand(ctx, above, orn, f"lifting the {knife_name}", tolerance=0.03)
    yield from tuck(ctx, "withdrawing the arm")
    yield from wait(ctx, 0.3, f"checking the {label}")
    ctx.note_place(surface_name)
    if not perception.item_held(ctx.world, ctx.robot, knife):
        raise SkillFailed(f"the {knife_name} was lost while cutting")
    pieces = [ItemBody(name, b, "cylinder", ctx.world.items[name].extents) for b in state.items[name].pieces]
    if not all(perception.rests_on(ctx.world, piece, surface) for piece in pieces):
        raise SkillFailed(f"the slices of the {label} did not stay on the {surface_name.replace('_', ' ')}")
    return state.is_sliced(name)
