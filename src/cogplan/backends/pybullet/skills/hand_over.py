"""hand-over: hold the item out to the operator, who takes it; and `with-operator`, the test for `delivered`.

The operator's stand-in reaches out a hand to where the item is offered and holds the item there
(a fixed constraint from the hand to the item, as the robot's own grasp is modelled); the robot
then opens its gripper and withdraws. An item is with the operator while it is physically within
the operator's reach, off the floor and out of the robot's hand.
"""

from __future__ import annotations

import math
from typing import Iterable

import pybullet as p

from cogplan.backends.pybullet import grasp, perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import centre_of, held
from cogplan.backends.pybullet.motion import go_to, let_go, move_hand, tuck, wait
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import perception_test, setup_hook, skill
from cogplan.backends.pybullet.items import ItemBody

OPERATOR_REACH = 0.95  # metres from the operator's spot, horizontally, that the operator's hand reaches
HAND_HEIGHT = 0.4  # an item lower than this is on the floor or a table, not in the operator's hand
GRIPS = "operator_grips"  # ctx.extras: item name -> constraint id of the operator's grip
HAND = "operator_hand"  # ctx.extras: the body of the operator's hand


@setup_hook
def _operator_hand(ctx: SimContext) -> None:
    """A hand for the operator's stand-in, at its side until it reaches for something."""
    ctx.extras[GRIPS] = {}
    if "user" not in ctx.world.waypoints:
        return
    x, y = ctx.world.waypoints["user"]
    visual = p.createVisualShape(p.GEOM_SPHERE, radius=0.045, rgbaColor=(0.9, 0.75, 0.6, 1), physicsClientId=ctx.client)
    ctx.extras[HAND] = p.createMultiBody(0, -1, visual, [x, y - 0.22, 0.85], physicsClientId=ctx.client)


def with_operator(ctx: SimContext, item: ItemBody) -> bool:
    user = ctx.world.waypoints.get("user")
    if user is None or perception.item_held(ctx.world, ctx.robot, item):
        return False
    x, y, z = centre_of(ctx, item.body)
    return math.hypot(x - user[0], y - user[1]) <= OPERATOR_REACH and z >= HAND_HEIGHT


@perception_test("with-operator")
def _with_operator(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    return [(item.name,) for item in ctx.world.items.values() if with_operator(ctx, item)]


def _operator_takes(ctx: SimContext, item: ItemBody) -> None:
    """The operator's hand goes to the item and holds it where it is."""
    c = ctx.client
    position, orientation = p.getBasePositionAndOrientation(item.body, physicsClientId=c)
    hand = ctx.extras.get(HAND)
    if hand is not None:
        p.resetBasePositionAndOrientation(hand, position, (0, 0, 0, 1), physicsClientId=c)
    grip = p.createConstraint(item.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], position,
                              childFrameOrientation=orientation, physicsClientId=c)
    p.changeConstraint(grip, maxForce=200, physicsClientId=c)
    ctx.extras.setdefault(GRIPS, {})[item.name] = grip


@skill("hand-over")
def hand_over(ctx: SimContext, name: str) -> Program:
    item = held(ctx, name)
    if "user" not in ctx.world.waypoints:
        raise SkillFailed("the scene has no user to hand things to")
    x, y = ctx.world.waypoints["user"]
    if not perception.near_user(ctx.world, ctx.robot):
        yield from go_to(ctx, x, y, None, f"bringing the {name} to the user", stop_short=ctx.skill.hand_over_distance)
    ctx.note_place("user")
    hand, orn = ctx.robot.hand_pose()
    yaw = math.atan2(y - hand[1], x - hand[0])
    out = (hand[0] + math.cos(yaw) * 0.2, hand[1] + math.sin(yaw) * 0.2, hand[2] - 0.1)
    yield from move_hand(ctx, out, orn, f"holding the {name} out to the user", tolerance=0.03)
    yield from wait(ctx, 0.2, f"holding the {name} out to the user")
    _operator_takes(ctx, item)
    grasp.release(ctx)
    yield from let_go(ctx, item.body, f"giving the {name} to the user")
    hand, orn = ctx.robot.hand_pose()
    back = (hand[0] - math.cos(yaw) * 0.15, hand[1] - math.sin(yaw) * 0.15, hand[2] + 0.05)
    yield from move_hand(ctx, back, orn, "withdrawing the hand", tolerance=0.04)
    yield from tuck(ctx, "withdrawing the arm")
    if perception.item_held(ctx.world, ctx.robot, item):
        raise SkillFailed(f"the {name} is still in the gripper")
    if not with_operator(ctx, item):
        raise SkillFailed(f"the user did not get the {name}")
    return True
