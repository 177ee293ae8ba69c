"""The live view's camera: JPEG frames while the simulation steps and someone watches, showing the robot move."""

from __future__ import annotations

import io
import time

import numpy as np
import pytest
from PIL import Image

pytestmark = pytest.mark.pybullet


def _picture(jpeg: bytes) -> np.ndarray:
    image = Image.open(io.BytesIO(jpeg))
    assert image.format == "JPEG"
    return np.asarray(image.convert("RGB"), dtype=np.int16)


def test_a_frame_comes_each_time_the_wall_clock_passes_its_interval(backend):
    frames: list[tuple[bytes, float]] = []
    backend.watch_camera(lambda jpeg, t: frames.append((jpeg, t)), every_s=0.05)
    for _ in range(3):
        started = time.monotonic()
        backend.advance(1)  # renders a frame when one is due
        took = time.monotonic() - started
        # Past the interval and twice what that frame took to render, however loaded the machine:
        # the next step is due a frame.
        time.sleep(0.05 + 2 * took)
    assert len(frames) == 3
    times = [t for _, t in frames]
    assert times == sorted(times) and times[-1] > times[0]  # taken as simulated time went on
    picture = _picture(frames[0][0])
    assert picture.shape[1] == 2 * picture.shape[0] * 4 // 3  # the overview beside the close-up, each 4:3


def test_the_camera_shows_the_robot_move(backend, succeed):
    before = _picture(backend.camera_jpeg())
    succeed(backend, "navigate", "kitchen", "counter")
    after = _picture(backend.camera_jpeg())
    assert before.shape == after.shape
    assert np.abs(before - after).mean() > 1.0  # the robot is elsewhere in the picture


def test_no_frame_is_rendered_while_nobody_watches(backend):
    frames = []
    watching = {"now": False}
    backend.watch_camera(lambda jpeg, t: frames.append(t), every_s=0.0, wanted=lambda: watching["now"])
    backend.advance(120)
    assert frames == []
    watching["now"] = True
    backend.advance(5)
    assert len(frames) >= 1


def test_with_two_robots_the_camera_shows_a_close_up_of_each(kitchen, succeed):
    """The column beside the overview holds robot1's close-up above robot2's; robot2 driving off changes its
    own close-up, not robot1's."""
    from dataclasses import replace

    from cogplan.backends.pybullet import PyBulletBackend
    from cogplan.world.robots import with_robots

    two = with_robots(replace(kitchen, layout={**kitchen.layout, "robots": [{"at": "living_room"}]}), 2)
    sim = PyBulletBackend(two, seed=1)
    try:
        before = _picture(sim.camera_jpeg())
        succeed(sim, "navigate", "robot2", "living_room", "kitchen")
        after = _picture(sim.camera_jpeg())
    finally:
        sim.close()
    height, width = before.shape[:2]
    overview = height * 4 // 3
    assert width == overview + overview // 2  # the overview, then a column of two close-ups at half size
    top, bottom = slice(0, height // 2), slice(height // 2, height)
    column = slice(overview, width)
    assert np.abs(before[bottom, column] - after[bottom, column]).mean() > 1.0, "robot2's close-up followed it"
    assert np.abs(before[top, column] - after[top, column]).mean() < np.abs(
        before[bottom, column] - after[bottom, column]).mean(), "robot1, standing still, is seen as before"
