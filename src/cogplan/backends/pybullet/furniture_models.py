"""The furniture of any room, built from the few mechanisms the skills were proven on.

Whatever holds things reuses a kitchen model's geometry with another look: hinged-door
containers are the fridge's carcass, shelf and door (a cabinet, a refrigerator) or the
microwave's (a safe); open containers are the sink's basin, its floor 0.2 m below the rim (a
bin, a hamper, a bathtub, a toaster, a box). Surfaces are a top at the scene's height with a look of their own
below it; what rises above the top (a sofa's back, a bed's headboard, a toilet's tank, a coffee
machine) stands behind the band near the front where `free_spot_on` puts things.
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.backends.pybullet.appliance_models import CHROME, GLASS, microwave
from cogplan.backends.pybullet.furniture import (
    DARK,
    FABRIC,
    LIGHT_WOOD,
    STEEL,
    WALL,
    WHITE,
    WOOD,
    Box,
    Shape,
    basin,
    fridge,
    model,
    table,
)
from cogplan.backends.pybullet.urdf import BoxPart, FurnitureModel

STONE = (0.55, 0.55, 0.52, 1.0)
GUNMETAL = (0.30, 0.32, 0.34, 1.0)
CARDBOARD = (0.72, 0.56, 0.38, 1.0)
WICKER = (0.76, 0.66, 0.45, 1.0)
BIN_GREEN = (0.22, 0.38, 0.28, 1.0)
LINEN = (0.93, 0.92, 0.88, 1.0)
LEATHER = (0.45, 0.28, 0.18, 1.0)
PICTURE = (0.30, 0.45, 0.60, 1.0)
SLAB = 0.04  # thickness of a top
PAST_SQUARE = 1.85  # a door's limit, the microwave's: the open skill swings it to 0.25 short of this
HINGE_BAND = 0.25  # the part of a shelf by the hinge where nothing is put


def _box(center, size, rgba) -> BoxPart:
    return BoxPart(tuple(center), tuple(size), rgba)


def recoloured(shape: Shape, palette: dict) -> Shape:
    """The same bodies, joints and boxes in other colours: a new look on a proven mechanism."""

    def paint(parts):
        return tuple(part._replace(rgba=palette.get(part.rgba, part.rgba)) for part in parts)

    old = shape.model
    moving = replace(old.moving, parts=paint(old.moving.parts)) if old.moving is not None else None
    return replace(shape, model=FurnitureModel(old.name, paint(old.base_parts), moving))


def _surface(name: str, height: float, parts) -> Shape:
    return Shape(FurnitureModel(name, tuple(parts)), top=height)


# --- containers -------------------------------------------------------------------------------


def _door_clear(shape: Shape, width: float) -> Shape:
    """The door opens past square, as the microwave's does, so that it keeps to its hinge's side; and
    what counts as inside starts `HINGE_BAND` from the hinge's edge, so that wherever an item is put
    in, the base has free floor in front of it beside the open door (navigation keeps 0.3 m off it)."""
    lo, hi = shape.interior
    inside = Box((lo[0], max(lo[1], -width / 2 + HINGE_BAND), lo[2]), hi)
    door = replace(shape.model.moving, limits=(0.0, PAST_SQUARE))
    return replace(shape, model=replace(shape.model, moving=door), interior=inside)


@model("cabinet")
def cabinet(name: str, depth: float, width: float, height: float) -> Shape:
    """A cupboard, wardrobe, chest or crate: the fridge's door and shelf in wood (height ≥ 1.2 m)."""
    return _door_clear(recoloured(fridge(name, depth, width, height), {WHITE: LIGHT_WOOD}), width)


@model("refrigerator")
def refrigerator(name: str, depth: float, width: float, height: float) -> Shape:
    """The kitchen's fridge with the cabinet's door, for rooms laid out automatically."""
    return _door_clear(fridge(name, depth, width, height), width)


