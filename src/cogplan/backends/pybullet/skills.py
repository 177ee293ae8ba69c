"""The skills behind each domain action, written as generators over ticks, and the Skill wrapper.

A skill does its own local approach: it drives the base to a stance in front of the furniture
(navigate only brings the robot into the room), acts, and then judges success from the physics.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable, Generator

import numpy as np
import pybullet as p

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import articulated, perception
from cogplan.backends.pybullet.motion import (
    Program,
    SkillFailed,
    go_to,
    let_go,
    move_hand,
    move_joints,
    set_fingers,
    stance_for,
    tick,
    tuck,
    wait,
)
from cogplan.backends.pybullet.placement import free_spot_in, free_spot_on
from cogplan.backends.pybullet.robot import top_down, wrap_angle
from cogplan.backends.pybullet.world import FurnitureBody, ItemBody, interior_box_world, local_to_world
from cogplan.world import GroundAction

if TYPE_CHECKING:
    from cogplan.backends.pybullet.backend import PyBulletBackend



class GeneratorSkill:
    """A skill whose work is a generator: each `step()` runs it to its next yield (one tick).

    `feedback` is what the generator last said it is doing; the tree node already names the action.
    """

    def __init__(self, label: str, program: Program):
        self.label = label
        self.feedback = "starting"
        self._program = program
        self._status = SkillStatus.RUNNING

    @property
    def status(self) -> SkillStatus:
        return self._status

    def step(self) -> SkillStatus:
        if self._status is not SkillStatus.RUNNING:
            return self._status
        try:
            self.feedback = next(self._program)
        except StopIteration as done:
            self._status = SkillStatus.SUCCEEDED if done.value else SkillStatus.FAILED
            if done.value:
                self.feedback = "done"
            elif "failed" not in self.feedback:
                self.feedback = "failed"
        except SkillFailed as exc:
            self._status = SkillStatus.FAILED
            self.feedback = f"failed: {exc}"
        return self._status

    def cancel(self) -> None:
        if self._status is SkillStatus.RUNNING:
            self._program.close()
            self._status = SkillStatus.FAILED
            self.feedback = "cancelled"


def failed(reason: str) -> Program:
    raise SkillFailed(reason)
    yield  # pragma: no cover - makes this a generator


# --- helpers ------------------------------------------------------------------------------------


def _item(bk: "PyBulletBackend", name: str) -> ItemBody:
    if name not in bk.world.items:
        raise SkillFailed(f"there is no {name} in the simulation")
    return bk.world.items[name]


def _furniture(bk: "PyBulletBackend", name: str) -> FurnitureBody:
    if name not in bk.world.furniture:
        raise SkillFailed(f"there is no {name} in the simulation")
    return bk.world.furniture[name]


def _grasp_yaw(bk: "PyBulletBackend", item: ItemBody, natural: float) -> float:
    """The hand's heading that closes the fingers across the item's narrowest horizontal side."""
    if item.shape in ("cylinder", "sphere"):
        return natural
    orn = p.getBasePositionAndOrientation(item.body, physicsClientId=bk.client)[1]
    item_yaw = p.getEulerFromQuaternion(orn)[2]
    ex, ey = item.extents[0], item.extents[1]
    # Fingers close along (sin yaw, -cos yaw): across local x needs yaw = item_yaw + pi/2.
    base = item_yaw + (math.pi / 2 if ex <= ey else 0.0)
    options = [base + k * math.pi for k in (-2, -1, 0, 1, 2)]
    return wrap_angle(min(options, key=lambda a: abs(wrap_angle(a - natural))))


def _hold_offset(bk: "PyBulletBackend", item: ItemBody) -> float:
    """Height of the hand's grasp point above the held item's bottom."""
    lo, _ = p.getAABB(item.body, physicsClientId=bk.client)
    return bk.robot.hand_pose()[0][2] - lo[2]


def _approach(
    bk: "PyBulletBackend", furn: FurnitureBody, target_xy, reach: float | None = None, height: float | None = None
) -> Generator[str, None, None]:
    """Drive to a stance in front of `furn` for work at `target_xy`; closer when the hand must go high."""
    if reach is None and height is not None and height - bk.robot.params.mount_height > 0.45:
        reach = bk.robot.params.reach - 0.1  # the arm reaches higher nearer its base
    stance = stance_for(bk, furn, target_xy, reach)
    yield from go_to(bk, stance.x, stance.y, stance.yaw, f"approaching the {furn.name}")


def _grasp(bk: "PyBulletBackend", item: ItemBody, label: str) -> Generator[str, None, None]:
    """Pre-grasp above the item, descend, close the fingers and hold it if both fingers touch."""
    robot, c, params = bk.robot, bk.client, bk.skill
    lo, hi = p.getAABB(item.body, physicsClientId=c)
    centre = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0]
    grasp_z = max(lo[2] + 0.015, hi[2] - 0.035)
    yaw = _grasp_yaw(bk, item, robot.commanded.yaw)
    orn = top_down(yaw)
    narrow = min(item.extents[0], item.extents[1])
    width = min(robot.params.finger_open, narrow / 2 + 0.015)
    yield from set_fingers(bk, width, f"opening the gripper for the {label}")
    above = (centre[0], centre[1], hi[2] + params.pregrasp_height)
    yield from move_hand(bk, above, orn, f"reaching over the {label}")
    yield from move_hand(bk, (centre[0], centre[1], grasp_z), orn, f"lowering onto the {label}", speed=0.2)
    yield from set_fingers(bk, 0.0, f"closing the fingers on the {label}")
    left, right = robot.fingers_touching(item.body)
    if not (left and right):
        yield from set_fingers(bk, robot.params.finger_open, "opening the gripper")
        yield from move_hand(bk, above, orn, "backing off")
        raise SkillFailed(f"the fingers did not close on the {label} (left touches: {left}, right: {right})")
    bk.hold(item)


def _lift_and_check(bk: "PyBulletBackend", item: ItemBody, label: str) -> Generator[str, None, None]:
    c, params = bk.client, bk.skill
    z0 = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0][2]
    hand, orn = bk.robot.hand_pose()
    yield from move_hand(bk, (hand[0], hand[1], hand[2] + params.lift_height), orn, f"lifting the {label}", speed=0.25)
    yield from wait(bk, 0.1, f"lifting the {label}")
    z1 = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0][2]
    if z1 - z0 < params.min_lift or not all(bk.robot.fingers_touching(item.body)):
        bk.release()
        raise SkillFailed(f"the {label} did not rise with the hand ({(z1 - z0) * 100:.0f} cm)")
    yield from tuck(bk, f"carrying the {label}")
    if not perception.item_held(bk.world, bk.robot, item):
        bk.release()
        raise SkillFailed(f"the {label} slipped out of the gripper")


def _release_at(bk: "PyBulletBackend", item: ItemBody, spot, label: str) -> Generator[str, None, None]:
    """Lower the held item until its bottom is just over `spot` (x, y, support height) and let go."""
    params = bk.skill
    offset = _hold_offset(bk, item)
    _, orn = bk.robot.hand_pose()
    yaw = p.getEulerFromQuaternion(orn)[2]
    orn = top_down(yaw)
    x, y, z = spot
    yield from move_hand(bk, (x, y, z + offset + 0.08), orn, f"moving the {label} over its place")
    yield from move_hand(bk, (x, y, z + offset + params.place_clearance), orn, f"lowering the {label}", speed=0.15)
    bk.release()
    yield from let_go(bk, item.body, f"letting go of the {label}")
    yield from wait(bk, 0.2, f"letting go of the {label}")
    hand, _ = bk.robot.hand_pose()
    yield from move_hand(bk, (hand[0], hand[1], hand[2] + 0.12), orn, "withdrawing the hand", tolerance=0.03)
    yield from tuck(bk, "withdrawing the arm")
    yield from wait(bk, 0.3, f"checking the {label}")


def _held(bk: "PyBulletBackend", name: str) -> ItemBody:
    item = _item(bk, name)
    if not perception.item_held(bk.world, bk.robot, item):
        raise SkillFailed(f"the robot is not holding the {name}")
    return item


def _require_open(bk: "PyBulletBackend", container: FurnitureBody) -> None:
    if not perception.is_open(bk.world, container, bk.skill):
        raise SkillFailed(f"the {container.name} is closed")


# --- the skills -------------------------------------------------------------------------------


def navigate(bk: "PyBulletBackend", start: str, goal: str) -> Program:
    if goal not in bk.world.waypoints:
        raise SkillFailed(f"{goal} has no waypoint to drive to")
    x, y = bk.world.waypoints[goal]
    yield from go_to(bk, x, y, None, f"driving to the {goal.replace('_', ' ')}")
    yield from wait(bk, 0.1, "arriving")
    where = perception.robot_location(bk.world, bk.robot)
    if where != goal:
        raise SkillFailed(f"the base ended up in {where}, not in {goal}")
    return True


def _support_of(bk: "PyBulletBackend", item: ItemBody) -> FurnitureBody | None:
    """The furniture the item really rests on or lies in now, whatever the plan says."""
    for furn in bk.world.furniture.values():
        if perception.rests_on(bk.world, item, furn) or perception.lies_in(bk.world, item, furn):
            return furn
    return None


def pick(bk: "PyBulletBackend", name: str, surface_name: str) -> Program:
    item = _item(bk, name)
    surface = _support_of(bk, item) or _furniture(bk, surface_name)
    if perception.held_item(bk.world, bk.robot) is not None:
        raise SkillFailed("the hand is not empty")
    centre = p.getBasePositionAndOrientation(item.body, physicsClientId=bk.client)[0]
    top = p.getAABB(item.body, physicsClientId=bk.client)[1][2]
    yield from _approach(bk, surface, centre[:2], height=top + bk.skill.pregrasp_height)
    yield from _grasp(bk, item, name)
    yield from _lift_and_check(bk, item, name)
    return True


def take_out(bk: "PyBulletBackend", name: str, container_name: str) -> Program:
    container = _furniture(bk, container_name)
    _require_open(bk, container)
    return (yield from pick(bk, name, container_name))


def place(bk: "PyBulletBackend", name: str, surface_name: str) -> Program:
    item = _held(bk, name)
    surface = _furniture(bk, surface_name)
    spot = free_spot_on(bk.client, bk.world, surface, item)
    yield from _approach(bk, surface, spot[:2], height=spot[2] + _hold_offset(bk, item) + 0.08)
    yield from _release_at(bk, item, spot, name)
    if perception.item_held(bk.world, bk.robot, item):
        raise SkillFailed(f"the {name} stuck to the gripper")
    if not perception.rests_on(bk.world, item, surface):
        raise SkillFailed(f"the {name} is not resting on the {surface_name}")
    return True


def put_in(bk: "PyBulletBackend", name: str, container_name: str) -> Program:
    item = _held(bk, name)
    container = _furniture(bk, container_name)
    _require_open(bk, container)
    yield from _approach(bk, container, free_spot_in(bk.client, bk.world, container, item)[:2])
    spot = free_spot_in(bk.client, bk.world, container, item)  # again: a drawer may have moved
    yield from _release_at(bk, item, spot, name)
    if not perception.lies_in(bk.world, item, container):
        raise SkillFailed(f"the {name} did not end up in the {container_name}")
    return True


def _wipe_marks(bk: "PyBulletBackend", surface: FurnitureBody, sponge: ItemBody) -> None:
    """Remove the marks under the sponge's footprint when its bottom is at the surface."""
    c = bk.client
    lo, hi = p.getAABB(sponge.body, physicsClientId=c)
    if lo[2] - surface.shape.top > 0.012:
        return
    reach = bk.skill.mark_reach
    kept = []
    for mark in bk.world.marks.get(surface.name, []):
        x, y, _ = p.getBasePositionAndOrientation(mark, physicsClientId=c)[0]
        if lo[0] - reach <= x <= hi[0] + reach and lo[1] - reach <= y <= hi[1] + reach:
            p.removeBody(mark, physicsClientId=c)
        else:
            kept.append(mark)
    bk.world.marks[surface.name] = kept


