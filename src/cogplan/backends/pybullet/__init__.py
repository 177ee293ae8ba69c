"""The PyBullet backend: a Franka Panda on a mobile base acting in a scene built from its file.

Only this package imports pybullet; cogplan reaches it through the backend registry, on demand,
and importing the package itself loads nothing until a name below is asked for (PEP 562).

    backend.py      PyBulletBackend: the Backend protocol; builds the world, runs skills by name
    registry.py     skill, perception-test and setup-hook tables, and their decorators
    skills/         one module per skill (or pair), each registering its programs
    manipulation.py approach, grasp, lift, set down: what the manipulation skills share
    motion.py       motion primitives: drive, go_to, lift, move_hand, move_joints, fingers
    grasp.py        the constraints standing in for a grip (items, handles)
    perception.py   the named perception tests and `perceive`
    context.py      SimContext: what skills, motion and perception share (a leaf)
    world.py, furniture.py, urdf.py, robot.py, navigation.py, placement.py: bodies, paths, spots
    furniture_models.py, appliance_models.py: the furniture of every room, on the kitchen's mechanisms
"""

from __future__ import annotations

from typing import Any

__all__ = ["PyBulletBackend", "render_scene_snapshot"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        from cogplan.backends.pybullet import backend

        return getattr(backend, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