@model("safe")
def safe(name: str, depth: float, width: float, height: float) -> Shape:
    """A steel safe on a stand: the microwave's cavity and door, without its switch."""
    shape = microwave(name, depth, width, height)
    return _door_clear(recoloured(shape, {WHITE: GUNMETAL, GLASS: DARK, STEEL: DARK}), width)


def _open_container(palette: dict):
    def build(name: str, depth: float, width: float, height: float) -> Shape:
        return recoloured(basin(name, depth, width, height), palette)

    build.__doc__ = "An open box on a solid base (a false bottom): the sink's basin, another colour."
    return build


garbage_can = model("garbage_can")(_open_container({WHITE: BIN_GREEN, STEEL: BIN_GREEN}))
laundry_hamper = model("laundry_hamper")(_open_container({WHITE: WICKER, STEEL: WICKER}))
box = model("box")(_open_container({WHITE: CARDBOARD, STEEL: CARDBOARD}))
bathtub = model("bathtub")(_open_container({STEEL: WHITE}))
toaster = model("toaster")(_open_container({WHITE: STONE, STEEL: CHROME}))


# --- surfaces ---------------------------------------------------------------------------------


@model("counter")
def counter(name: str, depth: float, width: float, height: float) -> Shape:
    """Cupboards under a stone top, their doors drawn on the front."""
    parts = [
        _box((0, 0, (height - SLAB) / 2), (depth, width, height - SLAB), LIGHT_WOOD),
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), STONE),
    ]
    doors = max(1, round(width / 0.6))
    for i in range(doors):
        y = -width / 2 + width * (i + 0.5) / doors
        parts.append(_box((depth / 2 + 0.002, y, height / 2), (0.004, width / doors - 0.03, height - 0.2), WOOD))
    return _surface(name, height, parts)


def _table_look(colour):
    def build(name: str, depth: float, width: float, height: float) -> Shape:
        return table(name, depth, width, height, colour)

    build.__doc__ = "A top on four legs."
    return build


dining_table = model("dining_table")(_table_look(WOOD))
side_table = model("side_table")(_table_look(DARK))
coffee_table = model("coffee_table")(_table_look(LIGHT_WOOD))


@model("desk")
def desk(name: str, depth: float, width: float, height: float) -> Shape:
    """A top on a drawer pedestal at its +y end and a leg panel at the other, a panel at the back."""
    under = height - SLAB
    pedestal = min(0.4, width / 3)
    parts = (
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), WOOD),
        _box((0, width / 2 - pedestal / 2, under / 2), (depth - 0.04, pedestal, under), LIGHT_WOOD),
        _box((0, -width / 2 + WALL / 2, under / 2), (depth - 0.04, WALL, under), LIGHT_WOOD),
        _box((-depth / 2 + WALL, 0, under * 0.6), (WALL, width - 0.1, under * 0.5), LIGHT_WOOD),
        _box((depth / 2 - 0.018, width / 2 - pedestal / 2, under - 0.1), (0.004, pedestal - 0.04, 0.12), WOOD),
    )
    return _surface(name, height, parts)


def _chest_of_drawers(name: str, depth: float, width: float, height: float, body, fronts, rows: int) -> Shape:
    parts = [
        _box((0, 0, (height - SLAB) / 2), (depth, width, height - SLAB), body),
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), fronts),
    ]
    step = (height - SLAB - 0.1) / rows
    for i in range(rows):
        z = 0.1 + step * (i + 0.5)
        parts.append(_box((depth / 2 + 0.002, 0, z), (0.004, width - 0.06, step - 0.03), fronts))
        parts.append(_box((depth / 2 + 0.006, 0, z), (0.006, 0.12, 0.02), DARK))  # a flat pull
    return _surface(name, height, parts)


@model("dresser")
def dresser(name: str, depth: float, width: float, height: float) -> Shape:
    """A chest of drawers; the drawers are drawn, only its top takes things."""
    return _chest_of_drawers(name, depth, width, height, LIGHT_WOOD, WOOD, 3)


