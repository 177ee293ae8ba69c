"""The bodies of a scene: floor, walls, furniture, items and dirt marks, built from the scene file.

Furniture is built in its own frame (x out of the front, towards its `approach` point) and turned
into the room; items start at their `at` offset on or in the support named by the initial facts.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pybullet as p

from cogplan.backends.pybullet import furniture as shapes
from cogplan.backends.pybullet.furniture import Box, Shape
from cogplan.backends.pybullet.items import COLOURS, ItemBody, build_item, item_extents
from cogplan.backends.pybullet.params import XYZ, Quaternion
from cogplan.backends.pybullet.quiet import stdout_to_stderr
from cogplan.backends.pybullet.urdf import write_urdf
from cogplan.world import Scene
from cogplan.errors import UsageError
from cogplan.world.bodies import load_catalog
from cogplan.world.walls import wall_boxes

MARK_COLOUR = (0.35, 0.22, 0.08, 1.0)


@dataclass(frozen=True)
class FurnitureBody:
    """A piece of furniture as built: its body, frame in the room, and the boxes that matter."""

    name: str
    kind: str  # its scene type: surface, container, appliance
    body: int
    shape: Shape
    center: tuple[float, float]
    yaw: float
    depth: float
    width: float
    height: float

    @property
    def normal(self) -> tuple[float, float]:
        """Unit vector out of the front, towards where the robot stands."""
        return (math.cos(self.yaw), math.sin(self.yaw))

    @property
    def joint(self) -> int | None:
        return 0 if self.shape.model.moving is not None else None

    def to_world(self, local: tuple[float, float, float]) -> tuple[float, float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        x, y, z = local
        return (self.center[0] + c * x - s * y, self.center[1] + s * x + c * y, z)

    def to_local_xy(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.center[0], y - self.center[1]
        return (c * dx + s * dy, -s * dx + c * dy)


@dataclass(frozen=True)
class Floor:
    """A room's floor as a surface: the floor plane within the room's extent."""

    name: str
    room: str
    extent: tuple[float, float, float, float]

    def contains(self, x: float, y: float) -> bool:
        xmin, ymin, xmax, ymax = self.extent
        return xmin <= x < xmax and ymin <= y < ymax


@dataclass
class World:
    client: int
    floor: int
    walls: list[int]
    furniture: dict[str, FurnitureBody]
    items: dict[str, ItemBody]
    marks: dict[str, list[int]]  # surface -> dirt mark bodies still there
    rooms: dict[str, tuple[float, float, float, float]]
    waypoints: dict[str, tuple[float, float]]
    approaches: dict[str, tuple[float, float]]
    floors: dict[str, Floor] = field(default_factory=dict)
    person: int | None = None  # the operator's stand-in (visual only)
    keep_out: list[tuple[float, float, float, float]] = field(default_factory=list)  # floor the base avoids
    _folder: Path = field(repr=False, default=Path("."))

    def body_names(self) -> dict[int, str]:
        names = {f.body: f.name for f in self.furniture.values()}
        names.update({i.body: i.name for i in self.items.values()})
        return names

    def remove_files(self) -> None:
        shutil.rmtree(self._folder, ignore_errors=True)


def _furniture_frame(props: Mapping[str, Any]) -> tuple[float, float, float, float]:
    """Yaw facing the approach point, and the size as depth, width, height."""
    cx, cy = props["position"]
    ax, ay = props.get("approach", (cx + 1.0, cy))
    sx, sy, sz = props["size"]
    if abs(ax - cx) >= abs(ay - cy):
        yaw = 0.0 if ax >= cx else math.pi
        return yaw, sx, sy, sz
    yaw = math.pi / 2 if ay >= cy else -math.pi / 2
    return yaw, sy, sx, sz


def _static_box(client: int, center, size, rgba, collide: bool = True) -> int:
    half = [s / 2 for s in size]
    visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    collision = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client) if collide else -1
    return p.createMultiBody(0, collision, visual, list(center), physicsClientId=client)


def _build_walls(client: int, layout: Mapping[str, Any], rooms) -> list[int]:
    walls_cfg = layout.get("walls", {})
    colour = (0.85, 0.83, 0.78, 1.0)
    if "doorways" in walls_cfg:  # every room edge a wall, with the doorways the scene (or its layout) gives
        return [_static_box(client, centre, size, colour) for centre, size in wall_boxes(rooms, walls_cfg)]
    t = walls_cfg.get("thickness", 0.1)
    h = walls_cfg.get("height", 1.0)
    door_lo, door_hi = walls_cfg.get("doorway", (1.4, 2.6))
    xmin = min(r[0] for r in rooms.values())
    ymin = min(r[1] for r in rooms.values())
    xmax = max(r[2] for r in rooms.values())
    ymax = max(r[3] for r in rooms.values())
    walls = [
        _static_box(client, ((xmin + xmax) / 2, ymin, h / 2), (xmax - xmin + t, t, h), colour),
        _static_box(client, ((xmin + xmax) / 2, ymax, h / 2), (xmax - xmin + t, t, h), colour),
        _static_box(client, (xmin, (ymin + ymax) / 2, h / 2), (t, ymax - ymin, h), colour),
        _static_box(client, (xmax, (ymin + ymax) / 2, h / 2), (t, ymax - ymin, h), colour),
    ]
    # Inner walls: every shared room edge at constant x, with the doorway gap left open.
    edges = sorted({r[2] for r in rooms.values()} & {r[0] for r in rooms.values()})
    for x in edges:
        for lo, hi in ((ymin, door_lo), (door_hi, ymax)):
            if hi - lo > 1e-6:
                walls.append(_static_box(client, (x, (lo + hi) / 2, h / 2), (t, hi - lo, h), colour))
    return walls


def _build_furniture(client: int, name: str, obj, folder: Path) -> FurnitureBody:
    props = obj.properties
    yaw, depth, width, height = _furniture_frame(props)
    model = props.get("model") or shapes.default_model(obj.type, bool(props.get("openable")), height, obj.noun)
    shape = shapes.BUILDERS.get(model, shapes.block)(name, depth, width, height)
    path = write_urdf(shape.model, folder)
    cx, cy = props["position"]
    with stdout_to_stderr():
        body = p.loadURDF(
            str(path),
            [cx, cy, 0.0],
            p.getQuaternionFromEuler([0, 0, yaw]),
            useFixedBase=True,
            physicsClientId=client,
        )
    if shape.model.moving is not None:
        # No motor on the hinge or slide: it moves only when something pushes or pulls it.
        p.setJointMotorControl2(body, 0, p.VELOCITY_CONTROL, force=0.5, physicsClientId=client)
    return FurnitureBody(name, obj.type, body, shape, (cx, cy), yaw, depth, width, height)


# How far short of its limit a door or drawer the initial facts say is open stands: where `open` leaves it.
OPEN_SHORT_OF_LIMIT = {"revolute": 0.25, "prismatic": 0.02}


def _open_as_told(client: int, world: World, scene: Scene) -> None:
    """Doors and drawers the initial facts say are open stand open, as the open skill leaves them."""
    for atom in scene.initial_state:
        furn = world.furniture.get(atom.args[0]) if atom.predicate == "open" and atom.args else None
        moving = furn.shape.model.moving if furn is not None else None
        if moving is not None:
            angle = moving.limits[1] - OPEN_SHORT_OF_LIMIT.get(moving.joint_type, 0.0)
            p.resetJointState(furn.body, 0, angle, physicsClientId=client)


def interior_box_world(client: int, furn: FurnitureBody) -> tuple[tuple, tuple, Box]:
    """The interior's frame (position, orientation) in the world, and the box in that frame."""
    if furn.shape.interior_link == -1:
        pos, orn = p.getBasePositionAndOrientation(furn.body, physicsClientId=client)
    else:
        state = p.getLinkState(furn.body, furn.shape.interior_link, physicsClientId=client)
        pos, orn = state[4], state[5]
    return pos, orn, furn.shape.interior


