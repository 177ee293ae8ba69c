"""find and find-inside: look at a surface, a floor or a container's inside with the mast camera."""

from __future__ import annotations

import math
from typing import Generator

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import approach, item_named, support_named
from cogplan.backends.pybullet.motion import drive, go_to, move_joints, tuck
from cogplan.backends.pybullet.params import Pose2D
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.robot import wrap_angle
from cogplan.backends.pybullet.world import Floor, interior_box_world, local_to_world

FLOOR_LOOK = (0.8, 1.8)  # metres from the camera to where it looks on the floor, near and far


def _target(ctx: SimContext, support) -> tuple[float, float, float]:
    """Where the camera looks: the middle of the top, or of the inside."""
    if ctx.scene.is_a(support.name, "container"):
        pos, orn, box = interior_box_world(ctx.client, support)
        return local_to_world(pos, orn, tuple((a + b) / 2 for a, b in zip(box.lo, box.hi)))
    return support.to_world((0.0, 0.0, support.shape.top + 0.05))


def _pixels(ctx: SimContext, item, targets) -> int:
    """The most pixels of the item in the camera's images towards `targets` (stops once enough)."""
    best = 0
    for target in targets:
        _, _, seg = ctx.robot.look_at(target)
        best = max(best, perception.pixels_of(seg, item.body))
        if best >= ctx.skill.found_min_pixels:
            break
    return best


def _look_round(ctx: SimContext, item, label: str) -> Generator[str, None, int]:
    """Turn the base on the spot and look at the floor near and far in each direction."""
    pose = ctx.robot.commanded
    pixels = 0
    for k in range(3):
        yaw = wrap_angle(pose.yaw + k * 2 * math.pi / 3)
        if k:
            yield from drive(ctx, Pose2D(pose.x, pose.y, yaw), label)
        x, y, _ = ctx.robot.camera_position()
        targets = [(x + math.cos(yaw + a) * d, y + math.sin(yaw + a) * d, 0.0)
                   for d in FLOOR_LOOK for a in (-math.pi / 4, 0.0, math.pi / 4)]
        pixels = max(pixels, _pixels(ctx, item, targets))
        if pixels >= ctx.skill.found_min_pixels:
            break
    return pixels


@skill("find", "find-inside")
def find(ctx: SimContext, name: str, support_name: str) -> Program:
    item = item_named(ctx, name)
    support = support_named(ctx, support_name)
    if isinstance(support, Floor):
        x, y = ctx.world.approaches[support_name]
        yield from go_to(ctx, x, y, None, f"driving into the {support.room.replace('_', ' ')}")
        ctx.note_place(support_name)
    else:
        target = _target(ctx, support)
        yield from approach(ctx, support, target[:2], target[2], target[2], reach=0.7)
    # Swing the arm aside so that the hand is not in the mast camera's view.
    home = ctx.robot.params.home
    label = f"looking at the {support_name.replace('_', ' ')}"
    yield from move_joints(ctx, (ctx.robot.params.look_aside,) + tuple(home[1:]), label)
    if isinstance(support, Floor):
        pixels = yield from _look_round(ctx, item, label)
    else:
        pixels = _pixels(ctx, item, [_target(ctx, support)])
    yield from tuck(ctx, label)
    if ctx.extras.pop("miss_sight_of", None) == name:  # an injected perception miss (faults.py)
        pixels = 0
    if pixels < ctx.skill.found_min_pixels:
        raise SkillFailed(f"the camera does not see the {name} at the {support_name} ({pixels} pixels)")
    ctx.found.add(name)
    return True
