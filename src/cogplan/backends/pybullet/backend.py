"""The PyBullet backend: a simulated mobile manipulator in the scene, run one skill slice per tick."""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.motion import attach
from cogplan.backends.pybullet.navigation import Grid, build_grid
from cogplan.backends.pybullet.params import Pose2D, RecordParams, RobotParams, SimParams, SkillParams
from cogplan.backends.pybullet.quiet import stdout_to_stderr
from cogplan.backends.pybullet.recording import Recorder
from cogplan.backends.pybullet.robot import Robot
from cogplan.backends.pybullet.skills import GeneratorSkill, program_for, recover
from cogplan.backends.pybullet.world import ItemBody, World, build_world
from cogplan.errors import BackendUnavailable
from cogplan.world import GroundAction, Scene, WorldState


def connect(gui: bool) -> int:
    """A new physics client: a window with `gui`, headless otherwise."""
    if gui and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
        # PyBullet's window code exits the whole process when it finds no X server.
        raise BackendUnavailable("PyBullet cannot open a window: DISPLAY is not set. Run without --gui.")
    with stdout_to_stderr():
        try:
            client = p.connect(p.GUI if gui else p.DIRECT)
        except p.error as exc:
            client, reason = -1, str(exc)
        else:
            reason = "no client was created"
    if client < 0:
        hint = " Is there a display? Run without --gui to simulate headless." if gui else ""
        raise BackendUnavailable(f"PyBullet cannot start a physics client ({reason}).{hint}")
    return client


def show_overview(client: int, view: RecordParams) -> None:
    """Point the GUI's camera where the recordings look from, without the side panels."""
    p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=client)
    eye, target = view.eye, view.target
    dx, dy, dz = (e - t for e, t in zip(eye, target))
    distance = math.sqrt(dx * dx + dy * dy + dz * dz)
    yaw = math.degrees(math.atan2(dy, dx)) + 90.0
    pitch = -math.degrees(math.asin(dz / distance))
    p.resetDebugVisualizerCamera(distance, yaw, pitch, target, physicsClientId=client)


def configure(client: int, sim: SimParams) -> None:
    p.setGravity(0, 0, -9.81, physicsClientId=client)
    p.setTimeStep(sim.time_step, physicsClientId=client)
    p.setPhysicsEngineParameter(
        numSolverIterations=sim.solver_iterations, deterministicOverlappingPairs=1, physicsClientId=client
    )


