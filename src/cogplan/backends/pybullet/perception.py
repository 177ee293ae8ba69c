"""The symbolic state read off the physics, one named test per predicate as domain.toml's [perception] says.

    test           predicate    physical test
    base-place     robot-at     the place last driven to or worked at while the base stays within
                                `PLACE_RADIUS` of where it stood then (a room or floor: while it is in
                                that room); else the furniture whose approach point is nearest within
                                the radius; else `user` within `USER_RADIUS`; else the room of the base
    no-grasp       hand-empty   no item touches both fingers
    grasped        holding      both fingers touch the item
    rests-on       on           bottom at the support's top, centre over it, touching it; for a floor,
                                lying on the floor plane inside the room's extent
    lies-in        in           centre inside a container's interior box (which moves with a drawer)
                                or inside a vessel's hollow
    joint-open     open         the door or drawer joint past its threshold (no joint: always open)
    no-dirt        clean        a surface with no dirt marks left
    seen           found        the mast camera saw the item during a find

Static predicates (the domain's `static` list) are kept from the initial state. Other modules add
tests with `@perception_test(name)` (registry.py); tests sharing a name contribute together.
"""

from __future__ import annotations

import math
from typing import Iterable

import numpy as np
import pybullet as p

from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.params import SkillParams
from cogplan.backends.pybullet.registry import PERCEPTION_TESTS, perception_test
from cogplan.backends.pybullet.robot import Robot
from cogplan.backends.pybullet.world import Floor, FurnitureBody, World, body_kinds, interior_box_world
from cogplan.backends.pybullet.items import ItemBody
from cogplan.world import Atom, WorldState

USER_RADIUS = 0.8
PLACE_RADIUS = 0.6
FLOOR_TOLERANCE = 0.02


# --- physical tests skills use too ----------------------------------------------------------------


def item_held(world: World, robot: Robot, item: ItemBody) -> bool:
    return all(robot.fingers_touching(item.body, margin=0.003))


def held_item(world: World, robot: Robot) -> ItemBody | None:
    """The item between both fingers; of two (an apple gripped in a bowl), the one nearer the grip."""
    held = [item for item in world.items.values() if item_held(world, robot, item)]
    if len(held) > 1:
        hand = np.asarray(robot.hand_pose()[0])
        held.sort(key=lambda i: float(np.linalg.norm(
            np.asarray(p.getBasePositionAndOrientation(i.body, physicsClientId=world.client)[0]) - hand)))
    return held[0] if held else None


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


def rests_on_floor(world: World, item: ItemBody, floor: Floor) -> bool:
    c = world.client
    lo, hi = p.getAABB(item.body, physicsClientId=c)
    if lo[2] > FLOOR_TOLERANCE or not floor.contains((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2):
        return False
    return bool(p.getClosestPoints(item.body, world.floor, 0.005, physicsClientId=c))


def lies_in(world: World, item: ItemBody, container: FurnitureBody, margin: float = 0.01) -> bool:
    if container.shape.interior is None:
        return False
    c = world.client
    pos, orn, box = interior_box_world(c, container)
    centre = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0]
    inv_pos, inv_orn = p.invertTransform(pos, orn)
    local = p.multiplyTransforms(inv_pos, inv_orn, centre, (0, 0, 0, 1))[0]
    return all(lo - margin <= v <= hi + margin for v, lo, hi in zip(local, box.lo, box.hi))


def lies_in_vessel(world: World, item: ItemBody, vessel: ItemBody) -> bool:
    """The item's centre is inside the vessel's hollow (within its wall, above its bottom, below the rim),
    and nothing of it lies below the vessel's bottom."""
    hollow = vessel.hollow
    if hollow is None or item.name == vessel.name:
        return False
    c = world.client
    centre = p.getBasePositionAndOrientation(item.body, physicsClientId=c)[0]
    pos, orn = p.getBasePositionAndOrientation(vessel.body, physicsClientId=c)
    inv_pos, inv_orn = p.invertTransform(pos, orn)
    x, y, z = p.multiplyTransforms(inv_pos, inv_orn, centre, (0, 0, 0, 1))[0]
    if not (math.hypot(x, y) < hollow.radius and hollow.bottom <= z <= hollow.rim + 0.01):
        return False
    # Nor is what reaches below the vessel's bottom in it: a plate a jar stands in is not in the jar.
    return z - item.height / 2 >= hollow.bottom - 0.015


def vessel_holding(world: World, item: ItemBody) -> ItemBody | None:
    return next((v for v in world.items.values() if lies_in_vessel(world, item, v)), None)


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


def near_user(world: World, robot: Robot) -> bool:
    user = world.waypoints.get("user")
    pose = robot.base_pose()
    return user is not None and math.hypot(pose.x - user[0], pose.y - user[1]) <= USER_RADIUS


