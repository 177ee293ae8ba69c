"""Injected faults: the simulated world pushing back at a run, decided per episode by a seeded RNG.

    fault             staged when                                 what the physics then does
    grasp-slip        0.4 s into a drive with an item held        the grasp constraint goes and the fingers open:
                                                                  the item falls to the floor
    grasp-miss        a pick's fingers start to close             the item sits 12 cm aside (a misjudged pose):
                                                                  the fingers close on nothing
    object-moved      a pick starts, before the approach          the item (and what lies in it) is put on another surface
    knocked-to-floor  a pick starts, before the approach          the item is put on its room's floor nearby
    door-closed       the action after an `open` starts           the door or drawer is pushed shut again
    nav-blocked       a drive along a planned path is under way   a box appears on the path ahead of the base
    perception-miss   a find looks                                the camera does not see the item that time

Each kind given a probability is drawn once per episode from `Random(seed)`, so the same seed
stages the same faults; an armed fault is staged once, at its first chance. What it did is noted
in `ctx.incidents` for the executor's trace and account.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from typing import Mapping

import pybullet as p

from cogplan.backends.pybullet import grasp, perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.fault_kinds import FAULT_KINDS
from cogplan.backends.pybullet.manipulation import support_of
from cogplan.backends.pybullet.navigation import plan_path
from cogplan.backends.pybullet.placement import free_spot_on, free_spot_on_floor
from cogplan.backends.pybullet.world import Floor
from cogplan.backends.pybullet.items import ItemBody
from cogplan.world import GroundAction

SLIP_AFTER_S = 0.4
MISS_BY = 0.12  # metres the item sits aside of where the hand closes
OBSTACLE = (0.3, 0.3, 0.45)  # size of the box that blocks a path
OBSTACLE_AHEAD = (0.9, 1.2, 0.7, 1.5)  # metres ahead of the base along its path, tried in turn


def _words(name: str) -> str:
    return name.replace("_", " ")


@dataclass
class RobotWatch:
    """What one robot is doing, for the faults staged during its actions."""

    action: GroundAction | None = None
    skill: str = ""
    previous: tuple[str, tuple[str, ...]] | None = None  # the skill and arguments of the action before
    started_step: int = 0
    path_at_start: list = field(default_factory=list)  # the path driven before this action began


@dataclass
class FaultInjector:
    """Stages the armed faults at their moments: `on_action_start` from the backend, `tick` as a ticker.

    Each robot's actions are watched apart (`watches`, by its context): with several robots, a fault
    staged while one drives is staged on that robot, whichever robot's skill stepped the world."""

    armed: set[str]
    rng: random.Random
    staged: list[str] = field(default_factory=list)
    watches: dict = field(default_factory=dict)  # id of a robot's SimContext -> (the context, its RobotWatch)

    @classmethod
    def drawn(cls, chances: Mapping[str, float], seed: int) -> "FaultInjector":
        rng = random.Random(f"faults-{seed}")
        armed = {name for name in FAULT_KINDS if name in chances and rng.random() < chances[name]}
        return cls(armed, rng)

    def _fire(self, ctx: SimContext, kind: str, message: str, **data) -> None:
        self.armed.discard(kind)
        self.staged.append(kind)
        ctx.note_incident("fault", message, fault=kind, **data)

    def on_action_start(self, ctx: SimContext, action: GroundAction) -> None:
        watch = self.watches.setdefault(id(ctx), (ctx, RobotWatch()))[1]
        if watch.action is not None:
            watch.previous = (watch.skill, watch.action.args)
        watch.action, watch.skill, watch.started_step = action, ctx.domain.skill_for(action.name), ctx.steps
        watch.path_at_start = ctx.last_path
        if not self.armed:
            return
        if watch.skill == "pick" and action.args:
            self._displace(ctx, action.args[0])
        if watch.skill == "find" and "perception-miss" in self.armed and action.args:
            ctx.extras["miss_sight_of"] = action.args[0]
            self._fire(ctx, "perception-miss", f"the camera missed the {_words(action.args[0])} the first time it looked",
                       item=action.args[0])
        if "door-closed" in self.armed and watch.previous and watch.previous[0] == "open" and watch.skill != "close":
            self._shut(ctx, watch.previous[1][0])

    def tick(self, stepped: SimContext, steps: int) -> None:
        for ctx, watch in list(self.watches.values()):
            if self.armed and watch.action is not None:
                self._during(ctx, watch)

    def _during(self, ctx: SimContext, watch: RobotWatch) -> None:
        if "grasp-slip" in self.armed and watch.skill == "navigate" and ctx.grasp.item is not None:
            if (ctx.steps - watch.started_step) * ctx.sim.time_step >= SLIP_AFTER_S:
                self._slip(ctx)
        if "grasp-miss" in self.armed and watch.skill == "pick" and ctx.grasp.item is None:
            if ctx.robot.finger_target == 0.0:
                self._miss(ctx, watch.action.args[0])
        fresh_path = ctx.last_path is not watch.path_at_start and len(ctx.last_path) > 1
        if "nav-blocked" in self.armed and watch.skill in ("navigate", "find") and fresh_path:
            if ctx.robot.commanded != ctx.robot.goal:  # under way along the path it planned
                self._block(ctx)

    # --- the faults ---------------------------------------------------------------------------

    def _slip(self, ctx: SimContext) -> None:
        name = ctx.grasp.item[1]
        grasp.release(ctx)
        ctx.robot.set_fingers(ctx.robot.params.finger_open)
        self._fire(ctx, "grasp-slip", f"the {_words(name)} slipped from the gripper while the robot carried it", item=name)

    def _miss(self, ctx: SimContext, name: str) -> None:
        item = ctx.world.items.get(name)
        support = support_of(ctx, item) if item is not None else None
        if support is None:
            return
        (x, y, z), orn = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)
        yaw = ctx.robot.commanded.yaw
        for side in (1.0, -1.0):  # sideways, along the surface's front, where it stays on the surface
            nx, ny = x - math.sin(yaw) * MISS_BY * side, y + math.cos(yaw) * MISS_BY * side
            if _over(support, nx, ny):
                _put(ctx, item, (nx, ny, z), orn)
                self._fire(ctx, "grasp-miss", f"the gripper closed on nothing: the {_words(name)} was not where the "
                           "hand came down", item=name)
                return

    def _displace(self, ctx: SimContext, name: str) -> None:
        item = ctx.world.items.get(name)
        if item is None or perception.vessel_holding(ctx.world, item) is not None:
            return
        support = support_of(ctx, item)
        if support is None:
            return
        if "object-moved" in self.armed and not isinstance(support, Floor):
            surfaces = sorted(f.name for f in ctx.world.furniture.values()
                              if f.name != support.name and ctx.scene.is_a(f.name, "surface") and f.shape.interior is None)
            self.rng.shuffle(surfaces)
            for other in surfaces:
                try:
                    x, y, top = free_spot_on(ctx.client, ctx.world, ctx.world.furniture[other], item)
                except SkillFailed:
                    continue
                _move_with_contents(ctx, item, (x, y, top + item.height / 2 + 0.003))
                self._fire(ctx, "object-moved", f"someone moved the {_words(name)} from the {_words(support.name)} "
                           f"to the {_words(other)} before the robot reached it", item=name, to=other)
                return
        if "knocked-to-floor" in self.armed and not isinstance(support, Floor):
            x, y, _ = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)[0]
            room = perception.room_of_point(ctx.world, x, y)
            floor = next((f for f in ctx.world.floors.values() if f.room == room), None)
            if floor is None:
                return
            try:
                fx, fy, _ = free_spot_on_floor(ctx.client, ctx.world, floor, item, ctx.grid(), (x, y))
            except SkillFailed:
                return
            _put(ctx, item, (fx, fy, item.height / 2 + 0.003))
            self._fire(ctx, "knocked-to-floor", f"the {_words(name)} was knocked off the {_words(support.name)} "
                       f"onto the {_words(floor.name)}", item=name, to=floor.name)

    def _shut(self, ctx: SimContext, name: str) -> None:
        furn = ctx.world.furniture.get(name)
        if furn is None or furn.joint is None or not perception.is_open(ctx.world, furn, ctx.skill):
            return
        grasp.release_handle(ctx)
        # Shut in one go; what lies in a drawer goes back with it, as it would have ridden along.
        opened = perception.joint_position(ctx.world, furn)
        inside = [item for item in ctx.world.items.values() if perception.lies_in(ctx.world, item, furn)]
        p.resetJointState(furn.body, 0, 0.0, physicsClientId=ctx.client)
        if furn.shape.model.moving.joint_type != "revolute":
            nx, ny = furn.normal
            for item in inside:
                (x, y, z), orn = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)
                _put(ctx, item, (x - nx * opened, y - ny * opened, z + 0.002), orn)
        self._fire(ctx, "door-closed", f"the {_words(name)} the robot had opened was pushed shut again", container=name)

    def _block(self, ctx: SimContext) -> None:
        pose = ctx.robot.commanded
        path = [(pose.x, pose.y)] + list(ctx.last_path[1:])
        for ahead in OBSTACLE_AHEAD:
            spot = _along(path, ahead)
            if spot is None or math.dist(spot, ctx.last_path[-1]) < 0.8:
                continue
            half = (OBSTACLE[0] / 2, OBSTACLE[1] / 2)
            rect = (spot[0] - half[0], spot[1] - half[1], spot[0] + half[0], spot[1] + half[1])
            ctx.world.keep_out.append(rect)
            if plan_path(ctx.grid(), (pose.x, pose.y), ctx.last_path[-1]) is None:
                ctx.world.keep_out.remove(rect)  # it would wall the robot in: try further along
                continue
            shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[half[0], half[1], OBSTACLE[2] / 2],
                                           physicsClientId=ctx.client)
            look = p.createVisualShape(p.GEOM_BOX, halfExtents=[half[0], half[1], OBSTACLE[2] / 2],
                                       rgbaColor=(0.9, 0.55, 0.1, 1), physicsClientId=ctx.client)
            p.createMultiBody(0, shape, look, [spot[0], spot[1], OBSTACLE[2] / 2], physicsClientId=ctx.client)
            ctx.layout_version += 1
            self._fire(ctx, "nav-blocked", f"a box appeared on the robot's path at ({spot[0]:.1f}, {spot[1]:.1f})",
                       at=[round(spot[0], 2), round(spot[1], 2)])
            return


