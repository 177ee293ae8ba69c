"""What the appliances do as simulated time passes: switches, heat, cold, running water, and cut items.

Every switchable appliance gets a spring-loaded push button on its front (a prismatic joint the
hand pushes in); a press past `press_at` toggles the appliance, and the button must come back
out past `release_at` before it counts again. Each item has a temperature and an amount of dirt,
advanced by `update(dt)` after the physics steps:

- temperature relaxes towards its surroundings (Newton's law of cooling): the oven's heat inside
  the closed, running microwave, the fridge's air inside the closed fridge (no faster than the
  fridge's bounded cooling power), the room otherwise;
- dirt washes off at `rinse_rate` per second while the item lies in a sink with its centre in
  the running faucet's stream footprint.

The lamp's bulb changes colour and the faucet's water stream is a body that exists only while it
runs. Perception reads all of this from here, never from what the plan expected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pybullet as p

from cogplan.backends.pybullet import furniture_models  # noqa: F401  (registers the models of other rooms)
from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.appliance_models import Fixtures, fixtures_for
from cogplan.backends.pybullet.furniture import model_of
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.registry import perception_test, setup_hook
from cogplan.backends.pybullet.world import FurnitureBody, World, interior_box_world, local_to_world
from cogplan.backends.pybullet.items import ItemBody
from cogplan.world import Scene

BULB_OFF = (0.80, 0.80, 0.76, 1.0)
BULB_ON = (1.0, 0.93, 0.35, 1.0)
DISPLAY_OFF = (0.08, 0.10, 0.10, 1.0)
DISPLAY_ON = (0.25, 0.95, 0.40, 1.0)
WATER = (0.55, 0.75, 0.98, 0.75)
BUTTON = (0.85, 0.15, 0.12, 1.0)
BEZEL = (0.15, 0.15, 0.16, 1.0)
DIRT_TINT = (0.40, 0.28, 0.12)  # what a dirty item's colour is mixed with


@dataclass(frozen=True)
class ApplianceParams:
    room_c: float = 20.0
    oven_c: float = 100.0  # what the running microwave heats an item towards
    fridge_c: float = 3.0
    heat_rate: float = 0.06  # 1/s: towards the oven's heat in the running microwave (20 -> 85 C in about 28 s)
    cool_rate: float = 0.6  # 1/s: towards the fridge's air in the closed fridge...
    fridge_power: float = 0.5  # ...but at most this many C/s, its bounded cooling power: 20 -> 6 C in about 28 s,
    # and a heated item put away in the fridge stays hot for 1.5 minutes after its door is shut
    drift_rate: float = 0.003  # 1/s: a hot item stays hot for a few minutes in the room
    hot_at: float = 40.0  # (hot X) above this
    cold_at: float = 10.0  # (cold X) below this
    heat_to: float = 85.0  # what the microwave's timer heats to, then stops by itself
    oven_timer_s: float = 60.0  # the longest the microwave runs shut at one press, whatever it holds
    cool_to: float = 6.0  # what the cool skill waits for
    rinse_rate: float = 0.8  # dirt per second under the stream (an item starts with 1)
    stream_radius: float = 0.012  # of the water column, seen
    stream_reach: float = 0.05  # an item's centre this near the stream's axis is under it
    closed_below: float = 0.05  # a door joint below this is shut
    button_size: float = 0.04
    button_out: float = 0.025  # how far the cap sticks out of its face
    button_travel: float = 0.015
    button_force: float = 3.0  # the spring pushing the cap back out, in newtons
    press_at: float = 0.008  # pushed in this far: a press
    release_at: float = 0.003  # back out to this: ready for the next press


@dataclass
class ApplianceBody:
    """A switchable piece of furniture and the parts the simulation added to it."""

    name: str
    furniture: FurnitureBody
    fixtures: Fixtures
    button: int
    on: bool = False
    armed: bool = True
    running_s: float = 0.0  # since it was last switched on
    bulb: int | None = None
    indicator: int | None = None
    stream: int | None = None  # the water stream's body while the faucet runs
    runs_into: str | None = None  # the container a faucet runs into

    def world_point(self, local) -> tuple[float, float, float]:
        return self.furniture.to_world(local)

    @property
    def press_direction(self) -> tuple[float, float]:
        """The horizontal way the hand pushes the button: into the appliance's front."""
        nx, ny = self.furniture.normal
        return (-nx, -ny)


