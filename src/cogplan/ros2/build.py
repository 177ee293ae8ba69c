"""Building the `cogplan_interfaces` package (the typed RunCommand action) into this Python environment, with cmake.

The ROS 2 wheels on PyPI hold the rosidl generators but no built action type that carries text,
so cogplan builds its own: the sources are package data (`data/cogplan_interfaces`), configured
and compiled with plain cmake and a C++ compiler, and installed into `sys.prefix`. That prefix's
`lib/` is already on the library path the wheels' bootstrapper sets, so nothing else is needed at
run time. A build is kept by a hash of its sources: an up-to-date one takes no time.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from importlib import resources
from pathlib import Path
from typing import Callable

from cogplan.errors import BackendUnavailable
from cogplan.ros2.environment import INSTALL_HINT, ros2_installed

PACKAGE = "cogplan_interfaces"
NEEDED = ("cmake", "c++")  # on PATH: cmake >= 3.20 and a C++ compiler (the generated type support is C and C++)


def interface_sources() -> Path:
    return Path(str(resources.files("cogplan.ros2") / "data" / PACKAGE))


def _digest(source: Path) -> str:
    files = sorted(path for path in source.rglob("*") if path.is_file())
    return hashlib.sha256(b"".join(path.relative_to(source).as_posix().encode() + path.read_bytes()
                                   for path in files)).hexdigest()[:16]


def build_interfaces(prefix: Path | None = None, force: bool = False,
                     say: Callable[[str], None] = lambda message: None) -> dict:
    """Build and install cogplan_interfaces into `prefix` (this environment's by default); what was done."""
    prefix = Path(prefix or sys.prefix).resolve()
    source = interface_sources()
    digest = _digest(source)
    stamp = prefix / "share" / PACKAGE / ".cogplan_build"
    if not force and stamp.exists() and stamp.read_text() == digest:
        say(f"{PACKAGE} is up to date in {prefix}")
        return {"package": PACKAGE, "prefix": str(prefix), "built": False, "seconds": 0.0}
    _check_tools()
    env = {**os.environ, "AMENT_PREFIX_PATH": sys.prefix,  # where cmake's ament index finds the type supports
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    started = time.monotonic()
    say(f"building {PACKAGE} into {prefix} (cmake; a minute or so)...")
    with tempfile.TemporaryDirectory(prefix="cogplan_interfaces_") as build:
        configure = ["cmake", "-S", str(source), "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                     f"-DCMAKE_PREFIX_PATH={sys.prefix}", f"-DCMAKE_INSTALL_PREFIX={prefix}",
                     f"-DPython3_EXECUTABLE={sys.executable}", "-DBUILD_TESTING=OFF"]
        for step in (configure, ["cmake", "--build", build, "-j", str(min(2, os.cpu_count() or 1))],
                     ["cmake", "--install", build]):
            done = subprocess.run(step, env=env, capture_output=True, text=True)
            if done.returncode != 0:
                tail = (done.stdout[-2000:] + done.stderr[-3000:]).strip()
                raise BackendUnavailable(f"building {PACKAGE} failed at `{' '.join(step[:3])}` "
                                         f"(status {done.returncode}):\n{tail}")
    stamp.parent.mkdir(parents=True, exist_ok=True)
    stamp.write_text(digest)
    _check_import()
    seconds = round(time.monotonic() - started, 1)
    say(f"built {PACKAGE} in {seconds} s; `cogplan ros2` now serves the RunCommand action")
    return {"package": PACKAGE, "prefix": str(prefix), "built": True, "seconds": seconds}


def _check_tools() -> None:
    if not ros2_installed():
        raise BackendUnavailable(f"building {PACKAGE} needs ROS 2's wheels: {INSTALL_HINT}")
    missing = [tool for tool in NEEDED if shutil.which(tool) is None]
    if missing:
        raise BackendUnavailable(f"building {PACKAGE} needs {' and '.join(missing)} on PATH "
                                 "(on Debian: apt-get install cmake g++)")
    try:
        import ament_package  # noqa: F401 - cmake's ament runs it
        import catkin_pkg  # noqa: F401
    except ImportError as exc:
        raise BackendUnavailable(f"building {PACKAGE} needs ROS 2's build wheels ({exc}): {INSTALL_HINT}") from None


def _check_import() -> None:
    """The package imports in a new interpreter (whose library path the bootstrapper sets afresh)."""
    done = subprocess.run([sys.executable, "-c", f"from {PACKAGE}.action import RunCommand"], capture_output=True,
                          text=True, env={k: v for k, v in os.environ.items() if k != "_ROS_WHEELS_BOOTSTRAP_COMPLETE"})
    if done.returncode != 0:
        raise BackendUnavailable(f"{PACKAGE} was built but does not import: {done.stderr.strip()[-1500:]}")
