"""The simulated robot's pose, joints and camera on ROS 2 (PyBullet): as standard messages rviz and other tools read.

Pose and joints are published from the thread that steps the physics, every POSE_EVERY_S of
simulated time while it steps and once after each command; both topics are transient-local, so
a late subscriber gets where the robot stands. Camera frames are rendered only while someone
subscribes to the image or its compressed form.
"""

from __future__ import annotations

import base64
import io
import math
from typing import Any

from cogplan.ros2.contract import CAMERA_COMPRESSED, CAMERA_IMAGE, JOINT_STATES, ROBOT_POSE

POSE_EVERY_S = 0.1  # simulated seconds between two poses while the robot moves (10 Hz)
FRAME_ID = "map"  # the world frame the poses are in


class RobotSensors:
    """Publishes one PyBullet backend's robot: base pose, joint states, camera."""

    def __init__(self, node: Any, qos: dict[str, Any]) -> None:
        from geometry_msgs.msg import PoseStamped
        from sensor_msgs.msg import CompressedImage, Image, JointState

        self.node = node
        self._types = {"pose": PoseStamped, "joints": JointState, "image": Image, "compressed": CompressedImage}
        self._pose = node.create_publisher(PoseStamped, ROBOT_POSE, qos[ROBOT_POSE])
        self._joints = node.create_publisher(JointState, JOINT_STATES, qos[JOINT_STATES])
        self._image = node.create_publisher(Image, CAMERA_IMAGE, qos[CAMERA_IMAGE])
        self._compressed = node.create_publisher(CompressedImage, CAMERA_COMPRESSED, qos[CAMERA_COMPRESSED])
        self._watched: Any = None
        self._last = -math.inf

    def watching_camera(self) -> bool:
        """Whether anyone subscribes to the camera now."""
        return self._image.get_subscription_count() > 0 or self._compressed.get_subscription_count() > 0

    def watch(self, backend: Any) -> None:
        """Publish this backend's robot from now on (after a reset: the new one's), starting with where it stands."""
        if backend is self._watched or not hasattr(backend, "ctx"):
            return
        self._watched, self._last = backend, -math.inf
        backend.ctx.on_step.append(self._on_step)
        self.publish(backend.ctx)

    def _on_step(self, ctx: Any) -> None:
        if ctx.sim_time_s - self._last >= POSE_EVERY_S:
            self.publish(ctx)

    def publish(self, ctx: Any = None) -> None:
        """The robot's pose and joints now (from the thread that steps the physics, or while none does)."""
        ctx = ctx if ctx is not None else getattr(self._watched, "ctx", None)
        if ctx is None:
            return
        self._last = ctx.sim_time_s
        stamp = self.node.get_clock().now().to_msg()
        base = ctx.robot.base_pose()
        pose = self._types["pose"]()
        pose.header.stamp, pose.header.frame_id = stamp, FRAME_ID
        pose.pose.position.x, pose.pose.position.y = float(base.x), float(base.y)
        pose.pose.orientation.z, pose.pose.orientation.w = math.sin(base.yaw / 2), math.cos(base.yaw / 2)
        self._pose.publish(pose)
        joints = ctx.robot.joint_positions()
        state = self._types["joints"]()
        state.header.stamp = stamp
        state.name, state.position = list(joints), [float(value) for value in joints.values()]
        self._joints.publish(state)

    def frame(self, jpeg_base64: str, sim_time: float) -> None:
        """A camera frame (JPEG, base64) as `sensor_msgs/Image` rgb8 and as `CompressedImage`, to whoever subscribes."""
        jpeg = base64.b64decode(jpeg_base64)
        stamp = self.node.get_clock().now().to_msg()
        if self._compressed.get_subscription_count() > 0:
            compressed = self._types["compressed"]()
            compressed.header.stamp, compressed.header.frame_id = stamp, "camera"
            compressed.format, compressed.data = "jpeg", jpeg
            self._compressed.publish(compressed)
        if self._image.get_subscription_count() > 0:
            from PIL import Image as Picture

            picture = Picture.open(io.BytesIO(jpeg)).convert("RGB")
            image = self._types["image"]()
            image.header.stamp, image.header.frame_id = stamp, "camera"
            image.width, image.height = picture.size
            image.encoding, image.step = "rgb8", picture.size[0] * 3
            image.data = picture.tobytes()  # bytes: assigning an array costs a hundred milliseconds
            self._image.publish(image)
