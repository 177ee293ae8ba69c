"""Articulated furniture written as small URDF files: boxes on a fixed base, one moving link at most."""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

Rgba = tuple[float, float, float, float]


class BoxPart(NamedTuple):
    """A box of a link, centred at `center` in the link frame."""

    center: tuple[float, float, float]
    size: tuple[float, float, float]
    rgba: Rgba


@dataclass(frozen=True)
class MovingLink:
    """The one link that moves: a door on a revolute hinge or a drawer on a prismatic slide."""

    joint_type: str  # "revolute" or "prismatic"
    origin: tuple[float, float, float]  # joint frame in the base frame
    axis: tuple[float, float, float]
    limits: tuple[float, float]
    parts: tuple[BoxPart, ...]
    mass: float = 2.0


@dataclass(frozen=True)
class FurnitureModel:
    name: str
    base_parts: tuple[BoxPart, ...]
    moving: MovingLink | None = None


def _fmt(values) -> str:
    return " ".join(f"{v:.4f}" for v in values)


def _parts_xml(parts: tuple[BoxPart, ...], prefix: str) -> str:
    chunks = []
    for i, part in enumerate(parts):
        origin = f'<origin xyz="{_fmt(part.center)}" rpy="0 0 0"/>'
        geometry = f'<geometry><box size="{_fmt(part.size)}"/></geometry>'
        material = f'<material name="{prefix}{i}"><color rgba="{_fmt(part.rgba)}"/></material>'
        chunks.append(f"<visual>{origin}{geometry}{material}</visual><collision>{origin}{geometry}</collision>")
    return "".join(chunks)


def urdf_text(model: FurnitureModel) -> str:
    base = (
        f'<link name="base"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>'
        f"</inertial>{_parts_xml(model.base_parts, 'b')}</link>"
    )
    moving = ""
    if model.moving is not None:
        m = model.moving
        inertia = 0.05
        moving = (
            f'<link name="moving"><inertial><mass value="{m.mass}"/>'
            f'<inertia ixx="{inertia}" ixy="0" ixz="0" iyy="{inertia}" iyz="0" izz="{inertia}"/></inertial>'
            f"{_parts_xml(m.parts, 'm')}</link>"
            f'<joint name="moving_joint" type="{m.joint_type}"><parent link="base"/><child link="moving"/>'
            f'<origin xyz="{_fmt(m.origin)}" rpy="0 0 0"/><axis xyz="{_fmt(m.axis)}"/>'
            f'<limit lower="{m.limits[0]}" upper="{m.limits[1]}" effort="100" velocity="2"/>'
            f'<dynamics damping="2.0" friction="0.0"/></joint>'
        )
    return f'<?xml version="1.0"?><robot name="{model.name}">{base}{moving}</robot>'


def write_urdf(model: FurnitureModel, folder: Path | None = None) -> Path:
    """Write the model to a file PyBullet can load; the caller owns the folder."""
    folder = Path(folder or tempfile.mkdtemp(prefix="cogplan-urdf-"))
    path = folder / f"{model.name}.urdf"
    path.write_text(urdf_text(model))
    return path
