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


def in_sight(backend, item) -> bool:
    """Whether a straight line from the mast camera reaches the item before anything else."""
    c = backend.client
    lo, hi = (np.array(v) for v in p.getAABB(body_of(backend, item), physicsClientId=c))
    mid = (lo + hi) / 2
    points = [mid] + [np.array([x, y, hi[2] - 0.005]) for x in (lo[0] + 0.005, hi[0] - 0.005) for y in (lo[1] + 0.005, hi[1] - 0.005)]
    camera = backend.robot.camera_position()
    hits = p.rayTestBatch([camera] * len(points), [list(pt) for pt in points], physicsClientId=c)
    return any(hit[0] == body_of(backend, item) for hit in hits)


def lying_in(backend, item, container):
    """Touching the container, centre within its carcass, bottom on its interior's floor: read from
    the bodies, the interior box used only for the height of its floor."""
    from cogplan.backends.pybullet.world import interior_box_world, local_to_world

    c = backend.client
    furn = backend.world.furniture[container]
    lo, hi = p.getAABB(body_of(backend, item), physicsClientId=c)
    slo, shi = p.getAABB(furn.body, physicsClientId=c)
    pos, orn, box = interior_box_world(c, furn)
    floor = local_to_world(pos, orn, box.lo)[2]
    centre = (np.array(lo) + np.array(hi)) / 2
    touching = p.getContactPoints(body_of(backend, item), furn.body, physicsClientId=c)
    return (
        bool(touching)
        and abs(lo[2] - floor) < 0.01
        and slo[0] <= centre[0] <= shi[0]
        and slo[1] <= centre[1] <= shi[1]
    )