def _along(path: list[tuple[float, float]], distance: float) -> tuple[float, float] | None:
    """The point `distance` metres along a polyline, or None past its end."""
    for (ax, ay), (bx, by) in zip(path, path[1:]):
        length = math.hypot(bx - ax, by - ay)
        if length >= distance:
            t = distance / length if length else 0.0
            return (ax + (bx - ax) * t, ay + (by - ay) * t)
        distance -= length
    return None


def _over(support, x: float, y: float) -> bool:
    if isinstance(support, Floor):
        return support.contains(x, y)
    lx, ly = support.to_local_xy(x, y)
    return abs(lx) < support.depth / 2 - 0.06 and abs(ly) < support.width / 2 - 0.06


def _move_with_contents(ctx: SimContext, item: ItemBody, xyz) -> None:
    """Put `item` at `xyz`, and what lies in it (a bowl's apple) where it lay in it, as a hand carrying it would."""
    contents = [other for other in ctx.world.items.values()
                if other is not item and perception.lies_in_vessel(ctx.world, other, item)]
    (x0, y0, z0), _ = p.getBasePositionAndOrientation(item.body, physicsClientId=ctx.client)
    _put(ctx, item, xyz)
    for other in contents:
        (x, y, z), orn = p.getBasePositionAndOrientation(other.body, physicsClientId=ctx.client)
        _put(ctx, other, (x - x0 + xyz[0], y - y0 + xyz[1], z - z0 + xyz[2] + 0.002), orn)


def _put(ctx: SimContext, item: ItemBody, xyz, orn=(0, 0, 0, 1)) -> None:
    p.resetBasePositionAndOrientation(item.body, list(xyz), orn, physicsClientId=ctx.client)
    p.resetBaseVelocity(item.body, (0, 0, 0), (0, 0, 0), physicsClientId=ctx.client)
    ctx.wake(item.body)
