"""A plain rclpy client of the `cogplan` node's String contract (docs/ros2.md), for the benchmark and the tests:
commands out; results, feedback, state and trees in, kept and waited on. Imports rclpy when a client is made."""

from __future__ import annotations

import json
import os
import threading
import time
from typing import Any, Callable

from cogplan.ros2.contract import FEEDBACK_DEPTH, RESULT_DEPTH


def wait_for(condition: Callable[[], Any], what: str, timeout: float = 30.0, every: float = 0.02) -> Any:
    """`condition()` once it is true, polled every `every` s; TimeoutError naming `what` after `timeout` s."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f"waited {timeout:g} s for {what}")
        time.sleep(every)


class NodeClient:
    """One rclpy context and node of its own (so several can live in one process), spun in a thread."""

    TOPICS = ("result", "feedback", "state", "tree")

    def __init__(self, domain: int, namespace: str = "", topics: tuple[str, ...] = TOPICS) -> None:
        """A client in DDS domain `domain` of the node under `namespace`, subscribed to `topics` of its outputs."""
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        self._string, self._trigger = String, Trigger
        self.base = f"{namespace}/cogplan"
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain)  # a context of its own installs no signal handlers
        self.node = rclpy.create_node(f"cogplan_client_{os.getpid()}_{id(self)}", context=self.context)
        self._arrived = threading.Condition()
        self.results: list[dict] = []
        self.feedback: list[dict] = []
        self.states: list[dict] = []
        self.trees: list[dict] = []
        latched = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        for topic, into, qos in (("result", self.results, RESULT_DEPTH), ("feedback", self.feedback, FEEDBACK_DEPTH),
                                 ("state", self.states, latched), ("tree", self.trees, 10)):
            if topic not in topics:
                continue
            self.node.create_subscription(String, f"{self.base}/{topic}", self._keeper(into), qos)
        self.commands = self.node.create_publisher(String, f"{self.base}/command", 100)
        self.services = {name: self.node.create_client(Trigger, f"{self.base}/{name}") for name in ("cancel", "reset")}
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._spinning = threading.Thread(target=self.executor.spin, daemon=True)
        self._spinning.start()
        self._probes = 0

    def _keeper(self, into: list) -> Callable[[Any], None]:
        def keep(message: Any) -> None:
            with self._arrived:
                into.append(json.loads(message.data))
                self._arrived.notify_all()
        return keep

    def send(self, text: str) -> None:
        self.commands.publish(self._string(data=text))

    def send_json(self, command: str, id: str) -> None:
        self.send(json.dumps({"id": id, "command": command}))

    def connect(self, timeout: float = 30.0) -> None:
        """Until the node answers: an empty probe command sent every 0.3 s until its result comes back."""
        def answered() -> bool:
            self._probes += 1
            probe = f"probe-{self._probes}"
            self.send_json("", probe)
            return bool(self._wait_for_id(self.results, probe, 0.3))
        wait_for(answered, f"the node at {self.base} to answer", timeout, every=0)

    def find(self, items: list[dict], id: str) -> list[dict]:
        with self._arrived:
            return [item for item in items if item.get("id") == id]

    def _wait_for_id(self, items: list[dict], id: str, timeout: float) -> list[dict]:
        """The items with this id, woken as each message arrives; [] when none came within `timeout` s."""
        deadline = time.monotonic() + timeout
        with self._arrived:
            while not (found := [item for item in items if item.get("id") == id]):
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                self._arrived.wait(left)
        return found

    def result(self, id: str, timeout: float = 60.0) -> dict:
        found = self._wait_for_id(self.results, id, timeout)
        if not found:
            raise TimeoutError(f"waited {timeout:g} s for the result of {id!r}")
        return found[0]

    def events(self, id: str, timeout: float = 10.0) -> list[dict]:
        """The command's feedback once its run_end came, in the order it arrived."""
        wait_for(lambda: any(e["kind"] == "run_end" for e in self.find(self.feedback, id)),
                 f"the run_end feedback of {id!r}", timeout)
        return self.find(self.feedback, id)

    def run(self, command: str, id: str | None = None, timeout: float = 60.0) -> dict:
        self.send_json(command, id) if id is not None else self.send(command)
        return self.result(id or command, timeout)

    def call(self, service: str, timeout: float = 30.0) -> Any:
        client = self.services[service]
        if not client.wait_for_service(timeout_sec=timeout):
            raise TimeoutError(f"no {self.base}/{service} service within {timeout:g} s")
        future = client.call_async(self._trigger.Request())
        wait_for(future.done, f"the answer of {self.base}/{service}", timeout)
        return future.result()

    def latest_state(self) -> list[str]:
        with self._arrived:
            return self.states[-1]["state"] if self.states else []

    def close(self) -> None:
        self.executor.shutdown()
        self._spinning.join(5)
        self.node.destroy_node()
        self.context.try_shutdown()
