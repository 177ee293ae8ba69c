"""Motion primitives the skills are made of, each a generator that yields once per tick.

Every `yield` hands control back to the behaviour tree after the backend has advanced the
physics by one slice; a primitive raises `SkillFailed` when it cannot finish.
"""

from __future__ import annotations

import math
from typing import Callable, Iterable, Sequence

import numpy as np
import pybullet as p

from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed, Unreachable
from cogplan.backends.pybullet.navigation import Grid, line_free
from cogplan.backends.pybullet.params import XY, XYZ, Pose2D, Quaternion
from cogplan.backends.pybullet.world import FurnitureBody
from cogplan.backends.pybullet.robot import FINGERS, wrap_angle
from cogplan.backends.pybullet.ticks import Ticks, tick, ticks_for, wait  # noqa: F401  (the skills' ticks, from here)
from cogplan.backends.pybullet.traffic import GIVE_WAY_S, GIVE_WAY_TIMES, clear_the_way, path_past_robots, wait_for_room

REROUTES = 2  # times a drive plans a new path when something turns up on the one it follows


class PathBlocked(SkillFailed):
    """Something now stands on the rest of the path the base is following."""

    def __init__(self, message: str, by_robots: bool = False) -> None:
        super().__init__(message)
        self.by_robots = by_robots  # only other robots stand there: they move on, or are asked to


def drive(ctx: SimContext, goal: Pose2D, feedback: str, watch: Callable[[], None] | None = None) -> Ticks:
    """Drive the base straight to `goal` (turning on the way) at the base's speed limits;
    `watch()` is called after every tick and may raise to stop the drive."""
    robot = ctx.robot
    now = robot.commanded
    seconds = (
        math.hypot(goal.x - now.x, goal.y - now.y) / robot.params.drive_speed
        + abs(wrap_angle(goal.yaw - now.yaw)) / robot.params.turn_speed
        + ctx.skill.move_timeout_s
    )
    robot.drive_to(goal)
    for _ in range(ticks_for(ctx, seconds)):
        yield from tick(ctx, feedback)
        if watch is not None:
            watch()
        if robot.base_arrived(0.03):
            return
    raise SkillFailed(f"{feedback}: the base did not reach ({goal.x:.2f}, {goal.y:.2f})")


def follow_path(
    ctx: SimContext, points: Iterable[tuple[float, float]], final_yaw: float | None, feedback: str
) -> Ticks:
    """Turn towards each waypoint and drive to it; end facing `final_yaw` if given.

    Raises `PathBlocked`, the base halted, when an obstacle appears on the rest of the path.
    """
    robot = ctx.robot
    pose = robot.commanded
    points = list(points)
    version = ctx.layout_version
    ahead: list[tuple[float, float]] = []

    def watch() -> None:
        nonlocal version
        if ctx.layout_version == version:
            return
        version = ctx.layout_version
        grid = ctx.grid()
        here = robot.commanded
        route = [(here.x, here.y)] + ahead
        if not all(line_free(grid, a, b) for a, b in zip(route, route[1:])):
            robot.halt()
            without = ctx.grid(robots=False) if ctx.other_robots() else None
            by_robots = without is not None and all(line_free(without, a, b) for a, b in zip(route, route[1:]))
            raise PathBlocked(f"{feedback}: {'another robot' if by_robots else 'something'} blocks the path", by_robots)

    for index, (x, y) in enumerate(points[1:], start=1):
        ahead = points[index:]
        if math.hypot(x - pose.x, y - pose.y) < 1e-3:
            continue
        heading = math.atan2(y - pose.y, x - pose.x)
        if abs(wrap_angle(heading - pose.yaw)) > 0.05:
            pose = Pose2D(pose.x, pose.y, heading)
            yield from drive(ctx, pose, feedback, watch)
        pose = Pose2D(x, y, heading)
        yield from drive(ctx, pose, feedback, watch)
    if final_yaw is not None and abs(wrap_angle(final_yaw - pose.yaw)) > 1e-3:
        yield from drive(ctx, Pose2D(pose.x, pose.y, final_yaw), feedback)


