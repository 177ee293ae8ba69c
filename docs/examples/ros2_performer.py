"""A cogplan performer in plain rclpy (protocol cogplan.performer/1, docs/ros2.md): it imports nothing of cogplan.

Its "robot" holds a set of facts and carries out an action by applying the effects the node sends
with it, after ACTION_S seconds; a real performer would drive its robot instead and report what it
then perceives. Start it beside `cogplan ros2 --performers remote`:

    cogplan scene --json > scene.json && python ros2_performer.py scene.json   # its world starts as the scene's
"""

import json
import sys
import time
import uuid

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

NAME, ACTION_S = "robot", 0.2  # the node's --performer, and how long each action takes here


class Performer:
    def __init__(self, node, facts):
        self.node, self.start_facts, self.facts = node, list(facts), set(facts)
        self.boot, self.born, self.beats = uuid.uuid4().hex[:8], time.monotonic(), 0
        self.current, self.done_ids = None, set()  # the action under way: (request, when it ends)
        base = f"/cogplan/performers/{NAME}"
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
        self.events = node.create_publisher(String, f"{base}/events", qos)
        self.heartbeat = node.create_publisher(String, f"{base}/heartbeat", 1)
        node.create_subscription(String, f"{base}/request", self.on_request, qos)
        node.create_timer(0.2, self.beat)  # the heartbeat: the node counts a performer silent for 1 s as lost
        node.create_timer(0.05, self.step)

    def clock(self):
        return round(time.monotonic() - self.born, 3)

    def send(self, publisher, **fields):
        publisher.publish(String(data=json.dumps({"boot": self.boot, "clock": self.clock(), **fields})))

    def beat(self):
        self.beats += 1
        busy = self.current[0]["id"] if self.current else None
        self.send(self.heartbeat, protocol="cogplan.performer/1", performer=NAME, seq=self.beats, busy=busy)

    def answer(self, request, kind, **fields):
        self.send(self.events, id=request["id"], type=kind, facts=sorted(self.facts), **fields)

    def on_request(self, message):
        request = json.loads(message.data)
        kind, call = request.get("type"), request.get("id")
        if kind == "ping":
            self.send(self.events, id=call, type="pong")
        elif kind == "perceive":
            self.answer(request, "facts")
        elif kind == "cancel" and self.current and self.current[0]["id"] == call:
            self.answer(self.current[0], "result", status="cancelled", feedback="cancelled")
            self.current = None
        elif call in self.done_ids:  # the node sends a request again until it hears of it: do it once
            return
        elif kind == "reset":
            self.done_ids.add(call)
            self.facts, self.current = set(self.start_facts), None
            self.answer(request, "reset", status="succeeded", feedback="back to the start")
        elif kind == "perform":
            self.done_ids.add(call)
            if self.current:
                self.answer(request, "result", status="failed", feedback=f"busy with {self.current[0]['id']}")
                return
            self.current = (request, time.monotonic() + ACTION_S)
            self.send(self.events, id=call, type="accepted")
            self.send(self.events, id=call, type="progress", feedback=f"doing {request['action']}")

    def step(self):
        if not self.current or time.monotonic() < self.current[1]:
            return
        request, self.current = self.current[0], None
        self.facts = (self.facts - set(request["delete"])) | set(request["add"])
        self.answer(request, "result", status="succeeded", feedback=f"did {request['action']}")


def main():
    rclpy.init()
    node = rclpy.create_node(f"performer_{NAME}")
    with open(sys.argv[1]) as handle:
        Performer(node, json.load(handle)["facts"])
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
