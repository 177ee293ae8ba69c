"""Automatic layout: where rooms, walls, furniture and items stand when a scene file does not say.

`lay_out(tables, catalog, seed)` is a pure function from a scene file's tables to the same tables
with every pose spelled out, in the keys a hand-written scene uses (``extent``, ``waypoint``,
``position``, ``size``, ``approach``, ``model``, ``at``, ``shape``, ``mass``) and ``[walls]
doorways``. What a scene gives is kept exactly; the rest comes from the domain's physical
catalogs (bodies.py: models with their default size, approach and the floor their doors need;
bodies per ALFRED type, per noun and per domain type). Rooms, doorways and walls are walls.py's.

- Rooms without an extent stand in a grid (``grid = [column, row]`` in a room's table places
  it; otherwise row by row), each sized from what it holds; neighbours share a doorway.
- Furniture stands against the walls, facing into the room, in a strip as deep as the room's
  deepest piece with its door swing or drawer travel; the corners and the floor before each
  doorway stay free, and so does the middle of the room (its waypoint and the operator's spot).
  Each piece takes at least a base's width of wall, so its approach point is clear of its
  neighbours; every approach point is checked reachable on an occupancy grid from the waypoint.
- A faucet stands at the back of the basin it runs into.
- Items stand in rows along a surface's front (the surface is made wide enough for them), in a
  row across a container's interior, or a few centimetres apart in a vessel.
"""

from __future__ import annotations

import math
import random
from typing import Any, Iterable, Mapping

import numpy as np

from cogplan.errors import UsageError
from cogplan.world.bodies import FLOOR, Catalog, Piece, furniture_piece, item_body, item_radius, load_catalog, model_name
from cogplan.world.furniture_packing import LayoutParams, Placed, minimal_size, pack_room
from cogplan.world.walls import Rect, doorways_between, reachable, room_cells, wall_boxes

__all__ = ["LayoutParams", "lay_out", "laid_out", "load_catalog", "needs_layout", "pack_room", "wall_boxes"]


# --- what a scene needs -----------------------------------------------------------------------


def needs_layout(tables: Mapping[str, Any]) -> bool:
    """Whether any room, piece of furniture or item of the tables lacks its pose."""
    rooms = tables.get("rooms", {}).values()
    furniture = tables.get("furniture", {}).values()
    return (any("extent" not in r for r in rooms)
            or any("position" not in f and f.get("model") != FLOOR for f in furniture)
            or any("shape" not in i or "size" not in i for i in tables.get("items", {}).values()))


# --- items ------------------------------------------------------------------------------------


def surface_rows(depth: float, radius: float, params: LayoutParams) -> tuple[float, ...]:
    """How far behind a surface's front edge its rows of items of `radius` stand: a front row, and a
    back row, staggered by half a pitch, where the surface is deep enough and the hand reaches it."""
    front = max(params.item_rows[0], radius + 0.03)
    back = front + 0.87 * (2 * radius + params.item_gap)  # staggered: neighbours across rows one pitch apart
    if front >= depth - radius - 0.03:
        return (depth / 2,)
    return (front, back) if back <= params.item_rows[-1] + 0.08 and back < depth - radius - 0.03 else (front,)


def surface_width_for(bodies: list[Mapping[str, Any]], depth: float, params: LayoutParams) -> float:
    """The width a surface of `depth` needs for `bodies` in rows along its front."""
    if not bodies:
        return 0.0
    radius = max(item_radius(b) for b in bodies)
    pitch = 2 * radius + params.item_gap
    columns = math.ceil(len(bodies) / len(surface_rows(depth, radius, params)))
    return (columns + 0.5) * pitch + 0.25 + params.spare


def container_width_for(bodies: list[Mapping[str, Any]], params: LayoutParams) -> float:
    """The width a container needs for `bodies` in one row across its interior, with room for one more."""
    if not bodies:
        return 0.0
    pitch = 2 * max(item_radius(b) for b in bodies) + 0.02
    return (len(bodies) + 1) * pitch + 0.3


def _row_offsets(count: int, pitch: float, rows: tuple[float, ...]) -> list[tuple[float, float]]:
    """(behind the front, sideways) for `count` items in `rows`, filled front first, each row centred
    and every other row half a pitch aside."""
    columns = max(1, math.ceil(count / len(rows)))
    out = []
    for index in range(count):
        row, column = index // columns, index % columns
        in_row = min(columns, count - row * columns)
        out.append((rows[row], (column - (in_row - 1) / 2 + (row % 2) / 2) * pitch))
    return out


