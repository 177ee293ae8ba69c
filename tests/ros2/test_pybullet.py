"""`cogplan ros2` on PyBullet: the robot's pose, joints and camera as standard messages, cancel mid-drive, and the
seed command carried out by a PyBullet performer in another process."""

import pytest

from rosnodes import wait_for

pytestmark = [pytest.mark.ros2, pytest.mark.pybullet, pytest.mark.slow]

SEED = "Pick up the red cup and place it on the table"


@pytest.fixture(scope="module")
def sim(processes, client_for):
    processes.start("ros2", "--backend", "pybullet", "--namespace", "sim")
    client = client_for("/sim")
    client.connect()
    return client


def subscribe(client, kind, topic, qos):
    received = []
    subscription = client.node.create_subscription(kind, topic, received.append, qos)
    return received, subscription


def test_pose_and_joints_are_latched_and_the_camera_streams_while_watched(sim):
    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
    from sensor_msgs.msg import CompressedImage, Image, JointState

    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    poses, _ = subscribe(sim, PoseStamped, "/sim/cogplan/robot_pose", latched)
    joints, _ = subscribe(sim, JointState, "/sim/cogplan/joint_states", latched)
    wait_for(lambda: poses and joints, "the latched pose and joints", 15)
    assert poses[-1].header.frame_id == "map"
    assert "panda_joint1" in joints[-1].name and "torso_lift" in joints[-1].name
    assert len(joints[-1].name) == len(joints[-1].position)
    images, _ = subscribe(sim, Image, "/sim/cogplan/camera/image", qos_profile_sensor_data)
    compressed, _ = subscribe(sim, CompressedImage, "/sim/cogplan/camera/image/compressed", qos_profile_sensor_data)
    wait_for(lambda: sim.node.count_publishers("/sim/cogplan/camera/image"), "the camera's publisher")
    start = (poses[-1].pose.position.x, poses[-1].pose.position.y)
    assert sim.run("pick up the ball", id="watched", timeout=120)["success"]
    wait_for(lambda: images and compressed, "camera frames while the run was watched", 10)
    image = images[-1]
    assert image.encoding == "rgb8" and image.step == image.width * 3 and len(image.data) == image.step * image.height
    assert compressed[-1].format == "jpeg" and bytes(compressed[-1].data[:2]) == b"\xff\xd8"
    moved = wait_for(lambda: [p for p in poses if (p.pose.position.x, p.pose.position.y) != start], "poses as it drove")
    assert len(moved) >= 3, "poses come while the robot moves, not only at the end"


def test_cancel_halts_the_robot_mid_drive(sim):
    sim.send_json("put the ball on the counter", "driving")
    wait_for(lambda: any(e["kind"] == "action_start" for e in sim.find(sim.feedback, "driving")), "the drive", 60)
    answer = sim.call("cancel")
    assert answer.success
    result = sim.result("driving", 15)
    assert result["error"]["kind"] == "interrupted"
    assert any(step["status"] == "cancelled" for step in result["steps"])


def test_the_seed_command_is_carried_out_by_a_pybullet_performer_in_another_process(processes, client_for):
    node = processes.start("ros2", "--performers", "remote", "--namespace", "far")
    performer = processes.start("perform", "--backend", "pybullet", "--namespace", "far")
    assert performer.ready["backend"] == "pybullet"
    client = client_for("/far")
    client.connect()
    result = client.run(SEED, timeout=180)
    assert result["success"], result["error"]
    assert result["backend"] == "remote" and "(on red_cup table)" in result["final_state"]
    assert result["sim_time_s"] > 5, "the performer's simulated clock is the run's"
    assert node.process.poll() is None
