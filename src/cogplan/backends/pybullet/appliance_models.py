"""Appliance shapes in their own frame (x out of the front): the microwave, the faucet, the lamps and
the push-button panels (a light switch, a stove's knobs, any other switchable appliance).

Each builder gives the furniture `Shape` the world loads, and `fixtures_for` gives the working
parts the appliance simulation adds beside it, in the same frame: the push button on the front
(its face at `switch`, pressed along -x), the faucet's nozzle, the lamp's bulb.
"""

from __future__ import annotations

from dataclasses import dataclass

from cogplan.backends.pybullet.furniture import DARK, STEEL, WALL, WHITE, WOOD, Box, Shape, model
from cogplan.backends.pybullet.urdf import BoxPart, FurnitureModel, MovingLink

CHROME = (0.82, 0.84, 0.88, 1.0)
GLASS = (0.25, 0.28, 0.30, 1.0)
BRASS = (0.72, 0.60, 0.35, 1.0)
SHADE = (0.95, 0.90, 0.78, 1.0)

# The microwave: an oven box on a stand, its door hinged on the -y edge, a control panel at +y.
# Tall inside, so that the forearm clears the top while the hand works at the cavity's floor, and low
# on its stand: the torso lift goes down for work below `low_work`, which keeps the elbow low too.
OVEN_HEIGHT = 0.75
OVEN_BACK = 0.28  # electronics behind the cavity: a shallow cavity keeps the item near the door
PANEL_WIDTH = 0.17
DOOR_THICKNESS = 0.03
HANDLE_OUT = 0.06
# The faucet: a column at the back of the basin with a spout reaching over it.
SPOUT_REACH = 0.2
FAUCET_SWITCH_HEIGHT = 1.03  # a hand's breadth above a counter-height basin's rim, well under the spout
# The lamp: a base, a pole, an open shade round the bulb, a switch on a bracket on the pole.
LAMP_SWITCH_HEIGHT = 0.95
BRACKET = 0.05
DESK_LAMP_STAND = 0.7  # a desk lamp stands on its own stand, its switch as high as a floor lamp's
# Panel appliances (a radio, a stove's knobs, a light switch): the button this far under the top.
PANEL_SWITCH_BELOW = 0.1


@dataclass(frozen=True)
class Fixtures:
    """An appliance's working parts, in its own frame."""

    switch: tuple[float, float, float]  # centre of the button's mounting face; the button sticks out along +x
    nozzle: tuple[float, float, float] | None = None  # where water leaves the spout
    bulb: tuple[float, float, float] | None = None  # centre of the bulb
    display: tuple[float, float, float] | None = None  # front of the display that lights while running


def _box(center, size, rgba) -> BoxPart:
    return BoxPart(tuple(center), tuple(size), rgba)