# --- the whole scene --------------------------------------------------------------------------


def lay_out(tables: Mapping[str, Any], catalog: Catalog, seed: int = 0,
            params: LayoutParams = LayoutParams()) -> dict[str, Any]:
    """The scene's tables with every pose spelled out (see the module docstring); `tables` is not changed."""
    rng = random.Random(seed)
    out = {k: (dict(v) if isinstance(v, dict) else v) for k, v in tables.items()}
    for section in ("rooms", "locations", "furniture", "items"):
        out[section] = {name: dict(table) for name, table in tables.get(section, {}).items()}
    rooms, furniture, items = out["rooms"], out["furniture"], out["items"]
    if not rooms:
        raise UsageError("the scene has no rooms to lay out")
    facts = [str(f) for f in tables.get("state", {}).get("facts", ())]
    supports = _supports(facts)

    bodies = {name: item_body(name, table, catalog) for name, table in items.items()}
    for name, body in bodies.items():
        items[name].update({k: v for k, v in body.items() if k not in items[name]})

    pieces: dict[str, list[Piece]] = {room: [] for room in rooms}
    for name, table in furniture.items():
        if "position" not in table and "faucet_of" not in table and model_name(table, catalog) == FLOOR:
            table["model"] = FLOOR
        if "position" in table or table.get("model") == FLOOR or "faucet_of" in table:
            continue
        room = table.get("room")
        if room not in rooms:
            raise UsageError(f"furniture.{name} is in no room of the scene (room = {room!r})")
        piece = furniture_piece(name, table, catalog)
        held = [bodies[i] for i, (rel, s) in supports.items() if s == name and i in bodies]
        if table.get("type") == "surface":
            piece.width = max(piece.width, surface_width_for(held, piece.depth, params))
        elif table.get("type") == "container":
            piece.width = max(piece.width, container_width_for(held, params))
        pieces[room].append(piece)

    given = {name: tuple(map(float, t["extent"])) for name, t in rooms.items() if "extent" in t}
    if given and len(given) < len(rooms):
        missing = ", ".join(n for n in rooms if n not in given)
        raise UsageError(f"some rooms have an extent and others ({missing}) have none: give every room one, or none")
    walls = dict(tables.get("walls", {}))
    if given:
        extents, placed = given, _pack_given(given, pieces, furniture, walls, params, rng)
    else:
        extents, doors, placed = _grid_rooms(rooms, pieces, params, rng)
        walls = {"thickness": params.wall_thickness, "height": params.wall_height, "doorways": doors}
        out["walls"] = walls
        for name, extent in extents.items():
            rooms[name]["extent"] = [round(v, 3) for v in extent]
    for name, extent in extents.items():
        rooms[name].setdefault("waypoint", [round((extent[0] + extent[2]) / 2, 3), round((extent[1] + extent[3]) / 2, 3)])

    by_name = {p.piece.name: p for p in placed}
    for name, p in by_name.items():
        furniture[name].update(model=p.piece.model, position=_round(p.centre), size=_round(p.world_size),
                               approach=_round(p.approach_point))
    for name, table in furniture.items():
        if "faucet_of" in table and "position" not in table:
            _stand_faucet(name, table, furniture, by_name, catalog)
    for name, table in out["locations"].items():
        if "waypoint" not in table and table.get("room") in rooms:
            wx, wy = rooms[table["room"]]["waypoint"]
            table["waypoint"] = [round(wx + params.operator_offset, 3), wy]

    _check_reachable(out, placed, params)
    _place_items(out, tables, bodies, supports, params)
    return out


def _supports(facts: Iterable[str]) -> dict[str, tuple[str, str]]:
    """item -> (on | in, support) from the facts."""
    supports = {}
    for fact in facts:
        words = fact.strip("() ").split()
        if len(words) == 3 and words[0] in ("on", "in"):
            supports[words[1]] = (words[0], words[2])
    return supports


def _round(values) -> list[float]:
    return [round(float(v), 3) for v in values]


