"""The Franka Panda on a mobile base: base held by a constraint, arm by IK, a two-finger gripper, a camera."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import pybullet as p
import pybullet_data

from cogplan.backends.pybullet.params import XYZ, Pose2D, Quaternion, RobotParams
from cogplan.backends.pybullet.quiet import stdout_to_stderr

ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
HAND_LINK = 11  # panda_grasptarget: between the fingertips
TOP_DOWN_ROLL = math.pi
# A collision group of the Panda's own: its links never touch each other (no self-collision), and
# leaving their pairs out of the broadphase saves checking them every step.
ARM_GROUP = 1 << 10


def wrap_angle(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def top_down(yaw: float) -> tuple[float, float, float, float]:
    """The hand pointing down; its fingers close along world (sin yaw, -cos yaw)."""
    return p.getQuaternionFromEuler([TOP_DOWN_ROLL, 0.0, yaw])


class Robot:
    """Commands the base and the arm; physics runs elsewhere (`advance_base` is called every step)."""

    def __init__(self, client: int, params: RobotParams, pose: Pose2D):
        self.client = client
        self.params = params
        self.commanded = pose  # where the base is being held now
        self.goal = pose  # where the base is driving to
        self.mount = params.mount_height  # the torso lift: the Panda's base above the floor now
        self.mount_goal = params.mount_height
        self._speed = 0.0  # of the held pose, m/s and rad/s, ramped by the acceleration limits
        self._turn = 0.0
        position, orientation = self._mount(pose)
        with stdout_to_stderr():
            self.body = p.loadURDF(
                pybullet_data.getDataPath() + "/franka_panda/panda.urdf",
                position,
                orientation,
                useFixedBase=False,
                flags=p.URDF_USE_INERTIA_FROM_FILE,
                physicsClientId=client,
            )
        for link in range(-1, p.getNumJoints(self.body, physicsClientId=client)):
            p.setCollisionFilterGroupMask(self.body, link, ARM_GROUP, -1 ^ ARM_GROUP, physicsClientId=client)
        # The constraint holds the body's own frame (no parent-frame turn) at the pose in the world, so that a
        # base starting turned stays turned.
        self.constraint = p.createConstraint(
            self.body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], position,
            childFrameOrientation=orientation, physicsClientId=client,
        )
        p.changeConstraint(self.constraint, position, orientation, maxForce=20000, physicsClientId=client)
        for joint, q in zip(ARM_JOINTS, params.home):
            p.resetJointState(self.body, joint, q, physicsClientId=client)
        for joint in FINGERS:
            p.resetJointState(self.body, joint, params.finger_open, physicsClientId=client)
            p.changeDynamics(self.body, joint, spinningFriction=0.01, physicsClientId=client)
        self.set_pad_friction(params.pad_friction)
        self.arm_target = tuple(params.home)
        self.finger_target = params.finger_open
        self._apply_arm()
        self._apply_fingers()
        info = [p.getJointInfo(self.body, j, physicsClientId=client) for j in ARM_JOINTS]
        self._lower = [i[8] for i in info]
        self._upper = [i[9] for i in info]
        self._ranges = [u - l for l, u in zip(self._lower, self._upper)]
        # The base is a box as high as the lift's lowest mount; a column rising out of it carries
        # the Panda, its top at the mount height (its foot sinks below the floor as it comes down).
        deck = params.lift_range[0]
        half = [s / 2 for s in params.base_size] + [deck / 2]
        mast = params.camera_height - deck
        ahead, left = params.camera_offset
        visual = p.createVisualShapeArray(
            shapeTypes=[p.GEOM_BOX, p.GEOM_BOX, p.GEOM_BOX],
            halfExtents=[half, [0.015, 0.015, mast / 2], [0.03, 0.05, 0.025]],
            rgbaColors=[(0.25, 0.27, 0.32, 1), (0.5, 0.5, 0.5, 1), (0.1, 0.1, 0.1, 1)],
            visualFramePositions=[[0, 0, 0], [ahead - 0.04, left, half[2] + mast / 2], [ahead, left, half[2] + mast]],
            visualFrameOrientations=[[0, 0, 0, 1]] * 3,
            physicsClientId=client,
        )
        # Visual only: the base's footprint is kept off obstacles by the path planner, not by contacts.
        self.base_visual = p.createMultiBody(0, -1, visual, [pose.x, pose.y, half[2]], physicsClientId=client)
        column = p.createVisualShape(
            p.GEOM_BOX, halfExtents=[0.09, 0.09, params.lift_range[1] / 2], rgbaColor=(0.55, 0.57, 0.6, 1),
            physicsClientId=client,
        )
        self.column_visual = p.createMultiBody(0, -1, column, [pose.x, pose.y, 0.0], physicsClientId=client)
        self._place_base_visual(pose)

    # --- base ---------------------------------------------------------------------------------

    def _mount(self, pose: Pose2D):
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        f = self.params.mount_forward
        return [pose.x + c * f, pose.y + s * f, self.mount], p.getQuaternionFromEuler([0, 0, pose.yaw])

    def _place_base_visual(self, pose: Pose2D) -> None:
        c = self.client
        orientation = p.getQuaternionFromEuler([0, 0, pose.yaw])
        deck = self.params.lift_range[0]
        p.resetBasePositionAndOrientation(self.base_visual, [pose.x, pose.y, deck / 2], orientation, physicsClientId=c)
        f = self.params.mount_forward
        foot = [pose.x + math.cos(pose.yaw) * f, pose.y + math.sin(pose.yaw) * f, self.mount - self.params.lift_range[1] / 2]
        p.resetBasePositionAndOrientation(self.column_visual, foot, orientation, physicsClientId=c)

    def base_pose(self) -> Pose2D:
        """The base as the physics has it (the Panda's base minus the mount offset)."""
        position, orientation = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        yaw = p.getEulerFromQuaternion(orientation)[2]
        f = self.params.mount_forward
        return Pose2D(position[0] - math.cos(yaw) * f, position[1] - math.sin(yaw) * f, yaw)

    def drive_to(self, goal: Pose2D) -> None:
        self.goal = goal

    def lift_to(self, height: float) -> None:
        """Raise or lower the Panda's mount to `height`, at the lift's speed, over the next steps."""
        lo, hi = self.params.lift_range
        self.mount_goal = min(max(height, lo), hi)

    def lift_arrived(self) -> bool:
        return abs(self.mount - self.mount_goal) < 1e-6

    def halt(self) -> None:
        """Stop where the base is held now: no further drive, lift or arm motion."""
        self.goal = self.commanded
        self.mount_goal = self.mount
        self._speed = self._turn = 0.0
        self.set_arm(self.arm_joints())

    def base_arrived(self, tolerance: float = 0.01) -> bool:
        """The held pose has reached the goal and the physical base is within `tolerance` of it."""
        g, c = self.goal, self.commanded
        return math.hypot(g.x - c.x, g.y - c.y) < 1e-6 and abs(wrap_angle(g.yaw - c.yaw)) < 1e-6 and (
            math.hypot(*(np.subtract(self.base_pose()[:2], g[:2]))) < tolerance
        )

    def advance_base(self, dt: float) -> None:
        """Move the held base pose and the lift towards their goals by one step of the limits.

        Speeds ramp up and down at the acceleration limits (stopping at the goal), so that what
        stands loose in a carried bowl is not thrown out by a jump in speed.
        """
        c, g = self.commanded, self.goal
        if c == g and self.mount == self.mount_goal:
            return
        params = self.params
        dx, dy = g.x - c.x, g.y - c.y
        dist = math.hypot(dx, dy)
        self._speed = min(params.drive_speed, self._speed + params.drive_accel * dt,
                          math.sqrt(2 * params.drive_accel * dist))
        step = self._speed * dt
        if dist <= max(step, 1e-9):
            x, y = g.x, g.y
            self._speed = 0.0 if dist <= step else self._speed
        else:
            x, y = c.x + dx / dist * step, c.y + dy / dist * step
        dyaw = wrap_angle(g.yaw - c.yaw)
        self._turn = min(params.turn_speed, self._turn + params.turn_accel * dt,
                         math.sqrt(2 * params.turn_accel * abs(dyaw)))
        turn = self._turn * dt
        if abs(dyaw) <= max(turn, 1e-9):
            yaw, self._turn = g.yaw, 0.0
        else:
            yaw = wrap_angle(c.yaw + math.copysign(turn, dyaw))
        lift = params.lift_speed * dt
        dz = self.mount_goal - self.mount
        self.mount = self.mount_goal if abs(dz) <= lift else self.mount + math.copysign(lift, dz)
        self.commanded = Pose2D(x, y, yaw)
        position, orientation = self._mount(self.commanded)
        p.changeConstraint(self.constraint, position, orientation, maxForce=20000, physicsClientId=self.client)
        self._place_base_visual(self.commanded)

    # --- arm and gripper --------------------------------------------------------------------

    def _apply_arm(self) -> None:
        p.setJointMotorControlArray(
            self.body,
            ARM_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=list(self.arm_target),
            forces=[self.params.arm_force] * 7,
            positionGains=[0.06] * 7,
            physicsClientId=self.client,
        )

    def _apply_fingers(self) -> None:
        p.setJointMotorControlArray(
            self.body,
            FINGERS,
            p.POSITION_CONTROL,
            targetPositions=[self.finger_target] * 2,
            forces=[self.params.finger_force] * 2,
            physicsClientId=self.client,
        )

    def set_arm(self, joints: Sequence[float]) -> None:
        self.arm_target = tuple(joints)
        self._apply_arm()

    def arm_joints(self) -> tuple[float, ...]:
        return tuple(s[0] for s in p.getJointStates(self.body, ARM_JOINTS, physicsClientId=self.client))

    def solve_ik(self, position: XYZ, orientation: Quaternion) -> tuple[float, ...]:
        rest = list(self.arm_joints())
        q = p.calculateInverseKinematics(
            self.body,
            HAND_LINK,
            position,
            orientation,
            lowerLimits=self._lower,
            upperLimits=self._upper,
            jointRanges=self._ranges,
            restPoses=rest,
            maxNumIterations=60,
            residualThreshold=1e-4,
            physicsClientId=self.client,
        )
        return tuple(q[:7])

    def hand_pose(self) -> tuple[XYZ, Quaternion]:
        state = p.getLinkState(self.body, HAND_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        return state[4], state[5]

    def set_fingers(self, width: float) -> None:
        """Open to `width` per finger (0 closes them)."""
        self.finger_target = width
        self._apply_fingers()

    def set_pad_friction(self, friction: float) -> None:
        for joint in FINGERS:
            p.changeDynamics(self.body, joint, lateralFriction=friction, physicsClientId=self.client)

    def finger_gap(self) -> float:
        return sum(s[0] for s in p.getJointStates(self.body, FINGERS, physicsClientId=self.client))

    def joint_positions(self) -> dict[str, float]:
        """Every joint the robot moves by its URDF name (the torso lift as `torso_lift`, its mount height in m)."""
        joints = ARM_JOINTS + FINGERS
        names = [p.getJointInfo(self.body, j, physicsClientId=self.client)[1].decode() for j in joints]
        states = p.getJointStates(self.body, joints, physicsClientId=self.client)
        return {"torso_lift": self.mount, **{name: state[0] for name, state in zip(names, states)}}

    def fingers_touching(self, body: int, link: int = -1, margin: float = 0.002) -> tuple[bool, bool]:
        def touching(finger):
            points = p.getClosestPoints(
                self.body, body, margin, linkIndexA=finger, linkIndexB=link, physicsClientId=self.client
            )
            return bool(points)

        return touching(FINGERS[0]), touching(FINGERS[1])

    # --- camera -------------------------------------------------------------------------------

    def camera_position(self) -> tuple[float, float, float]:
        pose = self.base_pose()
        ahead, left = self.params.camera_offset
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        return (pose.x + c * ahead - s * left, pose.y + s * ahead + c * left, self.params.camera_height)

    def look_at(self, target: XYZ, flags: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """An image from the mast camera turned towards `target`: (rgb, depth, segmentation)."""
        width, height = self.params.camera_size
        view = p.computeViewMatrix(self.camera_position(), target, [0, 0, 1], physicsClientId=self.client)
        proj = p.computeProjectionMatrixFOV(
            self.params.camera_fov, width / height, 0.05, 8.0, physicsClientId=self.client
        )
        _, _, rgb, depth, seg = p.getCameraImage(
            width, height, view, proj, renderer=p.ER_TINY_RENDERER, flags=flags, physicsClientId=self.client
        )
        return np.reshape(rgb, (height, width, 4)), np.reshape(depth, (height, width)), np.reshape(seg, (height, width))