def clean(bk: "PyBulletBackend", surface_name: str, tool_name: str) -> Program:
    sponge = _held(bk, tool_name)
    surface = _furniture(bk, surface_name)
    c = bk.client
    marks = list(bk.world.marks.get(surface_name, []))
    if marks:
        centre = surface.to_world((surface.depth / 2 - 0.15, 0.0, 0.0))
        yield from _approach(bk, surface, centre[:2], reach=0.4)
    offset = _hold_offset(bk, sponge)
    orn = bk.robot.hand_pose()[1]
    orn = top_down(p.getEulerFromQuaternion(orn)[2])
    top = surface.shape.top
    travel = top + offset + 0.13
    wipe = top + offset + bk.skill.wipe_height
    lateral = np.array([-math.sin(surface.yaw), math.cos(surface.yaw)])  # along the front edge
    while bk.world.marks.get(surface_name):
        mark = bk.world.marks[surface_name][0]
        x, y, _ = p.getBasePositionAndOrientation(mark, physicsClientId=c)[0]
        yield from move_hand(bk, (x, y, travel), orn, f"moving the {tool_name} over a mark")
        yield from move_hand(bk, (x, y, wipe), orn, f"pressing the {tool_name} down", speed=0.2, tolerance=0.02)
        for sign in (1, -1, 1, 0):
            px, py = np.array([x, y]) + lateral * 0.04 * sign
            yield from move_hand(bk, (px, py, wipe), orn, f"wiping the {surface_name}", speed=0.2, tolerance=0.02)
            _wipe_marks(bk, surface, sponge)
        if mark in bk.world.marks.get(surface_name, []):
            raise SkillFailed(f"the {tool_name} did not reach a mark on the {surface_name}")
        yield from move_hand(bk, (x, y, travel), orn, f"lifting the {tool_name}", tolerance=0.03)
    yield from tuck(bk, "withdrawing the arm")
    if not perception.item_held(bk.world, bk.robot, sponge):
        raise SkillFailed(f"the {tool_name} was lost while wiping")
    return not bk.world.marks.get(surface_name)


