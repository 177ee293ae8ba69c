"""rclpy in a cogplan process: SIGTERM and Ctrl-C handled by cogplan, one node spun by a multi-threaded executor
in a thread, and a stop in the order that leaves nothing behind.

rclpy's own signal handlers are off: they shut the context down under running callbacks, so the
last messages (a command's result) could not be published. cogplan's handler only sets `stopping`;
the process then ends its work, publishes what it owes, and calls `close()`.
"""

from __future__ import annotations

import signal
import sys
import threading
from typing import Any

from cogplan.ros2.environment import DEFAULT_DISCOVERY, domain_id, prepare, require

EXECUTOR_THREADS = 4  # commands, control services, the performer link, the typed action
# How long a thread holds the GIL before one waiting for it gets it (Python's default is 5 ms). The run (ticking
# a tree, stepping PyBullet) is Python that never blocks; rclpy's executor threads release and retake the GIL
# many times for each message, and on an idle machine each retaking waited out the interval: a command's round
# trip took 0.2-0.4 s instead of 16 ms, and a performer's heartbeat arrived 2 s late (BENCHMARKS.md, "ROS 2").
GIL_SWITCH_INTERVAL_S = 0.0001
SPIN_PERIOD_S = 0.1  # how long one spin waits for work; bounds how soon `close()` finds the spinning thread ended


class RosProcess:
    """This process's rclpy context, its one node and the executor spinning it."""

    def __init__(self, node_name: str, namespace: str = "", discovery: str = DEFAULT_DISCOVERY,
                 threads: int = EXECUTOR_THREADS) -> None:
        self.stopping = threading.Event()
        for sig in (signal.SIGTERM, signal.SIGINT):  # first: a signal during start-up is a stop, not a kill
            signal.signal(sig, lambda *_: self.stopping.set())
        sys.setswitchinterval(GIL_SWITCH_INTERVAL_S)
        self.environment = prepare(discovery)
        self.domain = domain_id()
        rclpy, executors, signals = require("rclpy", "rclpy.executors", "rclpy.signals")
        self._rclpy = rclpy
        rclpy.init(signal_handler_options=signals.SignalHandlerOptions.NO, domain_id=self.domain)
        self.node: Any = rclpy.create_node(node_name, namespace=namespace or None)
        self.executor = executors.MultiThreadedExecutor(num_threads=threads)
        self.executor.add_node(self.node)
        self._spinning: threading.Thread | None = None
        self._closing = threading.Event()

    @property
    def name(self) -> str:
        return self.node.get_fully_qualified_name()

    def spin_in_background(self) -> None:
        self._spinning = threading.Thread(target=self._spin, name="cogplan-ros2-executor", daemon=True)
        self._spinning.start()

    def _spin(self) -> None:
        """Spin until `close()` asks; the loop ends before the executor's pool is shut, never racing it."""
        from rclpy.executors import ExternalShutdownException

        try:
            while not self._closing.is_set() and self._rclpy.ok():
                self.executor.spin_once(timeout_sec=SPIN_PERIOD_S)
        except ExternalShutdownException:
            pass

    def wait(self) -> None:
        """Until SIGTERM or Ctrl-C."""
        while not self.stopping.wait(0.5):
            pass

    def flush(self, *publishers: Any, seconds: float = 2.0) -> None:
        """Wait until each reliable publisher's messages are acknowledged by their readers (or `seconds` pass)."""
        from rclpy.duration import Duration

        for publisher in publishers:
            try:
                publisher.wait_for_all_acked(Duration(seconds=seconds))
            except Exception:  # noqa: BLE001 - a publisher with no readers, or one already gone, owes nothing
                pass

    def close(self) -> None:
        """Stop spinning and join the spinning thread, then shut the executor, destroy the node and end rclpy.

        The order matters: shutting the executor while its thread still spins made that thread's next
        `submit` raise "cannot schedule new futures after shutdown" on stopping.
        """
        self._closing.set()
        if self._spinning is not None:
            self._spinning.join(timeout=5.0)
        self.executor.shutdown(timeout_sec=5.0)
        self.node.destroy_node()
        self._rclpy.try_shutdown()
