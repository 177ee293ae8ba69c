"""find and find-inside: look at a surface, a floor or a container's inside with the mast camera."""

from __future__ import annotations

import math

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import approach, item_named, support_named
from cogplan.backends.pybullet.motion import go_to, move_joints, tuck
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.world import Floor, interior_box_world, local_to_world

FLOOR_LOOK = 1.4  # metres from the camera to where it looks on the floor, all round


def _targets(ctx: SimContext, support) -> list[tuple[float, float, float]]:
    """Where the camera looks: the middle of the top or the inside; round about, on a floor."""
    if isinstance(support, Floor):
        x, y, _ = ctx.robot.camera_position()
        return [(x + math.cos(a) * FLOOR_LOOK, y + math.sin(a) * FLOOR_LOOK, 0.0)
                for a in (k * math.pi / 3 for k in range(6))]
    if support.kind == "container":
        pos, orn, box = interior_box_world(ctx.client, support)
        return [local_to_world(pos, orn, tuple((a + b) / 2 for a, b in zip(box.lo, box.hi)))]
    return [support.to_world((0.0, 0.0, support.shape.top + 0.05))]


@skill("find", "find-inside")
def find(ctx: SimContext, name: str, support_name: str) -> Program:
    item = item_named(ctx, name)
    support = support_named(ctx, support_name)
    if isinstance(support, Floor):
        x, y = ctx.world.approaches[support_name]
        yield from go_to(ctx, x, y, None, f"driving into the {support.room.replace('_', ' ')}")
        ctx.note_place(support_name)
    else:
        target = _targets(ctx, support)[0]
        yield from approach(ctx, support, target[:2], target[2], target[2], reach=0.7)
    # Swing the arm aside so that the hand is not in the mast camera's view.
    home = ctx.robot.params.home
    yield from move_joints(ctx, (ctx.robot.params.look_aside,) + tuple(home[1:]), f"looking at the {support_name}")
    pixels = 0
    for target in _targets(ctx, support):
        _, _, seg = ctx.robot.look_at(target)
        pixels = max(pixels, perception.pixels_of(seg, item.body))
        if pixels >= ctx.skill.found_min_pixels:
            break
    yield from tuck(ctx, f"looking at the {support_name}")
    ctx.extras["last_view_pixels"] = pixels
    if pixels < ctx.skill.found_min_pixels:
        raise SkillFailed(f"the camera does not see the {name} at the {support_name} ({pixels} pixels)")
    ctx.found.add(name)
    return True
