"""Items as bodies: their shapes (a bowl a ring of wall boxes round a bottom), colours and friction, and the record
skills keep of each (`ItemBody`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import pybullet as p

COLOURS = {
    "red": (0.85, 0.12, 0.10, 1.0),
    "blue": (0.15, 0.30, 0.85, 1.0),
    "white": (0.95, 0.95, 0.95, 1.0),
    "green": (0.30, 0.75, 0.20, 1.0),
    "yellow": (0.95, 0.85, 0.15, 1.0),
    "silver": (0.78, 0.78, 0.82, 1.0),
    "orange": (0.95, 0.50, 0.10, 1.0),
    "black": (0.12, 0.12, 0.13, 1.0),
}
ITEM_FRICTION = 1.0


@dataclass(frozen=True)
class Hollow:
    """A vessel's inside, in the item's frame (origin at its centre): a cylinder above its bottom."""

    radius: float  # inner radius of the wall
    bottom: float  # z of the inner bottom
    rim: float  # z of the wall's top
    wall: float  # thickness of the wall
    segments: int  # flat pieces of the wall, the first centred on the item's +x axis


@dataclass(frozen=True)
class ItemBody:
    name: str
    body: int
    shape: str  # box, cylinder, sphere, bowl
    extents: tuple[float, float, float]  # full size along the item's own axes
    hollow: Hollow | None = None  # what a bowl holds

    @property
    def height(self) -> float:
        return self.extents[2]


def item_extents(props: Mapping[str, Any]) -> tuple[float, float, float]:
    size = props["size"]
    if props["shape"] in ("cylinder", "bowl"):
        return (2 * size[0], 2 * size[0], size[1])
    if props["shape"] == "sphere":
        return (2 * size[0],) * 3
    return tuple(size)


BOWL_WALL = 0.008
BOWL_BOTTOM = 0.012
BOWL_SEGMENTS = 12  # pybullet 3.2.7 crashes on visual shape arrays of more than 16 colours


def _bowl_shapes(client: int, radius: float, height: float, rgba) -> tuple[int, int, Hollow]:
    """A bottom disc and a ring of wall boxes, one compound body: it holds what is put in it."""
    n = BOWL_SEGMENTS
    t, b = BOWL_WALL, BOWL_BOTTOM
    wall_h = height - b
    ring = radius - t / 2
    length = 2 * radius * math.tan(math.pi / n) + 0.002
    types = [p.GEOM_CYLINDER] + [p.GEOM_BOX] * n
    half = [[0, 0, 0]] + [[t / 2, length / 2, wall_h / 2]] * n
    positions = [[0, 0, -height / 2 + b / 2]]
    orientations = [[0, 0, 0, 1]]
    for i in range(n):
        a = 2 * math.pi * i / n
        positions.append([ring * math.cos(a), ring * math.sin(a), -height / 2 + b + wall_h / 2])
        orientations.append(p.getQuaternionFromEuler([0, 0, a]))
    radii = [radius - t / 2] + [0.0] * n
    lengths = [b] + [0.0] * n
    collision = p.createCollisionShapeArray(
        types, radii=radii, halfExtents=half, lengths=lengths, collisionFramePositions=positions,
        collisionFrameOrientations=orientations, physicsClientId=client,
    )
    visual = p.createVisualShapeArray(
        types, radii=radii, halfExtents=half, lengths=lengths, rgbaColors=[rgba] * (n + 1),
        visualFramePositions=positions, visualFrameOrientations=orientations, physicsClientId=client,
    )
    return collision, visual, Hollow(radius - t, -height / 2 + b, height / 2, t, n)


def build_item(client: int, name: str, props: Mapping[str, Any], position, yaw: float,
                colours: Mapping[str, Any] = COLOURS) -> ItemBody:
    kind = props["shape"]
    size = props["size"]
    rgba = colours.get(props.get("colour", ""), (0.6, 0.6, 0.6, 1.0))
    hollow = None
    if kind == "bowl":
        collision, visual, hollow = _bowl_shapes(client, size[0], size[1], rgba)
    elif kind == "cylinder":
        collision = p.createCollisionShape(p.GEOM_CYLINDER, radius=size[0], height=size[1], physicsClientId=client)
        visual = p.createVisualShape(
            p.GEOM_CYLINDER, radius=size[0], length=size[1], rgbaColor=rgba, physicsClientId=client
        )
    elif kind == "sphere":
        collision = p.createCollisionShape(p.GEOM_SPHERE, radius=size[0], physicsClientId=client)
        visual = p.createVisualShape(p.GEOM_SPHERE, radius=size[0], rgbaColor=rgba, physicsClientId=client)
    else:
        half = [s / 2 for s in size]
        collision = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    body = p.createMultiBody(
        props.get("mass", 0.1), collision, visual, list(position), p.getQuaternionFromEuler([0, 0, yaw]),
        physicsClientId=client,
    )
    p.changeDynamics(
        body, -1, lateralFriction=ITEM_FRICTION, spinningFriction=0.002, rollingFriction=0.0005,
        physicsClientId=client,
    )
    return ItemBody(name, body, kind, item_extents(props), hollow)
