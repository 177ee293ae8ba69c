"""The constraints that stand in for a grip's friction: on a held item, and on a door or drawer handle.

Grasps are modelled as in TAMP systems: once both fingers touch, the item is held where it is
relative to the hand. A handle gets a point-to-point constraint, so the door may turn about the
grasp point while the hand keeps its heading.
"""

from __future__ import annotations

import pybullet as p

from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.robot import HAND_LINK
from cogplan.backends.pybullet.world import FurnitureBody
from cogplan.backends.pybullet.items import ItemBody

ITEM_GRIP_FORCE = 300.0
HANDLE_GRIP_FORCE = 400.0


def attach(ctx: SimContext, body: int, link: int = -1, joint: int = p.JOINT_FIXED) -> int:
    """A constraint holding `body` (or its `link`) where it is now relative to the hand."""
    c = ctx.client
    hand_pos, hand_orn = ctx.robot.hand_pose()
    if link == -1:
        obj_pos, obj_orn = p.getBasePositionAndOrientation(body, physicsClientId=c)
    else:
        state = p.getLinkState(body, link, physicsClientId=c)
        obj_pos, obj_orn = state[4], state[5]
    if joint == p.JOINT_POINT2POINT:
        inv_obj = p.invertTransform(obj_pos, obj_orn)
        child = p.multiplyTransforms(inv_obj[0], inv_obj[1], hand_pos, (0, 0, 0, 1))[0]
        cid = p.createConstraint(
            ctx.robot.body, HAND_LINK, body, link, joint, [0, 0, 0], [0, 0, 0], child, physicsClientId=c
        )
        p.changeConstraint(cid, maxForce=HANDLE_GRIP_FORCE, physicsClientId=c)
        return cid
    inv_pos, inv_orn = p.invertTransform(hand_pos, hand_orn)
    rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
    cid = p.createConstraint(
        ctx.robot.body, HAND_LINK, body, link, joint, [0, 0, 0], rel_pos, [0, 0, 0], rel_orn, physicsClientId=c
    )
    p.changeConstraint(cid, maxForce=ITEM_GRIP_FORCE, physicsClientId=c)
    return cid


def hold(ctx: SimContext, item: ItemBody) -> None:
    release(ctx)
    ctx.grasp.item = (attach(ctx, item.body), item.name)


def release(ctx: SimContext) -> None:
    if ctx.grasp.item is not None:
        p.removeConstraint(ctx.grasp.item[0], physicsClientId=ctx.client)
        ctx.grasp.item = None


def hold_handle(ctx: SimContext, furn: FurnitureBody) -> None:
    release_handle(ctx)
    ctx.grasp.handle = attach(ctx, furn.body, 0, p.JOINT_POINT2POINT)


def release_handle(ctx: SimContext) -> None:
    if ctx.grasp.handle is not None:
        p.removeConstraint(ctx.grasp.handle, physicsClientId=ctx.client)
        ctx.grasp.handle = None
