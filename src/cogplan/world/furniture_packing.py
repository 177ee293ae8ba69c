"""Furniture against the walls: where each piece of a room stands, facing in, with the floor it needs kept free."""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Iterable

from cogplan.world.bodies import Piece
from cogplan.world.walls import Rect, subtract


@dataclass(frozen=True)
class LayoutParams:
    """How much floor the layout leaves: metres."""

    wall_thickness: float = 0.1
    wall_height: float = 1.0
    wall_inset: float = 0.07  # a piece's back from the wall's centre line
    door_width: float = 1.2
    door_margin: float = 0.4  # wall kept free on each side of a doorway
    gap: float = 0.1  # between pieces along a wall
    robot_radius: float = 0.3  # the base's footprint, as navigation inflates obstacles
    slot: float = 0.85  # the least wall a piece takes, so the base fits in front of it
    hall: tuple[float, float] = (2.0, 1.4)  # free floor round the room's waypoint
    operator_offset: float = 0.8  # the operator's spot from the waypoint, along x
    item_gap: float = 0.05  # between items on a surface
    item_rows: tuple[float, ...] = (0.14, 0.3)  # item centres' distance behind a surface's front edge
    spare: float = 0.4  # width a surface keeps free beside the items it starts with, for one put there
    grow: float = 0.5  # a room grows by this while its furniture does not fit
    max_side: float = 60.0
    grid_resolution: float = 0.1


