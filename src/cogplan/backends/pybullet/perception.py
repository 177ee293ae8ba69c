"""The symbolic state read off the physics: contacts, bounding boxes, joint positions and the camera.

Predicates map to tests as follows: `holding O` — both fingers touch O; `on O S` — O rests on the
top of S (touching it, bottom at the top's height, centre over it); `in O C` — O's centre lies in
C's interior box (which moves with a drawer); `open C` — the joint is past its open threshold (a
container with no joint is always open); `clean S` — S has no dirt marks left; `robot-at` — the
room holding the base, or `user` within `USER_RADIUS` of the user's waypoint.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from cogplan.backends.pybullet.params import SkillParams
from cogplan.backends.pybullet.robot import Robot
from cogplan.backends.pybullet.world import FurnitureBody, ItemBody, World, interior_box_world
from cogplan.world import Atom, WorldState

USER_RADIUS = 0.8
STATIC_PREDICATES = ("in-room", "openable", "wipes")


def item_held(world: World, robot: Robot, item: ItemBody) -> bool:
    return all(robot.fingers_touching(item.body, margin=0.003))


def held_item(world: World, robot: Robot) -> ItemBody | None:
    for item in world.items.values():
        if item_held(world, robot, item):
            return item
    return None


def rests_on(world: World, item: ItemBody, surface: FurnitureBody, tolerance: float = 0.02) -> bool:
    c = world.client
    lo, hi = p.getAABB(item.body, physicsClientId=c)
    if abs(lo[2] - surface.shape.top) > tolerance:
        return False
    cx, cy = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2
    lx, ly = surface.to_local_xy(cx, cy)
    if abs(lx) > surface.depth / 2 or abs(ly) > surface.width / 2:
        return False
    return bool(p.getClosestPoints(item.body, surface.body, 0.005, physicsClientId=c))


def lies_in(world: World, item: ItemBody, container: FurnitureBody, margin: float = 0.01) -> bool:
    if container.shape.interior is None:
        return False
    c = world.client
    pos, orn, box = interior_box_world(c, container)
    centre = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0]
    inv_pos, inv_orn = p.invertTransform(pos, orn)
    local = p.multiplyTransforms(inv_pos, inv_orn, centre, (0, 0, 0, 1))[0]
    return all(lo - margin <= v <= hi + margin for v, lo, hi in zip(local, box.lo, box.hi))


def joint_position(world: World, furn: FurnitureBody) -> float:
    return p.getJointState(furn.body, 0, physicsClientId=world.client)[0]


def is_open(world: World, furn: FurnitureBody, params: SkillParams) -> bool:
    model = furn.shape.model.moving
    if model is None:
        return furn.shape.interior is not None
    threshold = params.door_open_at if model.joint_type == "revolute" else params.drawer_open_at
    return joint_position(world, furn) >= threshold


def room_of_point(world: World, x: float, y: float) -> str | None:
    for name, (xmin, ymin, xmax, ymax) in world.rooms.items():
        if xmin <= x < xmax and ymin <= y < ymax:
            return name
    return None


def robot_location(world: World, robot: Robot) -> str | None:
    pose = robot.base_pose()
    user = world.waypoints.get("user")
    if user is not None and math.hypot(pose.x - user[0], pose.y - user[1]) <= USER_RADIUS:
        return "user"
    return room_of_point(world, pose.x, pose.y)


def pixels_of(segmentation: np.ndarray, body: int) -> int:
    """How many pixels of a segmentation image show `body` (any of its links)."""
    ids = segmentation.astype(np.int64)
    ids = np.where(ids >= 0, ids & ((1 << 24) - 1), -1)
    return int(np.count_nonzero(ids == body))


def perceive(world: World, robot: Robot, params: SkillParams, found: set[str], static: WorldState) -> WorldState:
    facts: set[Atom] = {a for a in static if a.predicate in STATIC_PREDICATES}
    location = robot_location(world, robot)
    if location:
        facts.add(Atom("robot-at", (location,)))
    held = held_item(world, robot)
    facts.add(Atom("holding", (held.name,)) if held else Atom("hand-empty"))
    for item in world.items.values():
        if held is not None and item.name == held.name:
            continue
        for furn in world.furniture.values():
            if furn.kind == "surface" and rests_on(world, item, furn):
                facts.add(Atom("on", (item.name, furn.name)))
            elif furn.kind == "container" and lies_in(world, item, furn):
                facts.add(Atom("in", (item.name, furn.name)))
    for furn in world.furniture.values():
        if furn.kind == "container" and is_open(world, furn, params):
            facts.add(Atom("open", (furn.name,)))
        if furn.kind == "surface" and not world.marks.get(furn.name):
            facts.add(Atom("clean", (furn.name,)))
    facts |= {Atom("found", (name,)) for name in found}
    return WorldState(frozenset(facts))
