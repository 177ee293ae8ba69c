"""What skills, motion and perception share of a running simulation: `SimContext`.

The backend builds one and hands it down instead of itself, so that skills and motion depend on
this leaf and never on the backend: the client, the world's bodies, the robot, the parameters,
`advance(steps)`, the floor grid, the grasp constraints in force, the place last worked at and
the incidents (faults, a skill's own recoveries) the executor has not yet taken.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import pybullet as p

from cogplan.backends.pybullet.navigation import Grid, build_grid
from cogplan.backends.pybullet.params import SimParams, SkillParams
from cogplan.backends.pybullet.robot import Robot
from cogplan.backends.pybullet.world import World


@dataclass
class Grasp:
    """The constraints standing in for the grip: one on a held item, one on a handle."""

    item: tuple[int, str] | None = None  # constraint id, name of the item it holds
    handle: int | None = None


@dataclass(frozen=True)
class PlaceNote:
    """Where the robot last drove to or worked: a place's name and the base's position then."""

    name: str
    xy: tuple[float, float]


@dataclass
class SharedSim:
    """What every robot's context shares of one simulation: its clock, hooks, incidents, extension state
    and the robots themselves, so that each physics step moves every base."""

    steps: int = 0
    wall: float = 0.0
    # Called after every physics step (the recorder), and after every `advance` with its step count.
    on_step: list[Callable[["SimContext"], None]] = field(default_factory=list)
    tickers: list[Callable[["SimContext", int], None]] = field(default_factory=list)
    extras: dict[str, Any] = field(default_factory=dict)  # state that extension modules keep
    # What went wrong or was put right during a skill ({"kind": "fault"|"recovery", "message": ...}),
    # for the executor to report; `layout_version` grows when an obstacle appears on the floor (or a
    # robot moves on to another patch of it).
    incidents: list[dict[str, Any]] = field(default_factory=list)
    layout_version: int = 0
    found: set[str] = field(default_factory=set)  # items the camera has seen
    # The tree's tick (`begin_tick`), and the last tick the world was stepped in: several skills running
    # side by side step it once a tick between them. None: no tree ticks, every skill's tick steps.
    frame: int | None = None
    stepped_frame: int | None = None
    robots: list[Robot] = field(default_factory=list)
    contexts: list["SimContext"] = field(default_factory=list)  # each robot's
    robot_cells: dict[int, tuple[int, int]] = field(default_factory=dict)  # robot body -> the patch it is on


def _shared(name: str) -> property:
    """A SimContext attribute kept in its SharedSim."""
    return property(lambda self: getattr(self.shared, name), lambda self, value: setattr(self.shared, name, value))


ROBOT_PATCH_M = 0.25  # a robot moving on to another patch of floor this big is a change of layout for the others


@dataclass
class SimContext:
    """One robot's view of the simulation: its own robot, grip and place, and the shared rest (`shared`)."""

    client: int
    scene: Any
    domain: Any
    world: World
    robot: Robot
    sim: SimParams
    skill: SkillParams
    grasp: Grasp = field(default_factory=Grasp)
    place: PlaceNote | None = None
    last_path: list[tuple[float, float]] = field(default_factory=list)
    realtime: bool = False
    # Where an item lay on the floor, and the stance from which picking it up failed, by item.
    tried_stances: dict[str, list] = field(default_factory=dict)
    shared: SharedSim = field(default_factory=SharedSim)
    name: str | None = None  # the robot's name when there are several
    busy: int = 0  # skills of this robot under way (the backend counts them): an idle robot may be asked to make room

    steps = _shared("steps")
    wall = _shared("wall")
    on_step = _shared("on_step")
    tickers = _shared("tickers")
    extras = _shared("extras")
    incidents = _shared("incidents")
    layout_version = _shared("layout_version")
    found = _shared("found")
    frame = _shared("frame")
    stepped_frame = _shared("stepped_frame")

    def __post_init__(self) -> None:
        if self.robot not in self.shared.robots:
            self.shared.robots.append(self.robot)
            self.shared.contexts.append(self)

    def for_robot(self, robot: Robot, name: str) -> "SimContext":
        """The context of another robot in this simulation: its own grip, place and path, the rest shared."""
        return SimContext(self.client, self.scene, self.domain, self.world, robot, self.sim, self.skill,
                          realtime=self.realtime, shared=self.shared, name=name)

    def other_robots(self) -> list[Robot]:
        return [robot for robot in self.shared.robots if robot is not self.robot]

    def others(self) -> list["SimContext"]:
        """The other robots' contexts."""
        return [ctx for ctx in self.shared.contexts if ctx is not self]

    def note_incident(self, kind: str, message: str, **data: Any) -> None:
        self.incidents.append({"kind": kind, "message": message, "t": round(self.sim_time_s, 3), **data,
                               **({"robot": self.name} if self.name else {})})

    @property
    def sim_time_s(self) -> float:
        return self.steps * self.sim.time_step

    def begin_tick(self) -> None:
        """A new tick of the tree begins: the next skill to tick steps the world."""
        self.frame = 0 if self.frame is None else self.frame + 1

    def tick_once(self) -> None:
        """One tick's physics steps, unless another skill has stepped them in this tick of the tree already."""
        if self.frame is not None and self.stepped_frame == self.frame:
            return
        self.stepped_frame = self.frame
        self.advance(self.sim.steps_per_tick)

    def advance(self, steps: int) -> None:
        """Run `steps` physics steps, moving the base's constraint towards its goal on each."""
        started = time.perf_counter()
        dt = self.sim.time_step
        robots = self.shared.robots
        for _ in range(steps):
            for robot in robots:
                robot.advance_base(dt)
            p.stepSimulation(physicsClientId=self.client)
            self.steps += 1
            for hook in self.on_step:
                hook(self)
        for ticker in self.tickers:
            ticker(self, steps)
        if len(robots) > 1:
            self._note_robots_moved()
        self.wall += time.perf_counter() - started
        if self.realtime:
            time.sleep(max(0.0, steps * dt - (time.perf_counter() - started)))

    def _note_robots_moved(self) -> None:
        """A robot on another patch of floor changes the layout the others drive through (`follow_path` checks)."""
        for robot in self.shared.robots:
            pose = robot.base_pose()
            cell = (round(pose.x / ROBOT_PATCH_M), round(pose.y / ROBOT_PATCH_M))
            if self.shared.robot_cells.get(robot.body) != cell:
                self.shared.robot_cells[robot.body] = cell
                self.layout_version += 1

    def wake(self, body: int) -> None:
        """Wake a sleeping body (see `SimParams.sleep_threshold`).

        PyBullet moves a sleeping body it is told to move (`resetBasePositionAndOrientation`) but leaves
        it asleep, hanging where it was put: whatever puts a body somewhere by hand wakes it.
        """
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.client)

    def grid(self, robots: bool = True) -> Grid:
        """The floor's occupancy as the static bodies stand now (doors and drawers included), and the other
        robots where they stand (unless not `robots`)."""
        c = self.client
        obstacles = []
        for body in self.world.walls:
            lo, hi = p.getAABB(body, physicsClientId=c)
            obstacles.append((lo[0], lo[1], hi[0], hi[1]))
        for furn in self.world.furniture.values():
            for link in [-1] + list(range(p.getNumJoints(furn.body, physicsClientId=c))):
                lo, hi = p.getAABB(furn.body, link, physicsClientId=c)
                obstacles.append((lo[0], lo[1], hi[0], hi[1]))
        obstacles.extend(self.world.keep_out)
        for other in self.other_robots() if robots else ():  # the other robots stand in the way where they are now
            pose, r = other.base_pose(), other.params.radius
            obstacles.append((pose.x - r, pose.y - r, pose.x + r, pose.y + r))
        xmin = min(r[0] for r in self.world.rooms.values())
        ymin = min(r[1] for r in self.world.rooms.values())
        xmax = max(r[2] for r in self.world.rooms.values())
        ymax = max(r[3] for r in self.world.rooms.values())
        return build_grid((xmin, ymin, xmax, ymax), obstacles, self.robot.params.radius)

    def note_place(self, name: str) -> None:
        """Remember that the base now stands at `name` (what `robot-at` is perceived from)."""
        pose = self.robot.base_pose()
        self.place = PlaceNote(name, (pose.x, pose.y))

    def distance_to(self, xy: tuple[float, float]) -> float:
        pose = self.robot.base_pose()
        return math.hypot(pose.x - xy[0], pose.y - xy[1])

    def stop(self) -> None:
        """Halt the base, the lift and the arm where they are now (a cancelled skill)."""
        self.robot.halt()
