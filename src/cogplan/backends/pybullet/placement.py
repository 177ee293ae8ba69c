"""Where to put an item down: a free spot on a surface's top, a container's floor or a room's floor."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.navigation import Grid
from cogplan.backends.pybullet.world import Floor, FurnitureBody, World, interior_box_world, local_to_world
from cogplan.backends.pybullet.items import ItemBody


def _footprints(client: int, world: World, leaving_out: str) -> list[tuple[float, float, float]]:
    """(x, y, radius) of every other item, from its bounding box."""
    out = []
    for other in world.items.values():
        if other.name != leaving_out:
            lo, hi = p.getAABB(other.body, physicsClientId=client)
            out.append(((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, max(hi[0] - lo[0], hi[1] - lo[1]) / 2))
    return out


def _clear(x: float, y: float, radius: float, others, gap: float) -> bool:
    return all(math.hypot(x - ox, y - oy) >= radius + r + gap for ox, oy, r in others)


def free_spot_on(client: int, world: World, surface: FurnitureBody, item: ItemBody) -> tuple[float, float, float]:
    """A point on the top, clear of other items, nearest the middle of the part near the front."""
    radius = max(item.extents[0], item.extents[1]) / 2
    others = _footprints(client, world, item.name)
    best = None
    for depth in np.arange(0.12, surface.depth - 0.1, 0.04):  # from the front edge
        for lateral in np.arange(-surface.width / 2 + 0.1, surface.width / 2 - 0.1 + 1e-9, 0.04):
            x, y, _ = surface.to_world((surface.depth / 2 - depth, lateral, 0.0))
            if not _clear(x, y, radius, others, 0.04):
                continue
            score = abs(depth - 0.25) + abs(lateral) * 0.5
            if best is None or score < best[0]:
                best = (score, (x, y))
    if best is None:
        raise SkillFailed(f"there is no free room on the {surface.name}")
    return (best[1][0], best[1][1], surface.shape.top)


def free_spot_in(client: int, world: World, container: FurnitureBody, item: ItemBody) -> tuple[float, float, float]:
    """A point on the interior's floor clear of the items already there, nearest its middle."""
    pos, orn, box = interior_box_world(client, container)
    radius = max(item.extents[0], item.extents[1]) / 2
    others = _footprints(client, world, item.name)
    mx, my = (box.lo[0] + box.hi[0]) / 2, (box.lo[1] + box.hi[1]) / 2
    margin = radius + 0.03
    best = None
    for lx in np.arange(box.lo[0] + margin, box.hi[0] - margin + 1e-9, 0.02):
        for ly in np.arange(box.lo[1] + margin, box.hi[1] - margin + 1e-9, 0.02):
            x, y, z = local_to_world(pos, orn, (lx, ly, box.lo[2]))
            if not _clear(x, y, radius, others, 0.02):
                continue
            score = math.hypot(lx - mx, ly - my)
            if best is None or score < best[0]:
                best = (score, (x, y, z))
    if best is None:
        return local_to_world(pos, orn, (mx, my, box.lo[2]))  # full: it goes on top, in the middle
    return best[1]


def free_spot_on_floor(
    client: int, world: World, floor: Floor, item: ItemBody, grid: Grid, near: tuple[float, float],
    keep_clear: float = 0.5,
) -> tuple[float, float, float]:
    """A point of the room's floor nearest `near` where the base could also stand (so away from
    furniture and walls), clear of other items and `keep_clear` away from the places the base
    drives to (the base would stand on it there)."""
    radius = max(item.extents[0], item.extents[1]) / 2
    others = _footprints(client, world, item.name)
    others += [(x, y, keep_clear - radius) for x, y in list(world.waypoints.values()) + list(world.approaches.values())]
    best = None
    for dx in np.arange(-1.0, 1.0 + 1e-9, 0.05):
        for dy in np.arange(-1.0, 1.0 + 1e-9, 0.05):
            x, y = near[0] + dx, near[1] + dy
            if not floor.contains(x, y) or not grid.free(x, y) or not _clear(x, y, radius, others, 0.04):
                continue
            score = math.hypot(dx, dy)
            if best is None or score < best[0]:
                best = (score, (x, y))
    if best is None:
        raise SkillFailed(f"there is no free room on the {floor.name.replace('_', ' ')}")
    return (best[1][0], best[1][1], 0.0)