def find(bk: "PyBulletBackend", name: str, support_name: str) -> Program:
    item = _item(bk, name)
    support = _furniture(bk, support_name)
    if support.kind == "surface":
        target = support.to_world((0.0, 0.0, support.shape.top + 0.05))
    else:
        pos, orn, box = interior_box_world(bk.client, support)
        target = local_to_world(pos, orn, tuple((a + b) / 2 for a, b in zip(box.lo, box.hi)))
    yield from _approach(bk, support, target[:2], reach=0.7)
    # Swing the arm aside so that the hand is not in the mast camera's view.
    home = bk.robot.params.home
    yield from move_joints(bk, (bk.robot.params.look_aside,) + tuple(home[1:]), f"looking at the {support_name}")
    _, _, seg = bk.robot.look_at(target)
    yield from tuck(bk, f"looking at the {support_name}")
    pixels = perception.pixels_of(seg, item.body)
    bk.last_view_pixels = pixels
    if pixels < bk.skill.found_min_pixels:
        raise SkillFailed(f"the camera does not see the {name} at the {support_name} ({pixels} pixels)")
    bk.found.add(name)
    return True


def hand_over(bk: "PyBulletBackend", name: str) -> Program:
    item = _held(bk, name)
    if "user" not in bk.world.waypoints:
        raise SkillFailed("the scene has no user to hand things to")
    x, y = bk.world.waypoints["user"]
    yield from go_to(bk, x, y, None, f"bringing the {name} to the user", stop_short=bk.skill.hand_over_distance)
    hand, orn = bk.robot.hand_pose()
    yaw = bk.robot.commanded.yaw
    out = (hand[0] + math.cos(yaw) * 0.2, hand[1] + math.sin(yaw) * 0.2, hand[2] - 0.1)
    yield from move_hand(bk, out, orn, f"holding the {name} out to the user", tolerance=0.03)
    yield from wait(bk, 0.2, f"holding the {name} out to the user")
    if perception.robot_location(bk.world, bk.robot) != "user":
        raise SkillFailed("the base did not reach the user")
    if not perception.item_held(bk.world, bk.robot, item):
        raise SkillFailed(f"the {name} was dropped on the way")
    return True