def go_to(
    ctx: SimContext, x: float, y: float, yaw: float | None, feedback: str, stop_short: float = 0.0
) -> Ticks:
    """Plan a collision-free path on the floor grid and follow it, arm tucked.

    With `stop_short` the base stops that far before (x, y) on its path, facing it, as one
    stops in front of a person rather than on their toes.
    """
    ctx.robot.lift_to(ctx.robot.params.mount_height)  # drive with the torso up; it rises while the arm tucks
    yield from tuck(ctx, feedback)
    start = ctx.robot.commanded
    if math.hypot(x - start.x, y - start.y) < 0.02 + stop_short:
        if yaw is not None:
            yield from drive(ctx, Pose2D(start.x, start.y, yaw), feedback)
        yield from settle_lift(ctx, feedback)
        return
    yield from wait_for_room(ctx, x, y, feedback)
    attempt, gave_way = 0, 0
    while True:
        path = yield from path_past_robots(ctx, (start.x, start.y), (x, y), feedback)
        heading = yaw
        if stop_short > 0.0:
            path = _shorten(path, stop_short)
            end = path[-1]
            heading = math.atan2(y - end[1], x - end[0])
        ctx.last_path = path
        try:
            yield from follow_path(ctx, path, heading, feedback)
            break
        except PathBlocked as blocked:
            if blocked.by_robots and gave_way < GIVE_WAY_TIMES:  # traffic: let the other pass, then go on
                gave_way += 1
                clear_the_way(ctx, path)
                yield from wait(ctx, GIVE_WAY_S, f"{feedback}: letting another robot pass")
                start = ctx.robot.commanded
                continue
            if attempt == REROUTES:
                raise
            attempt += 1
            ctx.note_incident("recovery", "an obstacle turned up on the path; the robot stopped and re-routed round it")
            yield from wait(ctx, 0.2, f"{feedback}: re-routing round an obstacle")
            start = ctx.robot.commanded
    yield from settle_lift(ctx, feedback)


def lift(ctx: SimContext, height: float, feedback: str) -> Ticks:
    """Move the torso lift to put the Panda's mount at `height` (within the lift's travel)."""
    ctx.robot.lift_to(height)
    yield from settle_lift(ctx, feedback)


def settle_lift(ctx: SimContext, feedback: str) -> Ticks:
    """Wait until the lift has reached its goal."""
    params = ctx.robot.params
    seconds = (params.lift_range[1] - params.lift_range[0]) / params.lift_speed + 1.0
    for _ in range(ticks_for(ctx, seconds)):
        if ctx.robot.lift_arrived():
            return
        yield from tick(ctx, feedback)


def mount_for(ctx: SimContext, work_height: float) -> float:
    """The lift height for work with the hand at `work_height`: down for the floor, up otherwise."""
    params = ctx.robot.params
    if work_height < params.low_work:
        return params.lift_range[0]
    return params.mount_height


def _shorten(path: list[tuple[float, float]], by: float) -> list[tuple[float, float]]:
    """The path without its last `by` metres."""
    points = list(path)
    while len(points) > 1 and by > 0.0:
        (ax, ay), (bx, by_) = points[-2], points[-1]
        length = math.hypot(bx - ax, by_ - ay)
        if length > by:
            t = (length - by) / length
            points[-1] = (ax + (bx - ax) * t, ay + (by_ - ay) * t)
            return points
        by -= length
        points.pop()
    return points


STANCE_ASIDE = 0.4  # how far to either side of straight out a stance at furniture may stand
STANCE_STEP = 0.02


def stance_for(ctx: SimContext, furn: FurnitureBody, target_xy: XY, reach: float | None = None,
               grid: Grid | None = None) -> Pose2D:
    """Where the base stands to work at `target_xy` on `furn`: in front of it, facing it, on free floor
    from which the arm's mount is within its reach of the target.

    Straight out from the front at the preferred reach, or a little farther, where that floor is
    free; else the free floor nearest that, to one side (an open door's leaf, a neighbour or an
    item on the floor may stand straight out). With no such floor the target is plainly out of
    reach (`Unreachable`), not tried from where the hand would stop short of it. `grid` is the floor
    (`ctx.grid()`, the other robots in it, by default).
    """
    params = ctx.robot.params
    reach = params.reach if reach is None else reach
    normal, side = np.array(furn.normal), np.array([-furn.normal[1], furn.normal[0]])
    target = np.asarray(target_xy[:2], float)
    ideal = target + normal * (reach + params.mount_forward)
    grid = ctx.grid() if grid is None else grid
    candidates = [(extra, 0.0) for extra in np.arange(0.0, params.max_reach - reach + 1e-9, STANCE_STEP)]
    straight_out = len(candidates)
    candidates += sorted(((extra, lateral) for extra, _ in candidates[:straight_out]
                          for lateral in np.arange(-STANCE_ASIDE, STANCE_ASIDE + 1e-9, STANCE_STEP) if lateral),
                         key=lambda c: math.hypot(*c))
    for index, (extra, lateral) in enumerate(candidates):
        x, y = ideal + normal * extra + side * lateral
        if np.linalg.norm((x, y) - target) - params.mount_forward > params.max_reach or not grid.free(x, y):
            continue
        if index < straight_out:
            return Pose2D(float(x), float(y), math.atan2(-normal[1], -normal[0]))
        return Pose2D(float(x), float(y), math.atan2(target[1] - y, target[0] - x))
    raise Unreachable(f"there is no free floor in front of the {furn.name.replace('_', ' ')} within the arm's "
                      f"reach of ({target[0]:.2f}, {target[1]:.2f})")