def _grid_rooms(rooms, pieces, params, rng):
    """Rooms in a grid: each column as wide as its widest room, each row as deep as its deepest."""
    cells = room_cells(rooms)
    occupied = set(cells.values())
    sizes = {name: minimal_size(pieces[name], sum((c + dc, r + dr) in occupied for dc, dr in
                                                  ((1, 0), (-1, 0), (0, 1), (0, -1))), params)
             for name, (c, r) in cells.items()}
    for _ in range(40):
        columns = max(c for c, _ in cells.values()) + 1
        rows = max(r for _, r in cells.values()) + 1
        widths = [max((sizes[n][0] for n, (c, _) in cells.items() if c == col), default=3.0) for col in range(columns)]
        depths = [max((sizes[n][1] for n, (_, r) in cells.items() if r == row), default=3.0) for row in range(rows)]
        xs = np.concatenate([[0.0], np.cumsum(widths)])
        ys = np.concatenate([[0.0], np.cumsum(depths)])
        extents = {n: (float(xs[c]), float(ys[r]), float(xs[c + 1]), float(ys[r + 1])) for n, (c, r) in cells.items()}
        doors = [[round(v, 3) for v in d] for d in doorways_between(extents, cells, params.door_width)]
        placed, failed = [], None
        for name in rooms:
            got = pack_room(extents[name], pieces[name], doors, params, rng)
            if got is None:
                failed = name
                break
            placed += got
        if failed is None:
            return extents, doors, placed
        w, h = sizes[failed]
        sizes[failed] = (w + params.grow, h) if w <= h * 1.3 else (w, h + params.grow)
        if max(sizes[failed]) > params.max_side:
            break
    raise UsageError(f"the furniture of room {failed!r} does not fit in a room of up to {params.max_side:.0f} m")


def _pack_given(extents, pieces, furniture, walls, params, rng):
    """Unposed pieces in rooms the scene gave extents: beside the pieces it placed."""
    doors = [list(map(float, d)) for d in walls.get("doorways", ())]
    placed = []
    for name, room_pieces in pieces.items():
        if not room_pieces:
            continue
        fixed = [_posed_footprint(t) for t in furniture.values() if t.get("room") == name and "position" in t]
        got = pack_room(extents[name], room_pieces, doors, params, rng, fixed)
        if got is None:
            raise UsageError(f"the unplaced furniture of room {name!r} does not fit along its walls; "
                             "give the room a larger extent or the furniture positions")
        placed += got
    return placed


def _posed_footprint(table: Mapping[str, Any]) -> Rect:
    (cx, cy), size = table["position"], table.get("size", (0.5, 0.5, 0.5))
    return (cx - size[0] / 2, cy - size[1] / 2, cx + size[0] / 2, cy + size[1] / 2)


def _stand_faucet(name: str, table: dict, furniture: Mapping[str, dict], by_name: Mapping[str, Placed],
                  catalog: Catalog) -> None:
    """A faucet at the back of its basin, a little to one side, facing the way the basin does."""
    basin = by_name.get(table["faucet_of"])
    if basin is None:
        raise UsageError(f"furniture.{name} runs into {table['faucet_of']!r}, which stands nowhere the layout placed")
    piece = furniture_piece(name, table, catalog)
    back = -basin.piece.depth / 2 + 0.05
    side = -0.1875 * basin.piece.width
    facing_x = abs(math.cos(basin.yaw)) > 0.5
    size = [piece.depth, piece.width, piece.height] if facing_x else [piece.width, piece.depth, piece.height]
    front = basin.piece.depth / 2 + basin.piece.approach[0]
    table.update(model=piece.model, position=_round(basin.to_world(back, side)), size=_round(size),
                 approach=_round(basin.to_world(front, side)))


def _check_reachable(out: Mapping[str, Any], placed: list[Placed], params: LayoutParams) -> None:
    rooms = {n: tuple(t["extent"]) for n, t in out["rooms"].items()}
    bounds = (min(r[0] for r in rooms.values()) - 0.2, min(r[1] for r in rooms.values()) - 0.2,
              max(r[2] for r in rooms.values()) + 0.2, max(r[3] for r in rooms.values()) + 0.2)
    walls = wall_boxes(rooms, out.get("walls", {})) if "doorways" in out.get("walls", {}) else []
    targets = {p.piece.name: p.approach_point for p in placed}
    targets.update({n: tuple(t["waypoint"]) for n, t in out["rooms"].items()})
    if not placed or not walls:
        return
    start = tuple(next(iter(out["rooms"].values()))["waypoint"])
    lost = reachable(bounds, [(c[:2], s[:2]) for c, s in walls], [p.footprint for p in placed], start, targets,
                     params.robot_radius, params.grid_resolution)
    if lost:
        raise UsageError(f"the layout leaves {', '.join(sorted(lost))} out of the base's reach; "
                         "give those pieces positions by hand")