def recover(bk: "PyBulletBackend") -> Program:
    """Let go of handles, keep a grasped item if it is really held, lift the hand and go home."""
    bk.release_handle()
    held = perception.held_item(bk.world, bk.robot)
    if held is None:
        bk.release()
        yield from set_fingers(bk, bk.robot.params.finger_open, "opening the gripper")
    hand, orn = bk.robot.hand_pose()
    try:
        yield from move_hand(bk, (hand[0], hand[1], hand[2] + 0.08), orn, "lifting the hand", tolerance=0.05)
    except SkillFailed:
        pass  # blocked: going home by joints is the way out anyway
    yield from move_joints(bk, bk.robot.params.home, "moving the arm home")
    return True


# Domain action name -> skill program taking the backend and the action's arguments.
SKILLS: dict[str, Callable[..., Program]] = {
    "navigate": lambda bk, start, goal: navigate(bk, start, goal),
    "pick": lambda bk, o, s, r: pick(bk, o, s),
    "place": lambda bk, o, s, r: place(bk, o, s),
    "take-out": lambda bk, o, c, r: take_out(bk, o, c),
    "put-in": lambda bk, o, c, r: put_in(bk, o, c),
    "open": lambda bk, c, r: articulated.open_container(bk, c),
    "close": lambda bk, c, r: articulated.close_container(bk, c),
    "clean": lambda bk, s, t, r: clean(bk, s, t),
    "find": lambda bk, o, s, r: find(bk, o, s),
    "find-inside": lambda bk, o, c, r: find(bk, o, c),
    "hand-over": lambda bk, o, start: hand_over(bk, o),
}


def program_for(bk: "PyBulletBackend", action: GroundAction) -> Program:
    skill = SKILLS.get(action.name)
    if skill is None:
        return failed(f"the robot has no skill for {action.name}")
    try:
        return skill(bk, *action.args)
    except TypeError:
        return failed(f"{action} has the wrong number of arguments")