def local_to_world(frame_pos: XYZ, frame_orn: Quaternion, local: XYZ) -> tuple[float, float, float]:
    return p.multiplyTransforms(frame_pos, frame_orn, local, (0, 0, 0, 1))[0]


def _start_position(client: int, world: World, support: str, relation: str, at, half_height: float):
    if support in world.floors:
        x, y = world.approaches[support]
        return (x + at[0], y + at[1], half_height + 0.002)
    if support in world.items:
        vessel = world.items[support]
        (x, y, z), _ = p.getBasePositionAndOrientation(vessel.body, physicsClientId=client)
        bottom = vessel.hollow.bottom if vessel.hollow else vessel.height / 2
        return (x + at[0], y + at[1], z + bottom + half_height + 0.002)
    furn = world.furniture[support]
    if relation == "on":
        return (furn.center[0] + at[0], furn.center[1] + at[1], furn.shape.top + half_height + 0.002)
    pos, orn, box = interior_box_world(client, furn)
    centre = ((box.lo[0] + box.hi[0]) / 2, (box.lo[1] + box.hi[1]) / 2, box.lo[2])
    x, y, z = local_to_world(pos, orn, centre)
    return (x + at[0], y + at[1], z + half_height + 0.002)


def mark_positions(
    furn: FurnitureBody, rows: tuple[float, ...] = (0.08, 0.2), columns: int = 4
) -> list[tuple[float, float, float]]:
    """Where dirt lies: a band along the front of the top, the part a robot standing there reaches."""
    inset = 0.15
    span = furn.width - 2 * inset
    out = []
    for row in rows:
        for i in range(columns):
            lateral = -span / 2 + span * i / max(columns - 1, 1)
            out.append(furn.to_world((furn.depth / 2 - row, lateral, furn.shape.top + 0.0008)))
    return out