FLOOR_DIRECTIONS = 12  # stance directions round an item on the floor, 30 degrees apart (and 12 between, if need be)
FLOOR_APPROACHES = 4  # different stances tried for one item on the floor before it is out of reach


def floor_stances(
    ctx: SimContext, target_xy: XY, reach: float | None = None, hand_fits: Callable[[float], bool] | None = None,
) -> list[Pose2D]:
    """Every stance on free floor for work at `target_xy`, facing it, best first.

    First at the arm's preferred reach, from the side the robot comes from turning away from it
    both ways; then nearer and farther ones within the arm's reach, for an item the preferred
    ring cannot be stood on round (against a wall, between furniture). With `hand_fits` (does
    the hand fit down round the item when the base faces this heading?), the stances where it
    fits come first, the directions half-way between the usual ones included: an item against
    a tall side is gripped with the fingers closing along that side.
    """
    params = ctx.robot.params
    preferred = params.reach if reach is None else reach
    others = (preferred - 0.1, preferred + 0.1, preferred + 0.2, params.max_reach)
    reaches = [preferred] + [r for r in others if 0.3 <= r <= params.max_reach and abs(r - preferred) > 0.01]
    grid = ctx.grid()
    here = ctx.robot.commanded
    start = math.atan2(here.y - target_xy[1], here.x - target_xy[0])
    step = 2 * math.pi / FLOOR_DIRECTIONS
    turns = [(k + 1) // 2 * step * (1 if k % 2 else -1) for k in range(FLOOR_DIRECTIONS)]
    if hand_fits is not None:
        turns += [turn + step / 2 for turn in turns]
    stances = []
    for r in dict.fromkeys(reaches):
        d = r + params.mount_forward
        for turn in turns:
            a = start + turn
            x, y = target_xy[0] + math.cos(a) * d, target_xy[1] + math.sin(a) * d
            if grid.free(x, y):
                stances.append(Pose2D(x, y, wrap_angle(a + math.pi)))
    if hand_fits is None:
        return stances
    fits = {heading: hand_fits(heading) for heading in {stance.yaw for stance in stances}}  # once a direction
    return sorted(stances, key=lambda stance: not fits[stance.yaw])


def floor_stance(
    ctx: SimContext, target_xy: XY, reach: float | None = None, tried: Sequence[Pose2D] = (),
    hand_fits: Callable[[float], bool] | None = None,
) -> Pose2D:
    """Where the base stands to work at `target_xy` on open floor, unlike the stances `tried`.

    After a failed approach the next comes from another side (at least 45 degrees round) where
    one is free, else from another distance; after `FLOOR_APPROACHES`, or when no stance is
    free, the place is plainly out of reach (`Unreachable`).
    """
    x, y = target_xy
    stances = floor_stances(ctx, target_xy, reach, hand_fits)
    if not stances:
        raise Unreachable("there is no free floor to stand on within the arm's reach of it")
    fresh = [s for s in stances if all(math.hypot(s.x - t.x, s.y - t.y) > 0.08 for t in tried)]
    if not fresh or len(tried) >= FLOOR_APPROACHES:
        if len(tried) == 1:
            raise Unreachable("the one stance on free floor within the arm's reach of it was tried, and the arm "
                              "could not get to it from there")
        raise Unreachable(f"it was tried from {len(tried)} stances on the floor round it, and the arm could not get "
                          f"to it from any")

    def bearing(stance: Pose2D) -> float:
        return math.atan2(stance.y - y, stance.x - x)

    other_side = [s for s in fresh if all(abs(wrap_angle(bearing(s) - bearing(t))) >= math.pi / 4 for t in tried)]
    return (other_side or fresh)[0]


def move_joints(ctx: SimContext, target: Sequence[float], feedback: str, speed: float = 1.5) -> Ticks:
    """Interpolate the arm's joint targets to `target` at `speed` rad/s for the joint that moves most."""
    robot = ctx.robot
    start = np.asarray(robot.arm_target)
    goal = np.asarray(target)
    span = float(np.max(np.abs(goal - start)))
    dt = ctx.sim.steps_per_tick * ctx.sim.time_step
    n = max(1, int(math.ceil(span / (speed * dt))))
    for i in range(1, n + 1):
        robot.set_arm(start + (goal - start) * i / n)
        yield from tick(ctx, feedback)
    for _ in range(ticks_for(ctx, 1.0)):
        if np.max(np.abs(np.asarray(robot.arm_joints()) - goal)) < 0.03:
            return
        yield from tick(ctx, feedback)


def tuck(ctx: SimContext, feedback: str) -> Ticks:
    robot = ctx.robot
    if np.max(np.abs(np.asarray(robot.arm_joints()) - np.asarray(robot.params.home))) > 0.05:
        yield from move_joints(ctx, robot.params.home, feedback)


def move_hand(
    ctx: SimContext,
    position: XYZ,
    orientation: Quaternion,
    feedback: str,
    speed: float | None = None,
    tolerance: float | None = None,
) -> Ticks:
    """Move the grasp point in a straight line to `position` with `orientation`, by IK each tick."""
    robot = ctx.robot
    speed = speed or robot.params.hand_speed
    tolerance = tolerance or ctx.skill.position_tolerance
    start = np.asarray(robot.hand_pose()[0])
    goal = np.asarray(position, float)
    dt = ctx.sim.steps_per_tick * ctx.sim.time_step
    n = max(1, int(math.ceil(np.linalg.norm(goal - start) / (speed * dt))))
    for i in range(1, n + 1):
        robot.set_arm(robot.solve_ik(start + (goal - start) * i / n, orientation))
        yield from tick(ctx, feedback)
    for _ in range(ticks_for(ctx, 1.5)):
        error = np.linalg.norm(np.asarray(robot.hand_pose()[0]) - goal)
        if error < tolerance:
            return
        robot.set_arm(robot.solve_ik(goal, orientation))
        yield from tick(ctx, feedback)
    error = np.linalg.norm(np.asarray(robot.hand_pose()[0]) - goal)
    if error > 3 * tolerance:
        raise SkillFailed(f"{feedback}: the hand stopped {error * 100:.0f} cm short of its goal")


def set_fingers(ctx: SimContext, width: float, feedback: str) -> Ticks:
    """Open or close the fingers and wait until they stop moving."""
    robot = ctx.robot
    robot.set_fingers(width)
    last = robot.finger_gap()
    for _ in range(ticks_for(ctx, 1.0)):
        yield from tick(ctx, feedback)
        gap = robot.finger_gap()
        if abs(gap - last) < 5e-4:
            return
        last = gap


def let_go(ctx: SimContext, body: int, feedback: str) -> Ticks:
    """Open the fingers fully off the item `body`, which the hand no longer holds by constraint.

    A squeezed thin box can jam between the finger pads in the simulation where a real gripper
    would let it fall, and a thin slice can stay pressed to one pad: the pads lose their friction
    while they open, and if the item still touches either, the fingers stop colliding with it
    until the hand has risen clear of it.
    """
    robot = ctx.robot
    robot.set_pad_friction(0.0)
    try:
        yield from set_fingers(ctx, robot.params.finger_open, feedback)
    finally:
        robot.set_pad_friction(robot.params.pad_friction)
    if not any(robot.fingers_touching(body)):
        return
    c = ctx.client
    for finger in FINGERS:
        p.setCollisionFilterPair(robot.body, body, finger, -1, 0, physicsClientId=c)
    try:
        hand, orn = robot.hand_pose()
        yield from move_hand(ctx, (hand[0], hand[1], hand[2] + 0.06), orn, feedback, tolerance=0.03)
    finally:
        for finger in FINGERS:
            p.setCollisionFilterPair(robot.body, body, finger, -1, 1, physicsClientId=c)
