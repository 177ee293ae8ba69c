"""Paths for the mobile base: an occupancy grid of the floor and A* over it.

Obstacles are the axis-aligned boxes of the static bodies (walls, furniture, open doors and
drawers as they stand now) grown by the robot's radius; the path is shortened by line of sight.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

Rect = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax


@dataclass(frozen=True)
class Grid:
    origin: tuple[float, float]
    resolution: float
    blocked: np.ndarray  # [ix, iy] -> True where the base's centre may not go

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (int((x - self.origin[0]) / self.resolution), int((y - self.origin[1]) / self.resolution))

    def centre(self, ix: int, iy: int) -> tuple[float, float]:
        return (self.origin[0] + (ix + 0.5) * self.resolution, self.origin[1] + (iy + 0.5) * self.resolution)

    def inside(self, ix: int, iy: int) -> bool:
        return 0 <= ix < self.blocked.shape[0] and 0 <= iy < self.blocked.shape[1]

    def free(self, x: float, y: float) -> bool:
        ix, iy = self.cell(x, y)
        return self.inside(ix, iy) and not self.blocked[ix, iy]


def build_grid(bounds: Rect, obstacles: list[Rect], radius: float, resolution: float = 0.05) -> Grid:
    xmin, ymin, xmax, ymax = bounds
    nx = int(math.ceil((xmax - xmin) / resolution))
    ny = int(math.ceil((ymax - ymin) / resolution))
    xs = xmin + (np.arange(nx) + 0.5) * resolution
    ys = ymin + (np.arange(ny) + 0.5) * resolution
    blocked = np.zeros((nx, ny), bool)
    for oxmin, oymin, oxmax, oymax in obstacles:
        # Distance from each cell centre to the box, so corners are rounded as the robot's disc is.
        dx = np.maximum(np.maximum(oxmin - xs, xs - oxmax), 0.0)[:, None]
        dy = np.maximum(np.maximum(oymin - ys, ys - oymax), 0.0)[None, :]
        blocked |= dx * dx + dy * dy < radius * radius
    return Grid((xmin, ymin), resolution, blocked)


def nearest_free(grid: Grid, x: float, y: float, max_radius: float = 1.0) -> tuple[float, float] | None:
    """The free cell centre closest to (x, y), or None within `max_radius`."""
    if grid.free(x, y):
        return (x, y)
    cx, cy = grid.cell(x, y)
    best = None
    r = int(max_radius / grid.resolution)
    for ix in range(cx - r, cx + r + 1):
        for iy in range(cy - r, cy + r + 1):
            if grid.inside(ix, iy) and not grid.blocked[ix, iy]:
                px, py = grid.centre(ix, iy)
                d = math.hypot(px - x, py - y)
                if d <= max_radius and (best is None or d < best[0]):
                    best = (d, (px, py))
    return best[1] if best else None


def line_free(grid: Grid, a: tuple[float, float], b: tuple[float, float]) -> bool:
    n = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / (grid.resolution / 2)))
    return all(grid.free(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t) for t in np.linspace(0, 1, n))


def plan_path(grid: Grid, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple[float, float]] | None:
    """Waypoints from `start` to `goal` (or the free point nearest it) avoiding blocked cells, or None."""
    begin = nearest_free(grid, *start, max_radius=0.5)
    end = nearest_free(grid, *goal, max_radius=0.5)
    if begin is None or end is None:
        return None
    s, g = grid.cell(*begin), grid.cell(*end)
    moves = [(dx, dy, math.hypot(dx, dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]
    frontier = [(0.0, 0.0, s)]
    came: dict[tuple[int, int], tuple[int, int] | None] = {s: None}
    cost = {s: 0.0}
    while frontier:
        _, c, cur = heapq.heappop(frontier)
        if cur == g:
            break
        if c > cost[cur]:
            continue
        for dx, dy, step in moves:
            nxt = (cur[0] + dx, cur[1] + dy)
            if not grid.inside(*nxt) or grid.blocked[nxt]:
                continue
            new = c + step
            if new < cost.get(nxt, math.inf):
                cost[nxt] = new
                came[nxt] = cur
                heapq.heappush(frontier, (new + math.hypot(g[0] - nxt[0], g[1] - nxt[1]), new, nxt))
    if g not in came:
        return None
    cells = []
    node: tuple[int, int] | None = g
    while node is not None:
        cells.append(node)
        node = came[node]
    cells.reverse()
    # A goal inside an obstacle's margin is replaced by the nearest free point, where the base can stand.
    points = [start] + [grid.centre(*c) for c in cells[1:-1]] + [end]
    return shortcut(grid, points)


def shortcut(grid: Grid, points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Drop waypoints the base can skip by driving straight (ends kept even if snapped)."""
    out = [points[0]]
    i = 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1 and not line_free(grid, points[i], points[j]):
            j -= 1
        out.append(points[j])
        i = j
    return out
