"""The `cogplan` node: the contract's topics and services (docs/ros2.md) over a `CommandRunner` and its `LiveSession`.

The node only adapts: a command off the topic is read (`contract.read_command`) and handed to the
runner, which runs it in the session as `cogplan serve` does; what the session shows comes back
as messages, published here. Callbacks run in a multi-threaded executor: the command topic in a
mutually exclusive group of its own (its handler only queues), cancel and reset each in another,
the performer link and the typed action in a reentrant one, so that a cancel is answered at once
while a command runs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from cogplan.errors import BackendUnavailable, CogplanError, Interrupted
from cogplan.ros2.contract import (CANCEL, COMMAND, FEEDBACK, NODE_NAME, RESET, RESULT, STATE, TREE, Refused, encode,
                                   qos_profiles, read_command)
from cogplan.ros2.environment import DEFAULT_DISCOVERY
from cogplan.ros2.performers import PerformerLink, RemotePerformers
from cogplan.ros2.process import RosProcess
from cogplan.ros2.protocol import DEFAULT_PERFORMER, HEARTBEAT_LIMIT_S
from cogplan.ros2.runner import QUEUE_LIMIT, CommandRunner, Hooks, Job, Say
from cogplan.session.config import RunConfig
from cogplan.session.live import LiveSession

PERFORMER_WAIT_S = 60.0  # how long a command waits for its performer to come up before it is answered
NODE_THREADS = 6  # the command topic, cancel, reset, the performer link, typed goals (each held while it runs)


@dataclass(frozen=True)
class NodeOptions:
    """How the node is reached and where its actions are carried out."""

    namespace: str = ""
    queue_limit: int = QUEUE_LIMIT
    performers: str = "local"  # "remote": each ground action goes to a performer over ROS 2
    performer: str = DEFAULT_PERFORMER
    heartbeat_limit: float = HEARTBEAT_LIMIT_S
    performer_wait: float = PERFORMER_WAIT_S
    discovery: str = DEFAULT_DISCOVERY  # localhost or subnet: ROS_AUTOMATIC_DISCOVERY_RANGE, set before rclpy starts


class _Outlet:
    """The runner's messages on the node's topics (JSON in std_msgs/String)."""

    def __init__(self, node: Any, qos: dict[str, Any]) -> None:
        from std_msgs.msg import String

        self._string = String
        self.publishers = {name: node.create_publisher(String, name, qos[name])
                           for name in (RESULT, FEEDBACK, STATE, TREE)}
        self.sensors: Any = None

    def _send(self, name: str, payload: dict) -> None:
        self.publishers[name].publish(self._string(data=encode(payload)))

    def _send_if_read(self, name: str, payload: dict) -> None:
        """Volatile messages no one reads are not encoded at all (a tree snapshot is kilobytes of JSON a tick)."""
        if self.publishers[name].get_subscription_count() > 0:
            self._send(name, payload)

    def result(self, payload: dict) -> None:
        self._send(RESULT, payload)

    def feedback(self, payload: dict) -> None:
        self._send_if_read(FEEDBACK, payload)

    def tree(self, payload: dict) -> None:
        self._send_if_read(TREE, payload)

    def state(self, payload: dict) -> None:
        self._send(STATE, payload)

    def frame(self, jpeg_base64: str, sim_time: float) -> None:
        if self.sensors is not None:
            self.sensors.frame(jpeg_base64, sim_time)


class CommandNode:
    """The node's topics, services and typed action over one live session."""

    def __init__(self, ros: RosProcess, config: RunConfig, options: NodeOptions) -> None:
        from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        from cogplan.ros2.interfaces import serve_run_command

        node, qos, shared = ros.node, qos_profiles(), ReentrantCallbackGroup()
        self.options = options
        self.link = PerformerLink(node, options.performer, options.namespace, options.heartbeat_limit, shared) \
            if options.performers == "remote" else None
        maker = RemotePerformers(self.link) if self.link is not None else None
        self.live = LiveSession(config, front_end="ros2", make_backend=maker)
        self.outlet = _Outlet(node, qos)
        if self.live.backend_name == "pybullet":
            from cogplan.ros2.sensors import RobotSensors

            self.outlet.sensors = RobotSensors(node, qos)
            self.live.show_camera_while(self.outlet.sensors.watching_camera)
            self.outlet.sensors.watch(self.live.session.backend)
        hooks = Hooks(after_change=self._after_change)
        if self.link is not None:
            hooks = Hooks(prepare=self._wait_for_performer, world=self.link.world, before_reset=self._reset_performer,
                          after_change=self._after_change)
        self.runner = CommandRunner(self.live, self.outlet, options.queue_limit, hooks)
        node.create_subscription(String, COMMAND, self._on_command, qos[COMMAND],
                                 callback_group=MutuallyExclusiveCallbackGroup())
        node.create_service(Trigger, CANCEL, self._on_cancel, callback_group=MutuallyExclusiveCallbackGroup())
        node.create_service(Trigger, RESET, self._on_reset, callback_group=MutuallyExclusiveCallbackGroup())
        self.action = serve_run_command(node, self.runner, shared)

    def start(self) -> None:
        self.runner.start()

    # --- callbacks (the executor's threads) ------------------------------------------------------------

    def _on_command(self, message: Any) -> None:
        read = read_command(message.data)
        if isinstance(read, Refused):
            self.runner.refuse(read)
        else:
            self.runner.submit(read)

    def _on_cancel(self, request: Any, response: Any) -> Any:
        stopped = self.runner.cancel()
        response.success, response.message = stopped is not None, stopped or "nothing is running"
        return response

    def _on_reset(self, request: Any, response: Any) -> Any:
        response.success, response.message = self.runner.reset()
        return response

    # --- around runs (the runner's thread) -------------------------------------------------------------

    def _wait_for_performer(self, job: Job, say: Say) -> CogplanError | None:
        if self.link.wait_ready(self.options.performer_wait, say, job.cancelled):
            return None
        if job.cancelled.is_set():
            return Interrupted(f"interrupted: {job.command.text!r} was cancelled while it waited for "
                               f"performer {self.link.performer!r}: nothing was done")
        why = self.link.lost() or "it does not answer"
        return BackendUnavailable(f"{why}; waited {self.options.performer_wait:g} s. Start it "
                                  f"(cogplan perform --name {self.link.performer}) and send the command again")

    def _reset_performer(self) -> str:
        answer = self.link.ask("reset", timeout=PERFORMER_WAIT_S)
        return "the performer's world too" if answer is not None else "the performer's world is as it was"

    def _after_change(self) -> None:
        sensors = self.outlet.sensors
        if sensors is not None:
            sensors.watch(self.live.session.backend)  # a reset made a new backend
            sensors.publish()

    # --- stopping ------------------------------------------------------------------------------------

    def stop(self) -> None:
        """The running command stopped and its result published; those waiting answered; the session closed."""
        self.runner.stop()
        self.live.close()

    @property
    def publishers(self) -> list[Any]:
        return list(self.outlet.publishers.values())


def serve_node(config: RunConfig, options: NodeOptions, announce: Callable[[dict], None] = lambda ready: None) -> int:
    """Be the `cogplan` node until SIGTERM or Ctrl-C; then stop the running command, publish its result, exit 0."""
    ros = RosProcess(NODE_NAME, options.namespace, options.discovery, threads=NODE_THREADS)
    node: CommandNode | None = None
    try:
        node = CommandNode(ros, config, options)
        ros.spin_in_background()  # the performer's heartbeat is heard while the language model loads
        if not ros.stopping.is_set():
            node.live.session.warm_up()
        node.start()
        announce({"node": ros.name, "domain": ros.domain, "discovery": ros.environment["ROS_AUTOMATIC_DISCOVERY_RANGE"],
                  "profile": ros.environment["FASTDDS_DEFAULT_PROFILES_FILE"], "scene": node.live.session.scene.name,
                  "backend": node.live.backend_name, "performer": options.performer if node.link else None,
                  "action": node.action is not None, "queue": options.queue_limit})
        ros.wait()
        node.stop()
        ros.flush(*node.publishers)
    finally:
        if node is not None:
            node.live.close()
        ros.close()
    return 0
