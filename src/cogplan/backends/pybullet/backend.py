"""The PyBullet backend: a simulated mobile manipulator in the scene, run one skill slice per tick."""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path
from typing import Callable, Mapping

import pybullet as p

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.params import XYZ, Pose2D, Quaternion, RecordParams, RobotParams, SimParams, SkillParams
from cogplan.backends.pybullet.program import GeneratorSkill, Program, failed
from cogplan.backends.pybullet.quiet import stdout_to_stderr
from cogplan.backends.pybullet.recording import LiveCamera, Recorder, camera_frame, framed, jpeg_bytes
from cogplan.backends.pybullet.registry import SETUP_HOOKS, SKILLS, load_extensions
from cogplan.backends.pybullet.robot import Robot
from cogplan.backends.pybullet.skills.recover import RECOVER
from cogplan.backends.pybullet.world import World, build_world
from cogplan.errors import BackendUnavailable
from cogplan.world import GroundAction, Scene, WorldState
from cogplan.world.layout import laid_out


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


def let_rest(client: int, world: World, sim: SimParams) -> None:
    """Let items and furniture sleep once still (`SimParams.sleep_threshold`).

    A sleeping body costs no solver time: in the kitchen at rest a step costs a third as much. It
    wakes when something awake touches it or a constraint ties it to one; what moves one by hand
    wakes it (`SimContext.wake`). The floor stays awake: PyBullet finds no closest points between
    a plane and a body when both sleep, and perception asks for them.
    """
    if sim.sleep_threshold is None:
        return
    for body in [item.body for item in world.items.values()] + [furn.body for furn in world.furniture.values()]:
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING,
                         sleepThreshold=sim.sleep_threshold, physicsClientId=client)


