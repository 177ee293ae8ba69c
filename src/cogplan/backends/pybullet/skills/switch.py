"""switch-on and switch-off: press an appliance's push button with the side of the hand.

The hand, pointing down, comes level with the button and pushes it in with the flat of its
housing, the fingers (and whatever they hold) below the button; it stops as soon as the
appliance's state flips (appliances.py reads the button's travel) and draws back, so the spring
can push the button out again. A held item stays held throughout.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.appliances import ApplianceBody, Appliances, appliances_of
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import approach, closing_along
from cogplan.backends.pybullet.motion import Ticks, move_hand, set_fingers, tick, tuck
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.robot import top_down

HOUSING_CENTRE = 0.075  # the hand's housing, what pushes, this far above the grasp point
HOUSING_HALF = (0.105, 0.035)  # half its size along the fingers' closing line, and across it
STANDOFF = 0.05  # the hand starts this far short of the button
PRESS_SPEED = 0.04  # m/s
WITHDRAW = 0.1  # after a press the hand draws back and up this much before the arm folds


def appliance_named(ctx: SimContext, name: str) -> tuple[Appliances, ApplianceBody]:
    state = appliances_of(ctx)
    if name not in state.appliances:
        raise SkillFailed(f"the {name.replace('_', ' ')} has no switch")
    return state, state.appliances[name]


def _front_half(yaw: float, direction) -> float:
    """How far the hand's housing reaches ahead of the grasp point along `direction`."""
    along = abs(math.sin(yaw) * direction[0] - math.cos(yaw) * direction[1])
    return HOUSING_HALF[0] * along + HOUSING_HALF[1] * math.sqrt(max(0.0, 1.0 - along * along))


def press(ctx: SimContext, state: Appliances, app: ApplianceBody) -> Ticks:
    """Push the button in until the appliance's state flips, then draw the hand back."""
    robot, label = ctx.robot, app.name.replace("_", " ")
    d = np.array(app.press_direction)
    face = np.array(state.button_face(app.name))
    holding = perception.held_item(ctx.world, robot) is not None
    if holding:
        yaw = p.getEulerFromQuaternion(robot.hand_pose()[1])[2]
    else:
        yaw = closing_along((-d[1], d[0]), robot.commanded.yaw)  # the housing's flat side ahead
        yield from set_fingers(ctx, 0.0, f"closing the hand to press the {label}'s switch")
    orn = top_down(yaw)
    half = _front_half(yaw, d)
    z = face[2] - HOUSING_CENTRE
    start = np.array([*(face[:2] - d * (half + STANDOFF)), z])
    end = np.array([*(face[:2] + d * (0.9 * state.params.button_travel - half)), z])
    yield from move_hand(ctx, start, orn, f"reaching for the {label}'s switch", tolerance=0.02)
    was = app.on
    dt = ctx.sim.steps_per_tick * ctx.sim.time_step
    n = max(1, math.ceil(np.linalg.norm(end - start) / (PRESS_SPEED * dt)))
    for i in range(1, n + 6):  # a few ticks at the end for the hand to catch up with its target
        robot.set_arm(robot.solve_ik(start + (end - start) * min(i, n) / n, orn))
        yield from tick(ctx, f"pressing the {label}'s switch")
        if app.on != was:
            break
    yield from move_hand(ctx, start, orn, "drawing the hand back", tolerance=0.03)
    # Clear of the front before the arm folds, so that folding does not sweep the hand across the button.
    clear = np.array([*(start[:2] - d * WITHDRAW), z + WITHDRAW])
    yield from move_hand(ctx, clear, orn, "drawing the hand back", tolerance=0.04)
    if not holding:
        yield from set_fingers(ctx, robot.params.finger_open, "opening the hand")
    if app.on == was:
        travel = state.button_travel(app.name) * 1000
        raise SkillFailed(f"the {label}'s switch did not give (pushed in {travel:.0f} mm)")


def switch_to(ctx: SimContext, name: str, on: bool) -> Ticks:
    """Go to the appliance's switch and press it unless the appliance is already `on`."""
    state, app = appliance_named(ctx, name)
    if app.on == on:
        return
    face = state.button_face(name)
    held = perception.held_item(ctx.world, ctx.robot)
    below = held.height if held is not None else 0.0
    low = face[2] - HOUSING_CENTRE - below
    yield from approach(ctx, app.furniture, face[:2], low, face[2] + 0.05)
    yield from press(ctx, state, app)
    yield from tuck(ctx, "withdrawing the arm")
    if app.on != on:
        raise SkillFailed(f"the {name.replace('_', ' ')} is still {'off' if on else 'on'}")


@skill("switch-on")
def switch_on(ctx: SimContext, name: str) -> Program:
    yield from switch_to(ctx, name, True)
    return appliances_of(ctx).is_on(name)


@skill("switch-off")
def switch_off(ctx: SimContext, name: str) -> Program:
    yield from switch_to(ctx, name, False)
    return not appliances_of(ctx).is_on(name)