def _microwave_parts(depth: float, width: float, height: float):
    stand = height - OVEN_HEIGHT
    door_w = width - PANEL_WIDTH
    cavity_y = (-width / 2 + WALL, width / 2 - PANEL_WIDTH)
    mid_z = stand + OVEN_HEIGHT / 2
    parts = (
        _box((0, 0, stand / 2), (depth * 0.9, width * 0.9, stand), STEEL),  # the stand
        _box((0, 0, stand + WALL / 2), (depth, width, WALL), WHITE),  # the cavity's floor
        _box((0, 0, height - WALL / 2), (depth, width, WALL), WHITE),
        _box((-depth / 2 + OVEN_BACK / 2, 0, mid_z), (OVEN_BACK, width, OVEN_HEIGHT), WHITE),
        _box((0, -width / 2 + WALL / 2, mid_z), (depth, WALL, OVEN_HEIGHT), WHITE),
        _box((0, width / 2 - PANEL_WIDTH / 2, mid_z), (depth, PANEL_WIDTH, OVEN_HEIGHT), WHITE),  # control panel
        _box((depth / 2 - 0.001, width / 2 - PANEL_WIDTH / 2, mid_z - 0.08), (0.004, 0.1, 0.12), GLASS),  # display
    )
    display = (depth / 2 + 0.002, width / 2 - PANEL_WIDTH / 2, mid_z - 0.06)
    # The door's frame is its hinge, at the front -y corner; the hinge axis points down, so a
    # positive angle swings the free (+y) edge out to +x, as the fridge's door does.
    handle_y = door_w - 0.05
    knob_z = mid_z
    door_parts = (
        _box((DOOR_THICKNESS / 2, door_w / 2, mid_z), (DOOR_THICKNESS, door_w - 0.004, OVEN_HEIGHT - 0.01), WHITE),
        _box((DOOR_THICKNESS + 0.001, door_w / 2 - 0.03, mid_z), (0.002, door_w - 0.16, OVEN_HEIGHT - 0.12), GLASS),
        _box((DOOR_THICKNESS + HANDLE_OUT / 2, handle_y, knob_z - 0.04), (HANDLE_OUT, 0.02, 0.02), DARK),  # post
        _box((DOOR_THICKNESS + HANDLE_OUT - 0.01, handle_y, knob_z), (0.02, 0.02, 0.1), DARK),  # knob standing up
    )
    # It opens past square (the skill stops 0.25 short of the limit), so that the open door keeps
    # to its hinge's side and leaves the floor in front of the cavity free for the base.
    door = MovingLink("revolute", (depth / 2 + 0.004, -width / 2, 0.0), (0, 0, -1), (0.0, 1.85), door_parts, mass=1.0)
    interior = ((-depth / 2 + OVEN_BACK, cavity_y[0], stand + WALL), (depth / 2, cavity_y[1], height - WALL))
    handle = (DOOR_THICKNESS + HANDLE_OUT - 0.01, handle_y, knob_z + 0.02)  # 3 cm below the knob's top
    switch = (depth / 2, width / 2 - PANEL_WIDTH / 2, height - 0.09)  # above the knob, clear of it
    return parts, door, interior, handle, Fixtures(switch, display=display)


@model("microwave")
def microwave(name: str, depth: float, width: float, height: float) -> Shape:
    parts, door, (lo, hi), handle, _ = _microwave_parts(depth, width, height)
    return Shape(FurnitureModel(name, parts, door), top=height, interior=Box(lo, hi), handle=handle)


def _faucet_parts(depth: float, width: float, height: float):
    """A column standing against the basin's back wall, `height` its top, the spout at the top.

    The spout is high above the switch so that the forearm passes under it while the hand presses.
    """
    column = min(depth, width)
    arm_z = height - 0.025
    parts = (
        _box((-depth / 2 + column / 2, 0, height / 2), (column, column, height), CHROME),
        _box((-depth / 2 + SPOUT_REACH / 2, 0, arm_z), (SPOUT_REACH, 0.03, 0.03), CHROME),  # the spout
        _box((-depth / 2 + SPOUT_REACH - 0.015, 0, arm_z - 0.03), (0.03, 0.03, 0.03), CHROME),  # its nozzle
    )
    nozzle = (-depth / 2 + SPOUT_REACH - 0.015, 0.0, arm_z - 0.046)
    switch = (-depth / 2 + column, 0.0, FAUCET_SWITCH_HEIGHT)
    return parts, Fixtures(switch, nozzle=nozzle)


@model("faucet")
def faucet(name: str, depth: float, width: float, height: float) -> Shape:
    parts, _ = _faucet_parts(depth, width, height)
    return Shape(FurnitureModel(name, parts), top=height)


