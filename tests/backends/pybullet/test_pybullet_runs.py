"""Whole runs: determinism for a seed, recordings, the scene snapshot, clean standard output."""

from __future__ import annotations

import sys

import numpy as np
import pybullet as p
import pytest
from PIL import Image

from cogplan.backends.pybullet import PyBulletBackend, render_scene_snapshot
from cogplan.backends.pybullet.params import RecordParams

pytestmark = pytest.mark.pybullet
SPARSE = RecordParams(every_s=0.5)  # fewer frames: rendering them is most of a recorded run's time


def final_poses(backend):
    c = backend.client
    poses = {n: p.getBasePositionAndOrientation(i.body, physicsClientId=c) for n, i in backend.world.items.items()}
    poses["robot"] = p.getBasePositionAndOrientation(backend.robot.body, physicsClientId=c)
    return {name: np.concatenate([pos, orn]) for name, (pos, orn) in poses.items()}


def pick_cup(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    return final_poses(backend)


def test_same_seed_same_final_poses(make_backend, succeed):
    first = pick_cup(make_backend(seed=3), succeed)
    second = pick_cup(make_backend(seed=3), succeed)
    for name in first:
        np.testing.assert_allclose(first[name], second[name], atol=1e-9, err_msg=name)


def test_other_seed_other_start(make_backend):
    a, b = final_poses(make_backend(seed=1)), final_poses(make_backend(seed=2))
    assert not np.allclose(a["red_cup"], b["red_cup"], atol=1e-6)


def test_recording_writes_a_gif_whose_frames_differ(kitchen, tmp_path, succeed):
    target = tmp_path / "run.gif"
    backend = PyBulletBackend(kitchen, record=target, record_params=SPARSE)
    try:
        succeed(backend, "navigate", "kitchen", "table")
    finally:
        backend.close()
    assert backend.recording_path == target and target.is_file()
    with Image.open(target) as gif:
        assert gif.n_frames >= 5
        frames = []
        for i in (0, gif.n_frames - 1):
            gif.seek(i)
            frames.append(np.asarray(gif.convert("RGB"), dtype=int))
    assert frames[0].shape == (240, 640, 3)  # the overview beside the close-up
    assert np.abs(frames[0] - frames[1]).sum() > 0


def test_recording_into_a_folder_writes_png_frames(kitchen, tmp_path, succeed):
    backend = PyBulletBackend(kitchen, record=tmp_path / "frames", record_params=SPARSE)
    try:
        succeed(backend, "navigate", "kitchen", "counter")
    finally:
        backend.close()
    assert len(list((tmp_path / "frames").glob("frame_*.png"))) >= 5


def test_scene_snapshot_is_a_png(kitchen, tmp_path):
    path = render_scene_snapshot(kitchen, tmp_path / "kitchen.png")
    with Image.open(path) as image:
        assert image.format == "PNG"
        pixels = np.asarray(image.convert("RGB"))
    assert pixels.std() > 10  # a picture, not a blank


def test_time_is_counted(backend, succeed):
    sim, wall = backend.sim_time_s, backend.wall_time_s
    succeed(backend, "navigate", "kitchen", "living_room")
    assert backend.sim_time_s > sim + 1.0
    assert backend.wall_time_s > wall


def test_nothing_reaches_standard_output(kitchen, capfd, succeed):
    backend = PyBulletBackend(kitchen)
    succeed(backend, "pick", "red_cup", "counter")
    backend.perceive_state()
    backend.close()
    assert capfd.readouterr().out == ""


def test_registry_builds_it(kitchen):
    from cogplan.backends import create_backend

    backend = create_backend("pybullet", kitchen, seed=0)
    try:
        assert backend.name == "pybullet"
    finally:
        backend.close()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="X11 displays are a Linux matter")
def test_gui_without_a_display_is_refused_with_a_message(kitchen, monkeypatch):
    from cogplan.errors import BackendUnavailable

    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.raises(BackendUnavailable, match="without --gui"):
        PyBulletBackend(kitchen, gui=True)