def robot_place(ctx: SimContext) -> str | None:
    """The place the base stands at (see the module docstring for the order of the rules)."""
    world, pose = ctx.world, ctx.robot.base_pose()
    room = room_of_point(world, pose.x, pose.y)
    note = ctx.place
    if note is not None:
        if note.name in world.rooms and room == note.name:
            return note.name
        if note.name in world.floors and world.floors[note.name].contains(pose.x, pose.y):
            return note.name
        if note.name == "user" and near_user(world, ctx.robot):
            return "user"
        if note.name in world.furniture and ctx.distance_to(note.xy) <= PLACE_RADIUS:
            return note.name
    nearest = min(
        ((ctx.distance_to(xy), name) for name, xy in world.approaches.items() if name in world.furniture),
        default=None,
    )
    if nearest is not None and nearest[0] <= PLACE_RADIUS:
        return nearest[1]
    if near_user(world, ctx.robot):
        return "user"
    return room


def pixels_of(segmentation: np.ndarray, body: int) -> int:
    """How many pixels of a segmentation image show `body` (any of its links)."""
    ids = segmentation.astype(np.int64)
    ids = np.where(ids >= 0, ids & ((1 << 24) - 1), -1)
    return int(np.count_nonzero(ids == body))


# --- the named tests --------------------------------------------------------------------------------


@perception_test("base-place")
def _base_place(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    place = robot_place(ctx)
    return [(place,)] if place else []


def held_by(ctx: SimContext) -> ItemBody | None:
    """The item the robot holds: the one its grip's constraint carries, else one between both fingers.

    The constraint stands in for the grip's friction (grasp.py): while it is in force the item goes
    where the hand goes, even in a moment when a thin one (a pen) touches a finger less than the margin."""
    if ctx.grasp.item is not None and ctx.grasp.item[1] in ctx.world.items:
        return ctx.world.items[ctx.grasp.item[1]]
    return held_item(ctx.world, ctx.robot)


@perception_test("no-grasp")
def _no_grasp(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    return [] if held_by(ctx) else [()]


@perception_test("grasped")
def _grasped(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    held = held_by(ctx)
    return [(held.name,)] if held else []


def _loose_items(ctx: SimContext) -> list[ItemBody]:
    """The items no robot holds."""
    held = {item.name for item in (held_by(robot_ctx) for robot_ctx in (ctx.shared.contexts or [ctx])) if item}
    return [item for item in ctx.world.items.values() if item.name not in held]


@perception_test("rests-on")
def _rests_on(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    world, surface = ctx.world, body_kinds(ctx.scene)[2]
    for item in _loose_items(ctx):
        if vessel_holding(world, item) is not None:
            continue  # in a bowl, on whatever the bowl is on
        for furn in world.furniture.values():
            if ctx.scene.is_a(furn.name, surface) and rests_on(world, item, furn):
                yield (item.name, furn.name)
        for floor in world.floors.values():
            if rests_on_floor(world, item, floor):
                yield (item.name, floor.name)


@perception_test("lies-in")
def _lies_in(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    world = ctx.world
    for item in _loose_items(ctx):
        for furn in world.furniture.values():
            if ctx.scene.is_a(furn.name, "container") and lies_in(world, item, furn):
                yield (item.name, furn.name)
        vessel = vessel_holding(world, item)
        if vessel is not None:
            yield (item.name, vessel.name)


@perception_test("joint-open")
def _joint_open(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    for furn in ctx.world.furniture.values():
        if ctx.scene.is_a(furn.name, "container") and is_open(ctx.world, furn, ctx.skill):
            yield (furn.name,)


@perception_test("no-dirt")
def _no_dirt(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    for furn in ctx.world.furniture.values():
        if ctx.scene.is_a(furn.name, body_kinds(ctx.scene)[2]) and not ctx.world.marks.get(furn.name):
            yield (furn.name,)


@perception_test("seen")
def _seen(ctx: SimContext, predicate: str) -> Iterable[tuple[str, ...]]:
    return [(name,) for name in sorted(ctx.found)]


def perceive(ctx: SimContext, robots: dict | None = None) -> WorldState:
    """The state the physics shows now: each perceived predicate by its tests, static facts as given.

    With several robots (`robots`: name -> its context), the robot's own predicates are tested for each
    robot, its name put first: `(holding robot2 apple)`."""
    static = set(ctx.domain.static)
    own = set(ctx.domain.robot) if robots and len(robots) > 1 else set()
    facts: set[Atom] = {atom for atom in ctx.scene.initial_state if atom.predicate in static}
    for predicate, test_name in ctx.domain.perception.items():
        for test in PERCEPTION_TESTS.get(test_name, ()):
            if predicate in own:
                for name, robot_ctx in robots.items():
                    facts.update(Atom(predicate, (name, *args)) for args in test(robot_ctx, predicate))
            else:
                facts.update(Atom(predicate, tuple(args)) for args in test(ctx, predicate))
    return WorldState(frozenset(facts))
