"""Pictures of a run: the fixed overview beside a close-up that follows each robot, saved as a GIF or PNGs."""

from __future__ import annotations

import io
import time
from dataclasses import replace
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import pybullet as p
from PIL import Image

from cogplan.backends.pybullet.params import RecordParams


def framed(params: RecordParams, rooms) -> RecordParams:
    """The overview camera aimed at the whole of `rooms` (name -> extent) from the south, looking down;
    the default camera's framing of the kitchen is the same rule's. A camera set by hand is kept."""
    default = RecordParams()
    if (params.eye, params.target) != (default.eye, default.target) or not rooms:
        return params
    xmin, ymin = min(r[0] for r in rooms.values()), min(r[1] for r in rooms.values())
    xmax, ymax = max(r[2] for r in rooms.values()), max(r[3] for r in rooms.values())
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    span = max(xmax - xmin, 1.6 * (ymax - ymin))
    eye = (round(cx, 3), round(cy - 0.42 * span, 3), round(0.74 * span, 3))
    return replace(params, eye=eye, target=(round(cx, 3), round(cy + 0.01 * span, 3), 0.0))


def overview_image(client: int, params: RecordParams) -> np.ndarray:
    """An RGB image of the whole scene from the fixed overview camera (CPU renderer, works headless)."""
    return _render(client, params.eye, params.target, params.fov, params.size)


def close_up_image(client: int, params: RecordParams, robot_xy: tuple[float, float],
                   size: tuple[int, int] | None = None) -> np.ndarray:
    """An RGB image looking at the robot from behind its front-left, close enough to see the gripper."""
    x, y = robot_xy
    target = (x, y, params.close_up_height)
    eye = tuple(t + o for t, o in zip(target, params.close_up_offset))
    return _render(client, eye, target, params.close_up_fov, size or params.size)


def _render(client: int, eye, target, fov: float, size: tuple[int, int]) -> np.ndarray:
    width, height = size
    view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(fov, width / height, 0.1, 200.0, physicsClientId=client)
    _, _, rgb, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    return np.reshape(np.asarray(rgb, dtype=np.uint8), (height, width, 4))[:, :, :3]


def camera_frame(client: int, params: RecordParams,
                 follow: Callable[[], Sequence[tuple[float, float]]] | None = None) -> np.ndarray:
    """The overview, with a close-up of each robot `follow` gives the place of beside it: one robot's at
    the overview's size, several robots' in a column as tall as the overview, the first robot's on top."""
    frame = overview_image(client, params)
    places = list(follow()) if follow is not None else []
    if not places:
        return frame
    width, height = params.size
    count = len(places)
    size = (max(1, width // count), max(1, height // count))
    column = np.concatenate([close_up_image(client, params, place, size) for place in places], axis=0)
    if column.shape[0] < height:  # the rows' rounding: pad the column to the overview's height
        column = np.pad(column, ((0, height - column.shape[0]), (0, 0), (0, 0)))
    return np.concatenate([frame, column], axis=1)


def jpeg_bytes(frame: np.ndarray, quality: int = 75) -> bytes:
    buffer = io.BytesIO()
    Image.fromarray(frame).save(buffer, format="JPEG", quality=quality)
    return buffer.getvalue()


class LiveCamera:
    """Hands a JPEG frame to `show(jpeg, sim_time)` every `every_s` seconds of the wall clock while
    the simulation steps and someone is `wanted` to watch, for a live view (a recording's frames go by
    simulated time instead)."""

    def __init__(self, client: int, params: RecordParams, follow, show: Callable[[bytes, float], None],
                 every_s: float = 0.3, wanted: Callable[[], bool] = lambda: True):
        self.client, self.params, self.follow, self.show, self.every_s = client, params, follow, show, every_s
        self.wanted = wanted
        self._next_at = 0.0

    def maybe_show(self, sim_time: float) -> None:
        started = time.monotonic()
        if started >= self._next_at and self.wanted():
            jpeg = jpeg_bytes(camera_frame(self.client, self.params, self.follow))
            # A frame takes ~0.1 s to render: never spend more than about half the wall time on pictures.
            self._next_at = max(started + self.every_s, 2 * time.monotonic() - started)
            self.show(jpeg, sim_time)


class Recorder:
    """Takes a frame every `params.every_s` simulated seconds; `save()` writes them out.

    With `follow` (a function giving each robot's floor position) each frame shows the
    overview on the left and a close-up of each robot on the right.
    """

    def __init__(
        self,
        client: int,
        target: str | Path,
        params: RecordParams = RecordParams(),
        follow: Callable[[], Sequence[tuple[float, float]]] | None = None,
    ):
        self.client = client
        self.target = Path(target)
        self.params = params
        self.follow = follow
        self.frames: list[np.ndarray] = []
        self._next_at = 0.0

    def maybe_capture(self, sim_time: float) -> None:
        if sim_time + 1e-9 >= self._next_at:
            self.frames.append(camera_frame(self.client, self.params, self.follow))
            self._next_at = sim_time + self.params.every_s

    def save(self) -> Path | None:
        if not self.frames:
            return None
        if self.target.suffix.lower() == ".gif":
            self.target.parent.mkdir(parents=True, exist_ok=True)
            images = [Image.fromarray(frame) for frame in self.frames]
            duration = int(self.params.every_s * 1000)
            images[0].save(self.target, save_all=True, append_images=images[1:], duration=duration, loop=0)
            return self.target
        self.target.mkdir(parents=True, exist_ok=True)
        for i, frame in enumerate(self.frames):
            Image.fromarray(frame).save(self.target / f"frame_{i:05d}.png")
        return self.target
