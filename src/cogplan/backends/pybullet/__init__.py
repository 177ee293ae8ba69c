"""The PyBullet backend: a Franka Panda on a mobile base acting in a scene built from its file.

Only this package imports pybullet; cogplan reaches it through the backend registry, on demand.
"""

from cogplan.backends.pybullet.backend import PyBulletBackend, render_scene_snapshot

__all__ = ["PyBulletBackend", "render_scene_snapshot"]