@dataclass(frozen=True)
class Placed:
    """A piece as it stands: centre, yaw (its front's heading) and its frame's sizes."""

    piece: Piece
    centre: tuple[float, float]
    yaw: float

    def to_world(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (self.centre[0] + c * x - s * y, self.centre[1] + s * x + c * y)

    @property
    def world_size(self) -> list[float]:
        p = self.piece
        facing_x = abs(math.cos(self.yaw)) > 0.5
        return [p.depth, p.width, p.height] if facing_x else [p.width, p.depth, p.height]

    @property
    def approach_point(self) -> tuple[float, float]:
        p = self.piece
        return self.to_world(p.depth / 2 + p.approach[0], p.approach[1])

    @property
    def footprint(self) -> Rect:
        sx, sy, _ = self.world_size
        return (self.centre[0] - sx / 2, self.centre[1] - sy / 2, self.centre[0] + sx / 2, self.centre[1] + sy / 2)


# --- furniture against the walls --------------------------------------------------------------

# Each wall of a room: the yaw its pieces face, and how a distance along the wall and out of it
# becomes a point.
WALLS = ("south", "east", "north", "west")


def wall_frame(wall: str, extent: Rect) -> tuple[float, float, float, float]:
    """(yaw its pieces face, wall length, start of the wall's axis, the wall's line)."""
    x0, y0, x1, y1 = extent
    return {
        "south": (math.pi / 2, x1 - x0, x0, y0),
        "north": (-math.pi / 2, x1 - x0, x0, y1),
        "west": (0.0, y1 - y0, y0, x0),
        "east": (math.pi, y1 - y0, y0, x1),
    }[wall]


def wall_point(wall: str, extent: Rect, along: float, out: float) -> tuple[float, float]:
    yaw, _, start, line = wall_frame(wall, extent)
    if wall in ("south", "north"):
        return (start + along, line + (out if wall == "south" else -out))
    return (line + (out if wall == "west" else -out), start + along)


def door_spans(wall: str, extent: Rect, doors: Iterable[list[float]]) -> list[tuple[float, float]]:
    """The stretches of `wall` (along its axis, from its start) that doorways take."""
    _, _, start, line = wall_frame(wall, extent)
    spans = []
    for x0, y0, x1, y1 in doors:
        if wall in ("south", "north") and abs(y0 - line) < 1e-6 and abs(y1 - line) < 1e-6:
            spans.append((x0 - start, x1 - start))
        elif wall in ("west", "east") and abs(x0 - line) < 1e-6 and abs(x1 - line) < 1e-6:
            spans.append((y0 - start, y1 - start))
    return spans


def strip_depth(pieces: Iterable[Piece], params: LayoutParams) -> float:
    """How far into the room the wall strip reaches: the deepest piece with the floor it needs."""
    return max((params.wall_inset + p.depth + p.reach for p in pieces), default=1.0)


def minimal_size(pieces: list[Piece], doorways: int, params: LayoutParams) -> tuple[float, float]:
    """A room's width and depth before packing: the middle kept free, the strips' corners, its doorways."""
    strip = strip_depth(pieces, params)
    side_w = 2 * strip + params.hall[0]
    side_h = 2 * strip + params.hall[1]
    need = sum(max(p.width, params.slot) + params.gap + p.hinge_side for p in pieces)
    doors = doorways * (params.door_width + 2 * params.door_margin)
    while 2 * (side_w - 2 * strip) + 2 * (side_h - 2 * strip) - doors < need * 1.05:
        if side_w <= side_h * 1.3:
            side_w += params.grow
        else:
            side_h += params.grow
    return side_w, side_h


def pack_room(extent: Rect, pieces: list[Piece], doors: list[list[float]], params: LayoutParams,
              rng: random.Random, fixed: Iterable[Rect] = ()) -> list[Placed] | None:
    """Stand every piece against a wall of `extent`, or None if they do not fit.

    First fit, widest first, on the wall with the most free length; a piece takes at least
    `params.slot` of wall, centred in it. `fixed` are footprints of pieces the scene placed.
    """
    strip = strip_depth(pieces, params)
    x0, y0, x1, y1 = extent
    if x1 - x0 < 2 * strip + params.hall[0] - 1e-6 or y1 - y0 < 2 * strip + params.hall[1] - 1e-6:
        return None
    free: dict[str, list[tuple[float, float]]] = {}
    for wall in WALLS:
        _, length, start, _ = wall_frame(wall, extent)
        holes = [(lo - params.door_margin, hi + params.door_margin) for lo, hi in door_spans(wall, extent, doors)]
        holes += fixed_spans(wall, extent, fixed, strip, start)
        free[wall] = subtract([(strip, length - strip)], holes)
    order = sorted(pieces, key=lambda p: (-max(p.width, params.slot), rng.random()))
    placed = []
    for piece in order:
        own = max(piece.width, params.slot) + params.gap
        slot = own + piece.hinge_side
        best = None
        for wall in sorted(WALLS, key=lambda w: (-sum(hi - lo for lo, hi in free[w]), WALLS.index(w))):
            for index, (lo, hi) in enumerate(free[wall]):
                if hi - lo >= slot - 1e-9:
                    best = (wall, index, lo, hi)
                    break
            if best:
                break
        if best is None:
            return None
        wall, index, lo, hi = best
        free[wall][index] = (lo + slot, hi)
        yaw = wall_frame(wall, extent)[0]
        # The piece's -y side lies towards the wall's end on the south and east walls, its start on the others.
        along = lo + own / 2 + (0.0 if wall in ("south", "east") else piece.hinge_side)
        centre = wall_point(wall, extent, along, params.wall_inset + piece.depth / 2)
        placed.append(Placed(piece, centre, yaw))
    return placed


def fixed_spans(wall: str, extent: Rect, fixed: Iterable[Rect], strip: float, start: float) -> list[tuple[float, float]]:
    """The stretches of a wall's strip that pieces the scene placed stand in."""
    x0, y0, x1, y1 = extent
    band = {"south": (x0, y0, x1, y0 + strip), "north": (x0, y1 - strip, x1, y1),
            "west": (x0, y0, x0 + strip, y1), "east": (x1 - strip, y0, x1, y1)}[wall]
    spans = []
    for fx0, fy0, fx1, fy1 in fixed:
        if fx1 <= band[0] or fx0 >= band[2] or fy1 <= band[1] or fy0 >= band[3]:
            continue
        lo, hi = (fx0, fx1) if wall in ("south", "north") else (fy0, fy1)
        spans.append((lo - start - 0.5, hi - start + 0.5))
    return spans