@model("tv_stand")
def tv_stand(name: str, depth: float, width: float, height: float) -> Shape:
    """A low media cabinet."""
    return _chest_of_drawers(name, depth, width, height, DARK, GUNMETAL, 1)


@model("shelf")
def shelf(name: str, depth: float, width: float, height: float) -> Shape:
    """A bookcase: sides, back and boards; things go on its top."""
    parts = [
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), WOOD),
        _box((-depth / 2 + WALL / 2, 0, height / 2), (WALL, width, height), WOOD),
        _box((0, width / 2 - WALL / 2, height / 2), (depth, WALL, height), WOOD),
        _box((0, -width / 2 + WALL / 2, height / 2), (depth, WALL, height), WOOD),
        _box((0, 0, 0.05), (depth, width, 0.1), WOOD),
    ]
    for z in (height * 0.36, height * 0.68):
        parts.append(_box((0, 0, z), (depth, width - 2 * WALL, 0.025), LIGHT_WOOD))
    return _surface(name, height, parts)


@model("cart")
def cart(name: str, depth: float, width: float, height: float) -> Shape:
    """A steel rack on four posts; things go on its top shelf."""
    post = 0.025
    parts = [_box((0, 0, z), (depth, width, 0.02), STEEL) for z in (0.12, height * 0.55, height - 0.01)]
    for sx in (-1, 1):
        for sy in (-1, 1):
            parts.append(_box((sx * (depth - post) / 2, sy * (width - post) / 2, height / 2), (post, post, height), DARK))
    return _surface(name, height, parts)


@model("bed")
def bed(name: str, depth: float, width: float, height: float) -> Shape:
    """A frame and mattress, long side to the front, the headboard at the +y end rising above it."""
    frame = height - 0.2
    parts = (
        _box((0, 0, frame / 2), (depth, width, frame), WOOD),
        _box((0, 0, frame + 0.1), (depth, width - 0.06, 0.2), LINEN),
        _box((0, width / 2 - 0.03, (height + 0.45) / 2), (depth, 0.06, height + 0.45), WOOD),
        _box((0, width / 2 - 0.25, height + 0.04), (depth * 0.7, 0.3, 0.08), WHITE),  # the pillow
    )
    return _surface(name, height, parts)


def _seat(name: str, depth: float, width: float, height: float, colour, arms: bool) -> Shape:
    back = 0.15
    parts = [
        _box((0, 0, height / 2), (depth, width, height), colour),
        _box((-depth / 2 + back / 2, 0, height + 0.2), (back, width, 0.4), colour),
    ]
    if arms:
        for sign in (-1, 1):
            parts.append(_box((0, sign * (width / 2 - 0.05), height + 0.1), (depth, 0.1, 0.2), colour))
    return _surface(name, height, parts)


@model("armchair")
def armchair(name: str, depth: float, width: float, height: float) -> Shape:
    """A seat with a back and arms; things go on the seat, clear of the arms."""
    return _seat(name, depth, width, height, LEATHER, arms=True)


@model("ottoman")
def ottoman(name: str, depth: float, width: float, height: float) -> Shape:
    """A padded footstool: a base and a cushion."""
    cushion = 0.1
    parts = (
        _box((0, 0, (height - cushion) / 2), (depth - 0.04, width - 0.04, height - cushion), DARK),
        _box((0, 0, height - cushion / 2), (depth, width, cushion), FABRIC),
    )
    return _surface(name, height, parts)


