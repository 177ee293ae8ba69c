"""What the PyBullet tests read straight from the simulation, without the backend's perception."""

from __future__ import annotations

import numpy as np
import pybullet as p

from cogplan.backends.pybullet.robot import FINGERS


def body_of(backend, name):
    if name in backend.world.items:
        return backend.world.items[name].body
    return backend.world.furniture[name].body


def position(backend, name):
    return np.array(p.getBasePositionAndOrientation(body_of(backend, name), physicsClientId=backend.client)[0])


def finger_contacts(backend, item):
    c, robot, body = backend.client, backend.robot.body, body_of(backend, item)
    return [len(p.getContactPoints(robot, body, linkIndexA=f, physicsClientId=c)) for f in FINGERS]


def joint(backend, furniture):
    return p.getJointState(body_of(backend, furniture), 0, physicsClientId=backend.client)[0]


def resting_on(backend, item, surface):
    """Touching the surface, bottom at its top, centre over it: checked without the backend's perception."""
    c = backend.client
    lo, hi = p.getAABB(body_of(backend, item), physicsClientId=c)
    slo, shi = p.getAABB(body_of(backend, surface), physicsClientId=c)
    touching = p.getContactPoints(body_of(backend, item), body_of(backend, surface), physicsClientId=c)
    centre = (np.array(lo) + np.array(hi)) / 2
    top = backend.world.furniture[surface].shape.top
    return (
        bool(touching)
        and abs(lo[2] - top) < 0.01
        and slo[0] <= centre[0] <= shi[0]
        and slo[1] <= centre[1] <= shi[1]
    )