def _lamp_parts(depth: float, width: float, height: float, stand: float = 0.0):
    """A floor lamp, or with `stand` a desk lamp on a stand that high, its switch at the same height
    on a bracket out to the stand's front, so that the forearm stays clear of the lower shade."""
    foot = min(depth, width) if stand == 0.0 else min(depth, width, 0.3)
    pole = 0.03
    bracket = BRACKET if stand == 0.0 else depth / 2 - pole / 2
    shade_h = 0.22
    shade_z = height - shade_h / 2
    panel = 0.006
    parts = [
        _box((0, 0, stand + 0.02), (foot * 0.85, foot * 0.85, 0.04), DARK),
        _box((0, 0, stand + (height - 0.12 - stand) / 2), (pole, pole, height - 0.12 - stand), BRASS),
        # The bracket holding the switch, in front of the pole.
        _box((pole / 2 + bracket / 2, 0, LAMP_SWITCH_HEIGHT), (bracket, 0.06, 0.07), BRASS),
    ]
    if stand > 0.0:
        parts.append(_box((0, 0, stand / 2), (depth, width, stand), WOOD))
    # An open shade: four panels round the bulb, so that it is seen from above and from the side.
    for sign in (-1, 1):
        parts.append(_box((sign * (foot / 2 - panel / 2), 0, shade_z), (panel, foot, shade_h), SHADE))
        parts.append(_box((0, sign * (foot / 2 - panel / 2), shade_z), (foot - 2 * panel, panel, shade_h), SHADE))
    switch = (pole / 2 + bracket, 0.0, LAMP_SWITCH_HEIGHT)
    bulb = (0.0, 0.0, height - 0.14)
    return tuple(parts), Fixtures(switch, bulb=bulb)


@model("lamp")
def lamp(name: str, depth: float, width: float, height: float) -> Shape:
    parts, _ = _lamp_parts(depth, width, height)
    return Shape(FurnitureModel(name, parts), top=height)


@model("desk_lamp")
def desk_lamp(name: str, depth: float, width: float, height: float) -> Shape:
    parts, _ = _lamp_parts(depth, width, height, DESK_LAMP_STAND)
    return Shape(FurnitureModel(name, parts), top=height)


def _panel_parts(depth: float, width: float, height: float, body=WHITE, bottom: float = 0.0):
    """A box from `bottom` up with the push button on its front, `PANEL_SWITCH_BELOW` under its top,
    and a display above the button that lights while the appliance is on."""
    switch_z = height - PANEL_SWITCH_BELOW
    display_z = height - 0.035
    parts = (
        _box((0, 0, (bottom + height) / 2), (depth, width, height - bottom), body),
        _box((depth / 2 - 0.001, 0, display_z), (0.004, 0.1, 0.07), GLASS),
    )
    return parts, Fixtures((depth / 2, 0.0, switch_z), display=(depth / 2 + 0.002, 0.0, display_z))


def _light_switch_parts(depth: float, width: float, height: float):
    """A plate on the wall, `height` its top, the button on it."""
    return _panel_parts(depth, width, height, WHITE, bottom=height - 0.25)


def _stove_knob_parts(depth: float, width: float, height: float):
    """A stove's narrow control panel."""
    return _panel_parts(depth, width, height, DARK)


def _panel_model(parts_of):
    def build(name: str, depth: float, width: float, height: float) -> Shape:
        parts, _ = parts_of(depth, width, height)
        return Shape(FurnitureModel(name, parts), top=height)

    build.__doc__ = "An appliance whose working part is a push button on its front."
    return build


model("appliance")(_panel_model(_panel_parts))
model("light_switch")(_panel_model(_light_switch_parts))
model("stove_knob")(_panel_model(_stove_knob_parts))

# Model name -> its working parts, for the models that have a switch.
_FIXTURES = {
    "microwave": lambda d, w, h: _microwave_parts(d, w, h)[-1],
    "faucet": lambda d, w, h: _faucet_parts(d, w, h)[-1],
    "lamp": lambda d, w, h: _lamp_parts(d, w, h)[-1],
    "desk_lamp": lambda d, w, h: _lamp_parts(d, w, h, DESK_LAMP_STAND)[-1],
    "appliance": lambda d, w, h: _panel_parts(d, w, h)[-1],
    "light_switch": lambda d, w, h: _light_switch_parts(d, w, h)[-1],
    "stove_knob": lambda d, w, h: _stove_knob_parts(d, w, h)[-1],
}


def fixtures_for(model_name: str, depth: float, width: float, height: float) -> Fixtures | None:
    """The working parts of a furniture model, or None for models that are not appliances."""
    parts_of = _FIXTURES.get(model_name)
    return parts_of(depth, width, height) if parts_of is not None else None
