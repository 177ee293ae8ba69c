"""Furniture shapes in their own frame: x points out of the front, towards where the robot stands.

Each builder turns a scene table (size in world axes, already turned into depth × width × height)
into box parts, the moving link if there is one, and the boxes that count as "on" and "in" it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, NamedTuple, TypeVar

from cogplan.backends.pybullet.urdf import BoxPart, FurnitureModel, MovingLink

WOOD = (0.62, 0.45, 0.30, 1.0)
LIGHT_WOOD = (0.80, 0.68, 0.50, 1.0)
WHITE = (0.92, 0.92, 0.94, 1.0)
STEEL = (0.70, 0.72, 0.75, 1.0)
DARK = (0.20, 0.20, 0.22, 1.0)
FABRIC = (0.35, 0.42, 0.55, 1.0)
WALL = 0.03  # thickness of carcass walls
F = TypeVar("F", bound=Callable[..., "Shape"])


class Box(NamedTuple):
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]


@dataclass(frozen=True)
class Shape:
    """What the world needs from a furniture model besides its parts."""

    model: FurnitureModel
    top: float  # height of the surface items stand on (surfaces) or of the carcass
    interior: Box | None = None  # in the frame of `interior_link` (-1 base, 0 the moving link)
    interior_link: int = -1
    handle: tuple[float, float, float] | None = None  # grasp point on the moving link, its frame


def _box(center, size, rgba) -> BoxPart:
    return BoxPart(tuple(center), tuple(size), rgba)


def table(name: str, depth: float, width: float, height: float, colour=WOOD) -> Shape:
    slab = 0.04
    leg = 0.05
    parts = [_box((0, 0, height - slab / 2), (depth, width, slab), colour)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            centre = (sx * (depth / 2 - leg), sy * (width / 2 - leg), (height - slab) / 2)
            parts.append(_box(centre, (leg, leg, height - slab), DARK))
    return Shape(FurnitureModel(name, tuple(parts)), top=height)


def block(name: str, depth: float, width: float, height: float, colour=LIGHT_WOOD) -> Shape:
    return Shape(FurnitureModel(name, (_box((0, 0, height / 2), (depth, width, height), colour),)), top=height)


def sofa(name: str, depth: float, width: float, height: float) -> Shape:
    back = 0.15
    parts = (
        _box((0, 0, height / 2), (depth, width, height), FABRIC),
        _box((-depth / 2 + back / 2, 0, height + 0.2), (back, width, 0.4), FABRIC),
    )
    return Shape(FurnitureModel(name, parts), top=height)


def basin(name: str, depth: float, width: float, height: float, bowl: float = 0.2) -> Shape:
    """A sink: a cabinet with an open steel box on top."""
    floor = height - bowl
    parts = [_box((0, 0, floor / 2), (depth, width, floor), WHITE)]
    wall_z = floor + bowl / 2
    parts += [
        _box((depth / 2 - WALL / 2, 0, wall_z), (WALL, width, bowl), STEEL),
        _box((-depth / 2 + WALL / 2, 0, wall_z), (WALL, width, bowl), STEEL),
        _box((0, width / 2 - WALL / 2, wall_z), (depth - 2 * WALL, WALL, bowl), STEEL),
        _box((0, -width / 2 + WALL / 2, wall_z), (depth - 2 * WALL, WALL, bowl), STEEL),
    ]
    inner = Box((-depth / 2 + WALL, -width / 2 + WALL, floor), (depth / 2 - WALL, width / 2 - WALL, height + 0.05))
    return Shape(FurnitureModel(name, tuple(parts)), top=height, interior=inner)


def fridge(name: str, depth: float, width: float, height: float, shelf: float = 0.8) -> Shape:
    """A cabinet open at the front above a solid lower block, closed by a door hinged at its -y edge."""
    parts = (
        _box((0, 0, shelf / 2), (depth, width, shelf), WHITE),
        _box((-depth / 2 + WALL / 2, 0, height / 2), (WALL, width, height), WHITE),
        _box((0, width / 2 - WALL / 2, height / 2), (depth, WALL, height), WHITE),
        _box((0, -width / 2 + WALL / 2, height / 2), (depth, WALL, height), WHITE),
        _box((0, 0, height - WALL / 2), (depth, width, WALL), WHITE),
    )
    door_t = 0.04
    handle_out = 0.06
    handle_y = width - 0.07
    handle_z = 1.0
    door_parts = (
        _box((door_t / 2, width / 2, height / 2), (door_t, width, height - 0.02), WHITE),
        _box((door_t + handle_out / 2, handle_y, handle_z - 0.04), (handle_out, 0.02, 0.02), DARK),  # post
        _box((door_t + handle_out - 0.01, handle_y, handle_z), (0.02, 0.02, 0.1), DARK),  # knob standing up
    )
    # The hinge axis points down so that a positive angle swings the free (+y) edge out to +x.
    door = MovingLink("revolute", (depth / 2 + 0.004, -width / 2, 0.0), (0, 0, -1), (0.0, 1.75), door_parts, mass=3.0)
    inner = Box((-depth / 2 + WALL, -width / 2 + WALL, shelf), (depth / 2, width / 2 - WALL, height - WALL))
    handle = (door_t + handle_out - 0.01, handle_y, handle_z + 0.02)  # 3 cm below the knob's top
    return Shape(FurnitureModel(name, parts, door), top=height, interior=inner, handle=handle)


def drawer_cabinet(name: str, depth: float, width: float, height: float, travel: float = 0.38) -> Shape:
    """A cabinet with one open-topped drawer under its top plate, sliding out along +x."""
    top_t = 0.03
    box_h = 0.15
    box_top = height - top_t - 0.04
    box_bottom = box_top - box_h
    parts = (
        _box((0, 0, (box_bottom - 0.02) / 2), (depth, width, box_bottom - 0.02), LIGHT_WOOD),
        _box((0, 0, height - top_t / 2), (depth, width, top_t), WOOD),
        _box((-depth / 2 + WALL / 2, 0, height / 2), (WALL, width, height), LIGHT_WOOD),
        _box((0, width / 2 - WALL / 2, height / 2), (depth, WALL, height), LIGHT_WOOD),
        _box((0, -width / 2 + WALL / 2, height / 2), (depth, WALL, height), LIGHT_WOOD),
    )
    bd = depth - 0.08  # drawer box depth
    bw = width - 2 * WALL - 0.02
    t = 0.012
    zc = box_h / 2
    front_h = height - top_t - box_bottom - 0.01
    box_parts = (
        _box((0, 0, t / 2), (bd, bw, t), LIGHT_WOOD),
        _box((-bd / 2 + t / 2, 0, zc), (t, bw, box_h), LIGHT_WOOD),
        _box((0, bw / 2 - t / 2, zc), (bd, t, box_h), LIGHT_WOOD),
        _box((0, -bw / 2 + t / 2, zc), (bd, t, box_h), LIGHT_WOOD),
        _box((bd / 2 + 0.01, 0, front_h / 2 - 0.005), (0.02, width - 0.01, front_h), WOOD),
        _box((bd / 2 + 0.02 + 0.03, 0, front_h * 0.45), (0.06, 0.02, 0.02), DARK),  # post
        _box((bd / 2 + 0.02 + 0.05, 0, front_h * 0.45 + 0.04), (0.02, 0.02, 0.08), DARK),  # knob
    )
    # The drawer link's frame sits at its bottom centre; closed, its front panel is flush with the cabinet.
    origin = (depth / 2 - 0.02 - bd / 2, 0.0, box_bottom)
    slide = MovingLink("prismatic", origin, (1, 0, 0), (0.0, travel), box_parts, mass=1.5)
    inner = Box((-bd / 2 + t, -bw / 2 + t, t), (bd / 2 - t, bw / 2 - t, box_h + 0.03))
    handle = (bd / 2 + 0.02 + 0.05, 0.0, front_h * 0.45 + 0.05)  # 3 cm below the knob's top
    return Shape(FurnitureModel(name, parts, slide), top=height, interior=inner, interior_link=0, handle=handle)


# Model name (a furniture table's `model`) -> builder; a model no builder is known for is a block.
BUILDERS: dict[str, Callable[[str, float, float, float], Shape]] = {
    "table": table,
    "block": block,
    "sofa": sofa,
    "sink": basin,
    "fridge": fridge,
    "drawer": drawer_cabinet,
}


def model(name: str) -> Callable[[F], F]:
    """Register a furniture builder under a model name, from any module (see registry.py)."""

    def register(builder: F) -> F:
        BUILDERS[name] = builder
        return builder

    return register


def default_model(kind: str, openable: bool, height: float, noun: str) -> str:
    """The model for a furniture table that names none: guessed from its type and size."""
    if kind == "container":
        if not openable:
            return "sink"
        return "fridge" if height > 1.2 else "drawer"
    if kind == "appliance":
        return {"lamp": "lamp", "faucet": "faucet", "tap": "faucet"}.get(noun, "appliance")
    if noun == "table":
        return "table"
    return "sofa" if noun == "sofa" else "block"


def model_of(obj, height: float) -> str:
    """The model a scene object is built as: its own `model`, else the default for its kind."""
    props = obj.properties
    return props.get("model") or default_model(obj.type, bool(props.get("openable")), height, obj.noun)