def _place_items(out: Mapping[str, Any], tables: Mapping[str, Any], bodies: Mapping[str, Mapping[str, Any]],
                 supports: Mapping[str, tuple[str, str]], params: LayoutParams) -> None:
    """`at` for every item without one: rows on surfaces, a row in containers, apart in vessels."""
    furniture, items = out["furniture"], out["items"]
    held: dict[str, list[str]] = {}
    for name, (_, support) in supports.items():
        if name in items and "at" not in items[name]:
            held.setdefault(support, []).append(name)
    for support, names in held.items():
        radius = max(item_radius(bodies[n]) for n in names)
        if support in items:  # a vessel: a few centimetres apart round its middle
            room = item_radius(bodies[support]) - 0.03  # inside its wall, with a little play
            for name in names:  # what is too wide for it (a jar in a plate) is made small enough
                own = item_radius(items[name])
                if own > room > 0 and "size" not in tables["items"].get(name, {}):
                    items[name]["size"] = [round(v * room / own, 4) for v in items[name]["size"]]
            radius = max(item_radius(items[n]) for n in names)
            spread = max(0.0, item_radius(bodies[support]) - radius - 0.02) if support in bodies else 0.0
            for index, name in enumerate(names):
                angle = 2 * math.pi * index / len(names)
                r = spread if len(names) > 1 else 0.0
                items[name]["at"] = [round(r * math.cos(angle), 3), round(r * math.sin(angle), 3)]
            continue
        table = furniture.get(support, {})
        if table.get("model") == FLOOR:
            for index, name in enumerate(names):
                items[name]["at"] = [round(-params.hall[0] / 2 + 0.2 + index * (2 * radius + 0.1), 3),
                                     round(-params.hall[1] / 2 + 0.1, 3)]
            continue
        if "position" not in table:
            continue
        yaw, depth = _frame_of(table)
        c, s = math.cos(yaw), math.sin(yaw)
        if table.get("type") == "surface":
            rows = surface_rows(depth, radius, params)
            offsets = [(depth / 2 - behind, side) for behind, side in
                       _row_offsets(len(names), 2 * radius + params.item_gap, rows)]
        else:  # one row across the interior's middle, from one side, the other side left for one more
            pitch = 2 * radius + 0.02
            offsets = [(0.0, (index - len(names) / 2) * pitch) for index in range(len(names))]
        for name, (x, y) in zip(names, offsets):
            items[name]["at"] = [round(c * x - s * y, 3), round(s * x + c * y, 3)]


def _frame_of(table: Mapping[str, Any]) -> tuple[float, float]:
    """(yaw, depth) of a posed piece, as the physics reads them: facing its approach point."""
    cx, cy = table["position"]
    ax, ay = table.get("approach", (cx + 1.0, cy))
    sx, sy, _ = table["size"]
    if abs(ax - cx) >= abs(ay - cy):
        return (0.0 if ax >= cx else math.pi), sx
    return (math.pi / 2 if ay >= cy else -math.pi / 2), sy


def laid_out(scene, seed: int | None = None, params: LayoutParams = LayoutParams()):
    """`scene` with every pose spelled out: itself when it gives them all, else laid out from its tables.

    The seed is the scene's ``layout_seed`` unless one is given; a malformed table is a UsageError.
    """
    from cogplan.world.scene import scene_from_tables

    if not needs_layout(scene.layout):
        return scene
    seed = int(scene.layout.get("layout_seed", 0)) if seed is None else seed
    catalog = load_catalog(scene.domain_path.parent)
    try:
        tables = lay_out(scene.layout, catalog, seed, params)
        return scene_from_tables(scene.path, tables)
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise UsageError(f"scene {scene.name!r} cannot be laid out: {exc}") from exc
