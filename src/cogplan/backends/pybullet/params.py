"""Tunable numbers of the PyBullet backend, grouped by what they govern."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple, Sequence


XY = Sequence[float]  # a point on the floor
XYZ = Sequence[float]  # a point in the room
Quaternion = Sequence[float]  # x, y, z, w


class Pose2D(NamedTuple):
    """A base pose on the floor: position in metres, heading in radians (0 faces +x)."""

    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class SimParams:
    time_step: float = 1.0 / 240.0
    steps_per_tick: int = 24  # physics steps one `Skill.step()` advances
    solver_iterations: int = 15
    settle_steps: int = 120  # steps the world runs after being built, so items come to rest
    # Items and furniture moving slower than this (v² + ω², SI units) for 2 s fall asleep: a body at rest
    # then costs no solver time until something awake touches it. None keeps every body awake.
    sleep_threshold: float | None = 1e-4


@dataclass(frozen=True)
class RobotParams:
    mount_height: float = 0.7  # Panda base above the floor
    mount_forward: float = 0.15  # Panda base ahead of the mobile base's centre
    base_size: tuple[float, float] = (0.5, 0.5)
    radius: float = 0.3  # inflation of obstacles for the base's path
    drive_speed: float = 0.8  # m/s
    turn_speed: float = 2.0  # rad/s
    drive_accel: float = 1.6  # m/s²
    turn_accel: float = 4.0  # rad/s²
    lift_range: tuple[float, float] = (0.3, 0.7)  # the torso lift's travel: the Panda's mount height
    lift_speed: float = 0.25  # m/s
    low_work: float = 0.45  # the lift goes down for work with the hand below this height
    hand_speed: float = 0.5  # m/s of the grasp target in straight-line moves
    reach: float = 0.5  # Panda base to grasp point, horizontally, when it can choose
    max_reach: float = 0.78
    arm_force: float = 240.0
    finger_force: float = 40.0  # newtons each finger squeezes with
    pad_friction: float = 1.5
    finger_open: float = 0.04
    home: tuple[float, ...] = (0.0, -0.849, 0.0, -2.132, 0.0, 1.283, 0.785)  # hand 0.25 m ahead, 1.2 m up
    # The camera sits on a mast at the base's front right corner; the arm swings left to clear its view.
    camera_height: float = 1.45
    camera_offset: tuple[float, float] = (0.25, -0.24)  # ahead of, and to the left of, the base's centre
    look_aside: float = 1.6  # first arm joint while the camera looks, so the arm is out of view
    camera_size: tuple[int, int] = (200, 150)
    camera_fov: float = 60.0


@dataclass(frozen=True)
class SkillParams:
    pregrasp_height: float = 0.1  # above the item's top, where the hand comes down from
    lift_height: float = 0.15
    place_clearance: float = 0.012  # object bottom above the support when released
    position_tolerance: float = 0.012
    move_timeout_s: float = 6.0  # seconds a base move may take beyond its time at full speed
    min_lift: float = 0.06  # the object must rise this much with the hand
    found_min_pixels: int = 12
    wipe_height: float = 0.004  # sponge bottom above the surface while wiping
    mark_reach: float = 0.05  # a mark within this of the sponge's footprint is wiped off
    drawer_open_at: float = 0.25  # metres of slide counted as open
    door_open_at: float = 1.0  # radians of swing counted as open
    door_speed: float = 0.35  # rad/s the base walks a door round its hinge
    hand_over_distance: float = 0.6  # the base stops this far from the user (robot-at user: within 0.8)


@dataclass(frozen=True)
class RecordParams:
    size: tuple[int, int] = (320, 240)
    every_s: float = 0.25
    eye: tuple[float, float, float] = (5.0, -2.2, 7.4)
    target: tuple[float, float, float] = (5.0, 2.1, 0.0)
    fov: float = 58.0
    close_up_offset: tuple[float, float, float] = (-1.3, -1.9, 1.5)  # eye relative to the robot
    close_up_height: float = 0.8  # what the close-up looks at, above the robot's base
    close_up_fov: float = 55.0