class PyBulletBackend:
    """Runs ground actions as physical skills and reports the state the physics shows.

    The skill for an action is the one the domain's [actions] table names (the action's own name
    by default), looked up in the skill registry; skills get the `SimContext`, not the backend.
    """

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
        faults: Mapping[str, float] | None = None,
    ):
        load_extensions()
        robots = scene.robots
        self.scene = scene = laid_out(scene)  # poses for every body, as skills and perception read them
        if robots and not scene.robots:  # the layout is read from the scene's tables, which have one robot
            from cogplan.world.robots import with_robots

            self.scene = scene = with_robots(scene, len(robots))
        self.seed = seed
        self.recording_path: Path | None = None
        self.client = connect(gui)
        configure(self.client, sim)
        if gui:
            show_overview(self.client, record_params)
        try:
            with stdout_to_stderr():
                world = build_world(self.client, scene, seed)
                let_rest(self.client, world, sim)
                names = scene.robots or (None,)
                bot = Robot(self.client, robot, start_pose(scene, world, names[0]))
                self.ctx = SimContext(
                    self.client, scene, scene.domain, world, bot, sim, skill,
                    realtime=gui if realtime is None else realtime,  # pace the simulation to the clock, to watch it
                    name=names[0],
                )
                self.contexts = {names[0]: self.ctx}  # by robot name (None: the one robot)
                for name in names[1:]:
                    pose = free_start(self.ctx, start_pose(scene, world, name))
                    self.contexts[name] = self.ctx.for_robot(Robot(self.client, robot, pose), name)
                for name, ctx in self.contexts.items():
                    start = start_place(scene, name)
                    if start is not None:
                        ctx.note_place(start)
                for hook in SETUP_HOOKS:
                    hook(self.ctx)
                self.faults = None
                if faults:
                    from cogplan.backends.pybullet.faults import FaultInjector

                    self.faults = FaultInjector.drawn(faults, seed)
                    self.ctx.tickers.append(self.faults.tick)
        except Exception:
            p.disconnect(physicsClientId=self.client)
            raise
        self._camera_params = framed(record_params, self.ctx.world.rooms)
        self._recorder = (Recorder(self.client, record, self._camera_params, follow=self._robots_xy)
                          if record else None)
        if self._recorder is not None:
            self.ctx.on_step.append(lambda ctx: self._recorder.maybe_capture(ctx.sim_time_s))
        self.ctx.advance(sim.settle_steps)

    # The parts of the simulation tests and tools read.
    world = property(lambda self: self.ctx.world)
    robot = property(lambda self: self.ctx.robot)
    sim = property(lambda self: self.ctx.sim)
    skill = property(lambda self: self.ctx.skill)

    def camera_jpeg(self) -> bytes:
        """What the cameras see now (the overview beside a close-up of each robot), as JPEG."""
        return jpeg_bytes(camera_frame(self.client, self._camera_params, self._robots_xy))

    def watch_camera(self, show: Callable[[bytes, float], None], every_s: float = 0.3,
                     wanted: Callable[[], bool] = lambda: True) -> None:
        """Call `show(jpeg, sim_time)` with a camera frame about every `every_s` wall seconds while the
        simulation steps and `wanted()` (someone watches): a live view's pictures, from the thread that
        steps it. A frame costs ~0.1 s of rendering."""
        camera = LiveCamera(self.client, self._camera_params, self._robots_xy, show, every_s, wanted)
        self.ctx.on_step.append(lambda ctx: camera.maybe_show(ctx.sim_time_s))

    def _robots_xy(self) -> list[tuple[float, float]]:
        """Where each robot stands on the floor, robot1 first: the close-ups' aim."""
        return [(pose.x, pose.y) for pose in (robot.base_pose() for robot in self.ctx.shared.robots)]

    @property
    def sim_time_s(self) -> float:
        return self.ctx.sim_time_s

    @property
    def wall_time_s(self) -> float:
        return self.ctx.wall

    def advance(self, steps: int) -> None:
        self.ctx.advance(steps)

    def begin_tick(self) -> None:
        """The executor begins a tick of the tree: skills running side by side step the world once in it."""
        self.ctx.begin_tick()

    # --- the Backend protocol --------------------------------------------------------------

    def start(self, action: GroundAction) -> GeneratorSkill:
        name = self.ctx.domain.skill_for(action.name)
        ctx, local = self._performer(action)
        if self.faults is not None:
            self.faults.on_action_start(ctx, local)
        return GeneratorSkill(str(action), self._program(ctx, name, local.args, str(action)), on_cancel=ctx.stop)

    def recover(self, action: GroundAction) -> GeneratorSkill:
        ctx, _ = self._performer(action)
        return GeneratorSkill(f"recovering from {action}", self._program(ctx, RECOVER, (), "recover"), ctx.stop)

    def _performer(self, action: GroundAction) -> tuple[SimContext, GroundAction]:
        """The context of the robot an action names (its first argument, when there are several), and the
        action as that robot's skills take it, without the robot."""
        if len(self.contexts) == 1 or not action.args or action.args[0] not in self.contexts:
            return self.ctx, action
        return self.contexts[action.args[0]], GroundAction(action.name, action.args[1:], action.preconditions,
                                                            action.add_effects, action.delete_effects)

    def _program(self, ctx: SimContext, name: str, args: tuple[str, ...], label: str) -> Program:
        program = SKILLS.get(name)
        if program is None:
            return failed(f"the robot has no skill {name!r}")
        try:
            return _counted(ctx, program(ctx, *args))
        except TypeError:
            return failed(f"{label} has the wrong number of arguments for the skill {name!r}")

    def perceive_state(self) -> WorldState:
        return perception.perceive(self.ctx, self.contexts)

    def take_incidents(self) -> list[dict]:
        """What went wrong (injected faults) or was put right inside a skill since the last call."""
        taken, self.ctx.incidents = self.ctx.incidents, []
        return taken

    def set_object_position(self, name: str, xyz: XYZ) -> None:
        """Put an item somewhere by hand (at rest, upright), as a person might before a run."""
        if name not in self.ctx.world.items:
            raise KeyError(f"no item {name!r} in the simulation")
        body = self.ctx.world.items[name].body
        p.resetBasePositionAndOrientation(body, list(xyz), (0, 0, 0, 1), physicsClientId=self.client)
        p.resetBaseVelocity(body, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        self.ctx.wake(body)
        self.ctx.advance(self.ctx.sim.steps_per_tick)

    def object_pose(self, name: str) -> tuple[XYZ, Quaternion]:
        body = self.ctx.world.items[name].body
        return p.getBasePositionAndOrientation(body, physicsClientId=self.client)

    def close(self) -> None:
        if self.client is None:
            return
        if self._recorder is not None:
            self.recording_path = self._recorder.save()
        with stdout_to_stderr():
            p.disconnect(physicsClientId=self.client)
        self.ctx.world.remove_files()
        self.client = None

    def __enter__(self) -> "PyBulletBackend":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _counted(ctx: SimContext, program: Program) -> Program:
    """`program`, with its robot counted busy while it runs (`SimContext.busy`)."""
    ctx.busy += 1
    try:
        return (yield from program)
    finally:
        ctx.busy -= 1


def start_place(scene: Scene, robot: str | None = None) -> str | None:
    """The place the initial facts put the robot at (`robot` names it when there are several): the
    predicate perceived by the test base-place (the household's robot-at)."""
    at = next((name for name, test in scene.domain.perception.items() if test == "base-place"), "robot-at")
    for atom in scene.initial_state:
        if atom.predicate == at and atom.args:
            if robot is None and len(atom.args) == 1:
                return atom.args[0]
            if robot is not None and atom.args[0] == robot and len(atom.args) == 2:
                return atom.args[1]
    return None


def start_pose(scene: Scene, world: World, robot: str | None = None) -> Pose2D:
    """Where the robot starts: the waypoint of the place the initial facts put it at, or the approach
    point of the piece of furniture they put it at, facing it."""
    place = start_place(scene, robot) or ""
    if place in world.furniture:
        (x, y), furn = world.approaches[place], world.furniture[place]
        return Pose2D(x, y, math.atan2(furn.center[1] - y, furn.center[0] - x))
    x, y = world.waypoints.get(place, (1.0, 1.0))
    return Pose2D(x, y, 0.0)


START_SPACING_M = 0.9  # a robot starting where another stands starts this far from it, on free floor


def free_start(ctx: SimContext, pose: Pose2D) -> Pose2D:
    """`pose`, or free floor near it clear of the robots placed so far (their bodies are in `ctx.grid()`)."""
    from cogplan.backends.pybullet.navigation import nearest_free

    grid = ctx.grid()  # the robots placed so far block the floor they stand on, inflated by a radius
    for ring in (0.0, START_SPACING_M, 2 * START_SPACING_M):
        for k in range(8 if ring else 1):
            x = pose.x + ring * math.cos(k * math.pi / 4)
            y = pose.y + ring * math.sin(k * math.pi / 4)
            spot = nearest_free(grid, x, y, max_radius=0.3)
            if spot is not None and all(math.hypot(spot[0] - r.base_pose().x, spot[1] - r.base_pose().y)
                                        > START_SPACING_M * 0.8 for r in ctx.shared.robots):
                return Pose2D(spot[0], spot[1], pose.yaw)
    raise BackendUnavailable("no free floor to start another robot on near the first one")


SNAPSHOT_PARAMS = RecordParams(size=(960, 720))


def render_scene_snapshot(scene: Scene, path: Path, seed: int = 0, params: RecordParams = SNAPSHOT_PARAMS) -> Path:
    """Build the scene headless and write one overview picture of it as a PNG."""
    from PIL import Image

    from cogplan.backends.pybullet.recording import overview_image

    backend = PyBulletBackend(scene, seed=seed)
    try:
        image = overview_image(backend.client, framed(params, backend.world.rooms))
    finally:
        backend.close()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    return path
