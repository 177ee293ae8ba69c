"""Rooms in a grid and the walls between them: which rooms neighbour, where their doorways are, the wall boxes.

Pure geometry over room extents (xmin, ymin, xmax, ymax); the layout and the physics both read it.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Any, Iterable, Mapping

import numpy as np

from cogplan.errors import UsageError

Rect = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax

def room_cells(rooms: Mapping[str, Mapping[str, Any]]) -> dict[str, tuple[int, int]]:
    """Each room's (column, row): as declared, else row by row in a near-square grid."""
    cells: dict[str, tuple[int, int]] = {}
    taken = set()
    for name, table in rooms.items():
        if "grid" in table:
            cell = tuple(int(v) for v in table["grid"])
            if len(cell) != 2 or cell in taken:
                raise UsageError(f"rooms.{name}: grid must be a free [column, row], got {table['grid']}")
            cells[name] = cell  # type: ignore[assignment]
            taken.add(cell)
    columns = max(1, math.ceil(math.sqrt(len(rooms))))
    index = 0
    for name in rooms:
        if name in cells:
            continue
        while (index % columns, index // columns) in taken:
            index += 1
        cells[name] = (index % columns, index // columns)
        taken.add(cells[name])
    return cells


def doorways_between(extents: Mapping[str, Rect], cells: Mapping[str, tuple[int, int]], width: float) -> list[list[float]]:
    """A doorway in the middle of the wall each pair of neighbouring rooms share, as [x0, y0, x1, y1]."""
    by_cell = {cell: name for name, cell in cells.items()}
    doors = []
    for (col, row), name in sorted(by_cell.items()):
        a = extents[name]
        right, above = by_cell.get((col + 1, row)), by_cell.get((col, row + 1))
        if right is not None:
            b = extents[right]
            lo, hi = max(a[1], b[1]), min(a[3], b[3])
            mid = (lo + hi) / 2
            doors.append([a[2], mid - width / 2, a[2], mid + width / 2])
        if above is not None:
            b = extents[above]
            lo, hi = max(a[0], b[0]), min(a[2], b[2])
            mid = (lo + hi) / 2
            doors.append([mid - width / 2, a[3], mid + width / 2, a[3]])
    return doors


def wall_boxes(rooms: Mapping[str, Rect], walls: Mapping[str, Any]) -> list[tuple[tuple[float, float, float], tuple[float, float, float]]]:
    """The wall boxes (centre, size) round and between rooms, with the gaps ``walls.doorways`` gives.

    Every room edge is a wall; edges on one line are merged, so a wall two rooms share is built once.
    """
    t = float(walls.get("thickness", 0.1))
    h = float(walls.get("height", 1.0))
    doors = [tuple(map(float, d)) for d in walls.get("doorways", ())]
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for x0, y0, x1, y1 in rooms.values():
        for axis, at, lo, hi in (("y", y0, x0, x1), ("y", y1, x0, x1), ("x", x0, y0, y1), ("x", x1, y0, y1)):
            lines.setdefault((axis, round(at, 6)), []).append((lo, hi))
    boxes = []
    for (axis, at), spans in sorted(lines.items()):
        gaps = [(d[0], d[2]) if axis == "y" else (d[1], d[3]) for d in doors
                if (axis == "y" and abs(d[1] - at) < 1e-6 and abs(d[3] - at) < 1e-6)
                or (axis == "x" and abs(d[0] - at) < 1e-6 and abs(d[2] - at) < 1e-6)]
        for lo, hi in subtract(_merge(spans), gaps):
            if hi - lo < 1e-6:
                continue
            # Walls along y overlap the corners by half a thickness, so that corners are closed.
            if axis == "y":
                boxes.append((((lo + hi) / 2, at, h / 2), (hi - lo + t, t, h)))
            else:
                boxes.append(((at, (lo + hi) / 2, h / 2), (t, hi - lo, h)))
    return boxes


def _merge(spans: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[list[float]] = []
    for lo, hi in sorted(spans):
        if merged and lo <= merged[-1][1] + 1e-9:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append([lo, hi])
    return [(lo, hi) for lo, hi in merged]


def subtract(spans: list[tuple[float, float]], holes: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
    out = spans
    for hole_lo, hole_hi in holes:
        nxt = []
        for lo, hi in out:
            if hole_hi <= lo or hole_lo >= hi:
                nxt.append((lo, hi))
                continue
            if hole_lo > lo:
                nxt.append((lo, hole_lo))
            if hole_hi < hi:
                nxt.append((hole_hi, hi))
        out = nxt
    return out


def reachable(extent_bounds: Rect, walls: list, footprints: list[Rect], start: tuple[float, float],
              targets: Mapping[str, tuple[float, float]], radius: float, res: float = 0.1) -> list[str]:
    """The targets the base cannot reach from `start` on the occupancy grid (obstacles grown by its radius)."""
    xmin, ymin, xmax, ymax = extent_bounds
    nx, ny = int(math.ceil((xmax - xmin) / res)), int(math.ceil((ymax - ymin) / res))
    xs = xmin + (np.arange(nx) + 0.5) * res
    ys = ymin + (np.arange(ny) + 0.5) * res
    blocked = np.zeros((nx, ny), bool)
    boxes = list(footprints) + [(c[0] - s[0] / 2, c[1] - s[1] / 2, c[0] + s[0] / 2, c[1] + s[1] / 2) for c, s in walls]
    r = radius - res / 2  # a cell is blocked when its centre is nearer than this
    for bx0, by0, bx1, by1 in boxes:
        dx = np.maximum(np.maximum(bx0 - xs, xs - bx1), 0.0)[:, None]
        dy = np.maximum(np.maximum(by0 - ys, ys - by1), 0.0)[None, :]
        blocked |= dx * dx + dy * dy < r * r

    def cell(point):
        return (min(nx - 1, max(0, int((point[0] - xmin) / res))), min(ny - 1, max(0, int((point[1] - ymin) / res))))

    seen = np.zeros_like(blocked)
    first = cell(start)
    queue = deque([first])
    seen[first] = True
    while queue:
        ix, iy = queue.popleft()
        for jx, jy in ((ix + 1, iy), (ix - 1, iy), (ix, iy + 1), (ix, iy - 1)):
            if 0 <= jx < nx and 0 <= jy < ny and not seen[jx, jy] and not blocked[jx, jy]:
                seen[jx, jy] = True
                queue.append((jx, jy))
    return [name for name, point in targets.items() if not seen[cell(point)]]