@model("toilet")
def toilet(name: str, depth: float, width: float, height: float) -> Shape:
    """A pedestal, a bowl and its closed lid (the surface), a tank behind rising above it."""
    tank = 0.2
    lid = 0.03
    front = depth - tank
    seat_x = -depth / 2 + tank + front / 2
    parts = (
        _box((seat_x, 0, (height - 0.15) / 2), (front * 0.6, width * 0.6, height - 0.15), WHITE),
        _box((seat_x, 0, height - 0.075 - lid / 2), (front, width, 0.15 - lid), WHITE),  # the bowl
        _box((seat_x, 0, height - lid / 2), (front, width, lid), LINEN),  # the lid
        _box((-depth / 2 + tank / 2, 0, (height + 0.35) / 2), (tank, width, height + 0.35), WHITE),
    )
    return _surface(name, height, parts)


def _wall_ledge(name: str, depth: float, width: float, height: float, colour, above: float = 0.1) -> Shape:
    """A plate on the wall with a ledge at `height` that things rest on, a bar under its front."""
    parts = [
        _box((-depth / 2 + 0.01, 0, height - 0.15 + above / 2), (0.02, width, 0.3 + above), colour),
        _box((0, 0, height - 0.01), (depth, width, 0.02), colour),
        _box((depth / 2 - 0.02, 0, height - 0.12), (0.02, width - 0.04, 0.02), CHROME),
        _box((depth / 2 - 0.02, 0, height - 0.065), (0.02, 0.02, 0.09), CHROME),
    ]
    return _surface(name, height, parts)


@model("towel_holder")
def towel_holder(name: str, depth: float, width: float, height: float) -> Shape:
    """A wall rack: a ledge things rest on, a towel bar under it."""
    return _wall_ledge(name, depth, width, height, LIGHT_WOOD)


@model("toilet_paper_hanger")
def toilet_paper_hanger(name: str, depth: float, width: float, height: float) -> Shape:
    """A small chrome ledge on the wall, the roll's bar under it."""
    return _wall_ledge(name, depth, width, height, CHROME)


@model("painting_hanger")
def painting_hanger(name: str, depth: float, width: float, height: float) -> Shape:
    """A picture ledge: a painting hangs on the wall above the ledge it stands on."""
    shape = _wall_ledge(name, depth, width, height, WOOD)
    frame = _box((-depth / 2 + 0.03, 0, height + 0.3), (0.02, width * 0.8, 0.5), PICTURE)
    return replace(shape, model=FurnitureModel(name, shape.model.base_parts + (frame,)))


@model("stove_burner")
def stove_burner(name: str, depth: float, width: float, height: float) -> Shape:
    """A cooktop: a ring on a black top, centred where `free_spot_on` puts a pan."""
    ring, bar = 0.22, 0.02
    x = depth / 2 - 0.25
    parts = [
        _box((0, 0, (height - SLAB) / 2), (depth, width, height - SLAB), WHITE),
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), DARK),
    ]
    for sign in (-1, 1):
        parts.append(_box((x + sign * (ring - bar) / 2, 0, height + 0.001), (bar, ring, 0.002), STEEL))
        parts.append(_box((x, sign * (ring - bar) / 2, height + 0.001), (ring - 2 * bar, bar, 0.002), STEEL))
    return _surface(name, height, parts)


@model("coffee_machine")
def coffee_machine(name: str, depth: float, width: float, height: float) -> Shape:
    """A machine at the back of a counter-height stand; a mug stands on the tray in front of it."""
    body_d = 0.2
    body_w = min(0.3, width - 0.1)
    back = -depth / 2 + body_d / 2
    parts = (
        _box((0, 0, (height - SLAB) / 2), (depth, width, height - SLAB), LIGHT_WOOD),
        _box((0, 0, height - SLAB / 2), (depth, width, SLAB), STONE),
        _box((back, 0, height + 0.2), (body_d, body_w, 0.4), DARK),
        _box((back + body_d / 2 + 0.02, 0, height + 0.33), (0.04, 0.06, 0.05), STEEL),  # the spout
        _box((depth / 2 - 0.25, 0, height + 0.001), (0.16, body_w, 0.002), STEEL),  # the drip tray
    )
    return _surface(name, height, parts)