def _build_marks(client: int, furn: FurnitureBody) -> list[int]:
    visual = p.createVisualShape(
        p.GEOM_BOX, halfExtents=[0.03, 0.03, 0.0008], rgbaColor=MARK_COLOUR, physicsClientId=client
    )
    return [p.createMultiBody(0, -1, visual, list(pos), physicsClientId=client) for pos in mark_positions(furn)]


def _catalog_colours(scene: Scene) -> Mapping[str, Any]:
    """The colours the domain's item catalog names, for a domain that has one."""
    try:
        return load_catalog(scene.domain_path.parent).colours
    except UsageError:
        return {}


def _build_person(client: int, at: tuple[float, float]) -> int:
    """A stand-in for the operator, to be seen only: the robot keeps its distance by itself."""
    visual = p.createVisualShapeArray(
        shapeTypes=[p.GEOM_CYLINDER, p.GEOM_SPHERE],
        radii=[0.18, 0.12],
        lengths=[1.45, 0.0],
        rgbaColors=[(0.25, 0.45, 0.35, 1), (0.9, 0.75, 0.6, 1)],
        visualFramePositions=[[0, 0, 0.725], [0, 0, 1.6]],
        visualFrameOrientations=[[0, 0, 0, 1], [0, 0, 0, 1]],
        physicsClientId=client,
    )
    return p.createMultiBody(0, -1, visual, [at[0], at[1], 0.0], physicsClientId=client)


def body_kinds(scene: Scene) -> tuple[str, str, str, str]:
    """The domain types built as rooms, furniture, surfaces and items: its [roles] room, furniture,
    surface and graspable (the household's room, furniture, surface and item by default)."""
    role = scene.domain.role
    return role("room", "room"), role("furniture", "furniture"), role("surface", "surface"), role("graspable", "item")