@dataclass
class ItemCondition:
    temperature: float
    dirt: float  # 0 is clean
    colour: tuple[float, float, float, float] | None = None  # as built, to show dirt on
    pieces: list[int] = field(default_factory=list)  # bodies the item was cut into, if it was


def _button_body(client: int, app_furn: FurnitureBody, face, params: ApplianceParams) -> int:
    """A fixed bezel with a cap on a prismatic joint along the face's outward normal."""
    half = params.button_size / 2
    out = params.button_out
    cap_half = [out / 2, half, half]
    cap_c = p.createCollisionShape(p.GEOM_BOX, halfExtents=cap_half, collisionFramePosition=[out / 2, 0, 0],
                                   physicsClientId=client)
    cap_v = p.createVisualShape(p.GEOM_BOX, halfExtents=cap_half, visualFramePosition=[out / 2, 0, 0],
                                rgbaColor=BUTTON, physicsClientId=client)
    bezel_v = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.002, half + 0.008, half + 0.008],
                                  visualFramePosition=[0.002, 0, 0], rgbaColor=BEZEL, physicsClientId=client)
    position = app_furn.to_world(face)
    body = p.createMultiBody(
        0, -1, bezel_v, list(position), p.getQuaternionFromEuler([0, 0, app_furn.yaw]),
        linkMasses=[0.03], linkCollisionShapeIndices=[cap_c], linkVisualShapeIndices=[cap_v],
        linkPositions=[[0, 0, 0]], linkOrientations=[[0, 0, 0, 1]],
        linkInertialFramePositions=[[out / 2, 0, 0]], linkInertialFrameOrientations=[[0, 0, 0, 1]],
        linkParentIndices=[0], linkJointTypes=[p.JOINT_PRISMATIC], linkJointAxis=[[1, 0, 0]],
        physicsClientId=client,
    )
    p.changeDynamics(body, 0, jointLowerLimit=-params.button_travel, jointUpperLimit=0.0, physicsClientId=client)
    p.setJointMotorControl2(body, 0, p.POSITION_CONTROL, targetPosition=0.0, force=params.button_force,
                            physicsClientId=client)
    # The cap slides into the appliance's front: only the hand should stop it.
    for link in range(-1, p.getNumJoints(app_furn.body, physicsClientId=client)):
        p.setCollisionFilterPair(body, app_furn.body, 0, link, 0, physicsClientId=client)
    return body


def _visual_body(client: int, shape: int, position, yaw: float = 0.0) -> int:
    orientation = p.getQuaternionFromEuler([0, 0, yaw])
    return p.createMultiBody(0, -1, shape, list(position), orientation, physicsClientId=client)


