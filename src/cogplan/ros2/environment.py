"""What ROS 2 reads from the environment when rclpy starts (the discovery range, the FastDDS profile), set first.

rmw and FastDDS read these variables once, as the first node starts, so `prepare` runs before
rclpy is imported. The discovery range is always cogplan's `--discovery` (localhost unless asked
for the subnet), so that a node is never reachable from other hosts by accident; a FastDDS profile
the user named is kept. `ROS_LOCALHOST_ONLY` is gone in Kilted (it is silently ignored): the range
is `ROS_AUTOMATIC_DISCOVERY_RANGE`.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
from importlib import resources
from pathlib import Path
from types import ModuleType

from cogplan.errors import BackendUnavailable, UsageError

DISCOVERY = {"localhost": "LOCALHOST", "subnet": "SUBNET"}  # --discovery: ROS_AUTOMATIC_DISCOVERY_RANGE
DEFAULT_DISCOVERY = "localhost"
INSTALL_HINT = "install cogplan's ROS 2 extra: pip install 'cogplan[ros2]'"


def fast_discovery_profile() -> Path:
    """The FastDDS profile shipped with cogplan: 0.5 s announcements, a 4 s lease, 100 ms writer heartbeats."""
    return Path(str(resources.files("cogplan.ros2") / "data" / "fastdds_fast_discovery.xml"))


def prepare(discovery: str = DEFAULT_DISCOVERY) -> dict[str, str]:
    """Set the discovery range and the FastDDS profile for this process and its children, before rclpy starts.

    `discovery` is localhost (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: peers on this host only) or
    subnet (SUBNET), whatever the variable said before. The profile is cogplan's unless the user
    names one. Returns what is in force.
    """
    if discovery not in DISCOVERY:
        raise UsageError(f"--discovery is one of {', '.join(DISCOVERY)}, not {discovery!r}", list(DISCOVERY))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = DISCOVERY[discovery]
    os.environ.setdefault("FASTDDS_DEFAULT_PROFILES_FILE", str(fast_discovery_profile()))
    return {key: os.environ[key] for key in ("ROS_AUTOMATIC_DISCOVERY_RANGE", "FASTDDS_DEFAULT_PROFILES_FILE")}


def domain_id() -> int:
    """The DDS domain this process joins (`ROS_DOMAIN_ID`, 0 when unset)."""
    text = os.environ.get("ROS_DOMAIN_ID", "").strip()
    if not text:
        return 0
    if not text.isdigit() or not 0 <= int(text) <= 232:
        raise UsageError(f"ROS_DOMAIN_ID is a whole number from 0 to 232, not {text!r}")
    return int(text)


def ros2_installed() -> bool:
    """Whether rclpy can be imported (without importing it)."""
    return importlib.util.find_spec("rclpy") is not None


def require(*names: str) -> tuple[ModuleType, ...]:
    """The ROS 2 modules named (rclpy's and the message packages'), or BackendUnavailable saying how to install them."""
    found = []
    for name in names:
        try:
            found.append(importlib.import_module(name))
        except ImportError as exc:
            raise BackendUnavailable(f"ROS 2's {name} is not installed here ({exc}): {INSTALL_HINT}") from None
    return tuple(found)