class PyBulletBackend:
    """Runs ground actions as physical skills and reports the state the physics shows."""

    name = "pybullet"

    def __init__(
        self,
        scene: Scene,
        gui: bool = False,
        seed: int = 0,
        record: str | Path | None = None,
        sim: SimParams = SimParams(),
        robot: RobotParams = RobotParams(),
        skill: SkillParams = SkillParams(),
        record_params: RecordParams = RecordParams(),
        realtime: bool | None = None,
    ):
        self.scene = scene
        self.seed = seed
        self.sim = sim
        self.skill = skill
        self.client = connect(gui)
        configure(self.client, sim)
        self.realtime = gui if realtime is None else realtime  # pace the simulation to the clock, to watch it
        if gui:
            show_overview(self.client, record_params)
        self.found: set[str] = set()
        self.last_path: list[tuple[float, float]] = []
        self.last_view_pixels = 0
        self.recording_path: Path | None = None
        self._steps = 0
        self._wall = 0.0
        self._grasp: tuple[int, str] | None = None  # constraint id, item held by it
        self._handle: int | None = None
        try:
            with stdout_to_stderr():
                self.world: World = build_world(self.client, scene, seed)
                self.robot = Robot(self.client, robot, self._start_pose())
        except Exception:
            p.disconnect(physicsClientId=self.client)
            raise
        self._recorder = Recorder(self.client, record, record_params, follow=self._robot_xy) if record else None
        self.advance(sim.settle_steps)

    def _robot_xy(self) -> tuple[float, float]:
        pose = self.robot.base_pose()
        return pose.x, pose.y

    def _start_pose(self) -> Pose2D:
        rooms = [a.args[0] for a in self.scene.initial_state if a.predicate == "robot-at"]
        x, y = self.world.waypoints.get(rooms[0] if rooms else "", (1.0, 1.0))
        return Pose2D(x, y, 0.0)

    # --- time -----------------------------------------------------------------------------------

    @property
    def sim_time_s(self) -> float:
        return self._steps * self.sim.time_step

    @property
    def wall_time_s(self) -> float:
        return self._wall

    def advance(self, steps: int) -> None:
        """Run `steps` physics steps, moving the base's constraint towards its goal on each."""
        started = time.perf_counter()
        dt = self.sim.time_step
        for _ in range(steps):
            self.robot.advance_base(dt)
            p.stepSimulation(physicsClientId=self.client)
            self._steps += 1
            if self._recorder is not None:
                self._recorder.maybe_capture(self.sim_time_s)
        self._wall += time.perf_counter() - started
        if self.realtime:
            time.sleep(max(0.0, steps * dt - (time.perf_counter() - started)))

    # --- what skills use --------------------------------------------------------------------

    def grid(self) -> Grid:
        """The floor's occupancy as the static bodies stand now (doors and drawers included)."""
        c = self.client
        obstacles = []
        for body in self.world.walls:
            lo, hi = p.getAABB(body, physicsClientId=c)
            obstacles.append((lo[0], lo[1], hi[0], hi[1]))
        for furn in self.world.furniture.values():
            links = [-1] + list(range(p.getNumJoints(furn.body, physicsClientId=c)))
            for link in links:
                lo, hi = p.getAABB(furn.body, link, physicsClientId=c)
                obstacles.append((lo[0], lo[1], hi[0], hi[1]))
        xmin = min(r[0] for r in self.world.rooms.values())
        ymin = min(r[1] for r in self.world.rooms.values())
        xmax = max(r[2] for r in self.world.rooms.values())
        ymax = max(r[3] for r in self.world.rooms.values())
        return build_grid((xmin, ymin, xmax, ymax), obstacles, self.robot.params.radius)

    def hold(self, item: ItemBody) -> None:
        self.release()
        self._grasp = (attach(self, item.body), item.name)

    def release(self) -> None:
        if self._grasp is not None:
            p.removeConstraint(self._grasp[0], physicsClientId=self.client)
            self._grasp = None

    def hold_handle(self, furn) -> None:
        self.release_handle()
        self._handle = attach(self, furn.body, 0, p.JOINT_POINT2POINT)

    def release_handle(self) -> None:
        if self._handle is not None:
            p.removeConstraint(self._handle, physicsClientId=self.client)
            self._handle = None

    # --- the Backend protocol --------------------------------------------------------------

    def start(self, action: GroundAction) -> GeneratorSkill:
        return GeneratorSkill(str(action), program_for(self, action))

    def recover(self, action: GroundAction) -> GeneratorSkill:
        return GeneratorSkill(f"recovering from {action}", recover(self))

    def perceive_state(self) -> WorldState:
        return perception.perceive(self.world, self.robot, self.skill, self.found, self.scene.initial_state)

    def set_object_position(self, name: str, xyz) -> None:
        """Put an item somewhere by hand (at rest, upright), as a person might before a run."""
        if name not in self.world.items:
            raise KeyError(f"no item {name!r} in the simulation")
        body = self.world.items[name].body
        p.resetBasePositionAndOrientation(body, list(xyz), (0, 0, 0, 1), physicsClientId=self.client)
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        self.advance(self.sim.steps_per_tick)

    def object_pose(self, name: str):
        body = self.world.items[name].body
        return p.getBasePositionAndOrientation(body, physicsClientId=self.client)

    def close(self) -> None:
        if self.client is None:
            return
        if self._recorder is not None:
            self.recording_path = self._recorder.save()
        with stdout_to_stderr():
            p.disconnect(physicsClientId=self.client)
        self.world.remove_files()
        self.client = None

    def __enter__(self) -> "PyBulletBackend":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


SNAPSHOT_PARAMS = RecordParams(size=(960, 720))


def render_scene_snapshot(scene: Scene, path: Path, seed: int = 0, params: RecordParams = SNAPSHOT_PARAMS) -> Path:
    """Build the scene headless and write one overview picture of it as a PNG."""
    from PIL import Image

    from cogplan.backends.pybullet.recording import overview_image

    backend = PyBulletBackend(scene, seed=seed)
    try:
        image = overview_image(backend.client, params)
    finally:
        backend.close()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    return path