class Appliances:
    """The switch states of the appliances and the condition of every item, advanced with time."""

    def __init__(self, client: int, world: World, scene: Scene, params: ApplianceParams = ApplianceParams()):
        self.client = client
        self.world = world
        self.params = params
        self.appliances: dict[str, ApplianceBody] = {}
        self.items: dict[str, ItemCondition] = {}
        self.heaters = [n for n, f in world.furniture.items() if scene.objects[n].properties.get("heats")]
        self.coolers = [n for n, f in world.furniture.items() if scene.objects[n].properties.get("cools")]
        initial = scene.initial_state
        for name, furn in world.furniture.items():
            props = scene.objects[name].properties
            fixtures = fixtures_for(model_of(scene.objects[name], furn.height), furn.depth, furn.width, furn.height)
            if not props.get("switchable") or fixtures is None:
                continue
            app = ApplianceBody(name, furn, fixtures, _button_body(client, furn, fixtures.switch, params))
            app.runs_into = props.get("faucet_of")
            if fixtures.bulb is not None:
                shape = p.createVisualShape(p.GEOM_SPHERE, radius=0.045, rgbaColor=BULB_OFF, physicsClientId=client)
                app.bulb = _visual_body(client, shape, furn.to_world(fixtures.bulb))
            if fixtures.display is not None:
                shape = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.002, 0.04, 0.03], rgbaColor=DISPLAY_OFF,
                                            physicsClientId=client)
                app.indicator = _visual_body(client, shape, furn.to_world(fixtures.display), furn.yaw)
            self.appliances[name] = app
            self._show(app, any(a.predicate == "switched-on" and a.args == (name,) for a in initial))
        for name, item in world.items.items():
            clean = any(a.predicate == "clean" and a.args == (name,) for a in initial)
            colour = tuple(p.getVisualShapeData(item.body, physicsClientId=client)[0][7])
            self.items[name] = ItemCondition(params.room_c, 0.0 if clean else 1.0, colour)
            self._show_dirt(item, self.items[name])

    # --- readings ----------------------------------------------------------------------------

    def is_on(self, name: str) -> bool:
        app = self.appliances.get(name)
        return app is not None and app.on

    def temperature(self, item: str) -> float:
        return self.items[item].temperature

    def is_hot(self, item: str) -> bool:
        return item in self.items and self.items[item].temperature > self.params.hot_at

    def is_cold(self, item: str) -> bool:
        return item in self.items and self.items[item].temperature < self.params.cold_at

    def is_clean(self, item: str) -> bool:
        return item in self.items and self.items[item].dirt <= 0.0

    def is_sliced(self, item: str) -> bool:
        """The item's body was replaced by pieces, and they are all still in the simulation."""
        condition = self.items.get(item)
        if condition is None or len(condition.pieces) < 2:
            return False
        return all(p.getBodyInfo(b, physicsClientId=self.client) for b in condition.pieces)

    def button_travel(self, name: str) -> float:
        """How far the appliance's button is pushed in, in metres."""
        app = self.appliances[name]
        return -p.getJointState(app.button, 0, physicsClientId=self.client)[0]

    def button_face(self, name: str) -> tuple[float, float, float]:
        """The centre of the button cap's front face at rest, in the world."""
        app = self.appliances[name]
        x, y, z = app.fixtures.switch
        return app.world_point((x + self.params.button_out, y, z))

    def stream_footprint(self, name: str) -> tuple[float, float, float] | None:
        """(x, y, reach) of where a faucet's water falls, whether or not it runs."""
        app = self.appliances.get(name)
        if app is None or app.fixtures.nozzle is None:
            return None
        x, y, _ = app.world_point(app.fixtures.nozzle)
        return (x, y, self.params.stream_reach)

    def is_closed(self, furn: FurnitureBody) -> bool:
        """The door is shut: at its stop, not open and not forced in past it."""
        if furn.shape.model.moving is None:
            return False
        return abs(perception.joint_position(self.world, furn)) < self.params.closed_below

    # --- changes -----------------------------------------------------------------------------

    def replace_by_pieces(self, item: str, pieces: list[ItemBody]) -> None:
        """The item's body is gone; its name now stands for the first piece, the rest are kept along."""
        old = self.world.items[item]
        p.removeBody(old.body, physicsClientId=self.client)
        self.world.items[item] = pieces[0]
        self.items[item].pieces = [piece.body for piece in pieces]

    def update(self, dt: float) -> None:
        """Advance switches and conditions by `dt` simulated seconds (the physics has just stepped)."""
        if dt <= 0.0:
            return
        for app in self.appliances.values():
            pushed = self.button_travel(app.name)
            if app.armed and pushed >= self.params.press_at:
                app.armed = False
                self._show(app, not app.on)
            elif pushed <= self.params.release_at:
                app.armed = True
        ovens = [self.world.furniture[n] for n in self.heaters
                 if self.is_on(n) and self.is_closed(self.world.furniture[n])]
        for app in self.appliances.values():  # the timer runs while the appliance works: a microwave only shut
            works = app.on and (app.name not in self.heaters or app.furniture in ovens)
            app.running_s = app.running_s + dt if works else (app.running_s if app.on else 0.0)
        self._time_out(ovens)
        fridges = [self.world.furniture[n] for n in self.coolers if self.is_closed(self.world.furniture[n])]
        streams = [(app, self.stream_footprint(app.name)) for app in self.appliances.values()
                   if app.on and app.fixtures.nozzle is not None and app.runs_into in self.world.furniture]
        params = self.params
        for name, item in self.world.items.items():
            condition = self.items[name]
            if any(perception.lies_in(self.world, item, oven) for oven in ovens):
                target, rate = params.oven_c, params.heat_rate
            elif any(perception.lies_in(self.world, item, fridge) for fridge in fridges):
                target, rate = params.fridge_c, params.cool_rate
                change = (target - condition.temperature) * (1.0 - math.exp(-rate * dt))
                condition.temperature += max(change, -params.fridge_power * dt)
                target = None
            else:
                target, rate = params.room_c, params.drift_rate
            if target is not None:
                condition.temperature += (target - condition.temperature) * (1.0 - math.exp(-rate * dt))
            if condition.dirt > 0.0 and any(self._under(item, app, spot) for app, spot in streams):
                condition.dirt = max(0.0, condition.dirt - params.rinse_rate * dt)
                if condition.dirt == 0.0:
                    self._show_dirt(item, condition)

    def _time_out(self, ovens: list[FurnitureBody]) -> None:
        """The microwave's timer: it switches itself off once what it holds is heated through, or after
        `oven_timer_s`, so that heating needs no one standing by to stop it."""
        for oven in ovens:
            inside = [name for name, item in self.world.items.items() if perception.lies_in(self.world, item, oven)]
            app = self.appliances[oven.name]
            done = inside and all(self.items[name].temperature >= self.params.heat_to for name in inside)
            if done or app.running_s >= self.params.oven_timer_s:
                self._show(app, False)

    def _under(self, item: ItemBody, faucet: ApplianceBody, spot) -> bool:
        sink = self.world.furniture[faucet.runs_into]
        if not perception.lies_in(self.world, item, sink):
            return False
        x, y, _ = p.getBasePositionAndOrientation(item.body, physicsClientId=self.client)[0]
        return math.hypot(x - spot[0], y - spot[1]) <= spot[2]

    def _show(self, app: ApplianceBody, on: bool) -> None:
        """Set the appliance's state and make it visible: the bulb, the display, the water."""
        app.on = on
        c = self.client
        if app.bulb is not None:
            p.changeVisualShape(app.bulb, -1, rgbaColor=BULB_ON if on else BULB_OFF, physicsClientId=c)
        if app.indicator is not None:
            p.changeVisualShape(app.indicator, -1, rgbaColor=DISPLAY_ON if on else DISPLAY_OFF, physicsClientId=c)
        if app.fixtures.nozzle is not None:
            if on and app.stream is None:
                app.stream = self._stream_body(app)
            elif not on and app.stream is not None:
                p.removeBody(app.stream, physicsClientId=c)
                app.stream = None

    def _stream_body(self, app: ApplianceBody) -> int:
        """A column of water from the nozzle down to the floor of the basin it runs into."""
        c = self.client
        top = app.world_point(app.fixtures.nozzle)
        bottom = top[2] - 0.3
        if app.runs_into in self.world.furniture:
            pos, orn, box = interior_box_world(c, self.world.furniture[app.runs_into])
            bottom = local_to_world(pos, orn, box.lo)[2]
        length = max(0.02, top[2] - bottom)
        shape = p.createVisualShape(p.GEOM_CYLINDER, radius=self.params.stream_radius, length=length,
                                    rgbaColor=WATER, physicsClientId=c)
        return _visual_body(c, shape, (top[0], top[1], bottom + length / 2))

    def _show_dirt(self, item: ItemBody, condition: ItemCondition) -> None:
        if condition.colour is None:
            return
        r, g, b, a = condition.colour
        k = 0.55 if condition.dirt > 0.0 else 0.0
        rgba = (r * (1 - k) + DIRT_TINT[0] * k, g * (1 - k) + DIRT_TINT[1] * k, b * (1 - k) + DIRT_TINT[2] * k, a)
        p.changeVisualShape(item.body, -1, rgbaColor=rgba, physicsClientId=self.client)