def support_relations(scene: Scene) -> dict[str, str]:
    """The predicates that put an item on a surface ("on") or in a container ("in"): those perceived by
    the tests rests-on and lies-in ([perception] in domain.toml)."""
    tested = {"rests-on": "on", "lies-in": "in"}
    return {predicate: tested[test] for predicate, test in scene.domain.perception.items() if test in tested}


def build_world(client: int, scene: Scene, seed: int) -> World:
    """Create every body of `scene` (laid out: every pose given, see `world.layout.laid_out`) in
    `client`; `seed` jitters item start poses by a few millimetres."""
    rng = np.random.default_rng(seed)
    layout = scene.layout
    colours = {**_catalog_colours(scene), **COLOURS}
    room_type, furniture_type, surface_type, item_type = body_kinds(scene)
    rooms = {obj.name: tuple(obj.properties["extent"]) for obj in scene.of_type(room_type) if "extent" in obj.properties}
    if not rooms:
        raise UsageError(f"scene {scene.name!r} has no {room_type} with an extent, so the physics has no floor to "
                         f"build: give one an extent = [xmin, ymin, xmax, ymax], or run it with --backend symbolic")
    waypoints = {obj.name: tuple(obj.properties["waypoint"]) for obj in scene.objects.values()
                 if "waypoint" in obj.properties}
    folder = Path(tempfile.mkdtemp(prefix="cogplan-scene-"))

    xs = [r[0] for r in rooms.values()] + [r[2] for r in rooms.values()]
    ys = [r[1] for r in rooms.values()] + [r[3] for r in rooms.values()]
    middle = [(min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2, -0.005]
    plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
    floor_visual = p.createVisualShape(
        p.GEOM_BOX, halfExtents=[max(xs) - min(xs) + 4, max(ys) - min(ys) + 4, 0.005], rgbaColor=(0.62, 0.6, 0.56, 1),
        visualFramePosition=middle, physicsClientId=client,
    )
    floor = p.createMultiBody(0, plane, floor_visual, [0, 0, 0], physicsClientId=client)
    walls = _build_walls(client, layout, rooms)

    furniture = {}
    approaches = {}
    floors = {}
    for obj in scene.of_type(furniture_type):
        name = obj.name
        if name in rooms:
            continue
        if obj.properties.get("model") == "floor":
            floors[name] = Floor(name, obj.room, rooms[obj.room])
            approaches[name] = waypoints[obj.room]
            continue
        furniture[name] = _build_furniture(client, name, obj, folder)
        approaches[name] = tuple(obj.properties.get("approach", obj.properties["position"]))
    world = World(client, floor, walls, furniture, {}, {}, rooms, waypoints, approaches, floors, _folder=folder)
    _open_as_told(client, world, scene)

    supports = {}
    relations = support_relations(scene)
    for atom in scene.initial_state:
        if atom.predicate in relations and len(atom.args) == 2:
            supports[atom.args[0]] = (relations[atom.predicate], atom.args[1])
    # Items in vessels come last, once their vessel stands.
    items = [obj.name for obj in scene.of_type(item_type)]
    for name in sorted(items, key=lambda n: supports.get(n, ("", ""))[1] in items):
        props = scene.objects[name].properties
        if name not in supports:
            continue  # an item on no support has no place to start
        relation, support = supports[name]
        at = np.asarray(props.get("at", (0.0, 0.0)), float) + rng.uniform(-0.003, 0.003, 2)
        half = item_extents(props)[2] / 2
        position = _start_position(client, world, support, relation, at, half)
        world.items[name] = build_item(client, name, props, position, float(rng.uniform(-0.02, 0.02)), colours)

    if "user" in waypoints:
        world.person = _build_person(client, waypoints["user"])
    for furn in furniture.values():
        dirty = scene.is_a(furn.name, surface_type) and scene.objects[furn.name].properties.get("dirt", False)
        if dirty and not any(a.predicate == "clean" and a.args == (furn.name,) for a in scene.initial_state):
            world.marks[furn.name] = _build_marks(client, furn)
    return world
