"""Pictures of a run: frames from a fixed overview camera, saved as a GIF or a folder of PNGs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
from PIL import Image

from cogplan.backends.pybullet.params import RecordParams


def overview_image(client: int, params: RecordParams) -> np.ndarray:
    """An RGB image of the whole scene from the fixed overview camera (CPU renderer, works headless)."""
    width, height = params.size
    view = p.computeViewMatrix(params.eye, params.target, [0, 0, 1], physicsClientId=client)
    proj = p.computeProjectionMatrixFOV(params.fov, width / height, 0.1, 30.0, physicsClientId=client)
    _, _, rgb, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=client)
    return np.reshape(np.asarray(rgb, dtype=np.uint8), (height, width, 4))[:, :, :3]


class Recorder:
    """Takes a frame every `params.every_s` simulated seconds; `save()` writes them out."""

    def __init__(self, client: int, target: str | Path, params: RecordParams = RecordParams()):
        self.client = client
        self.target = Path(target)
        self.params = params
        self.frames: list[np.ndarray] = []
        self._next_at = 0.0

    def maybe_capture(self, sim_time: float) -> None:
        if sim_time + 1e-9 >= self._next_at:
            self.frames.append(overview_image(self.client, self.params))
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