# --- in the backend: built with the world, advanced after every `advance`, read by perception ----

KEY = "appliances"


def appliances_of(ctx: SimContext) -> Appliances:
    return ctx.extras[KEY]


@setup_hook
def _build_appliances(ctx: SimContext) -> None:
    state = Appliances(ctx.client, ctx.world, ctx.scene)
    ctx.extras[KEY] = state
    ctx.tickers.append(lambda ctx, steps: state.update(steps * ctx.sim.time_step))


@perception_test("switch-state")
def _switch_state(ctx: SimContext, predicate: str):
    return [(name,) for name, app in appliances_of(ctx).appliances.items() if app.on]


def _items_where(ctx: SimContext, holds) -> list[tuple[str]]:
    state = appliances_of(ctx)
    return [(name,) for name in ctx.world.items if holds(state, name)]


@perception_test("warm-body")
def _warm_body(ctx: SimContext, predicate: str):
    return _items_where(ctx, Appliances.is_hot)


@perception_test("cold-body")
def _cold_body(ctx: SimContext, predicate: str):
    return _items_where(ctx, Appliances.is_cold)


@perception_test("no-dirt")
def _rinsed(ctx: SimContext, predicate: str):
    return _items_where(ctx, Appliances.is_clean)


@perception_test("in-pieces")
def _in_pieces(ctx: SimContext, predicate: str):
    return _items_where(ctx, Appliances.is_sliced)
