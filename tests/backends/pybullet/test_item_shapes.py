"""Stand-ins from the item catalog (domains/household/items.toml) that the robot really handles: a
laptop and a pillow made to fit the hand, a credit card flat enough to lie in a drawer, a plate that
carries an apple; judged on the simulation: heights, bounding boxes and finger contacts.
"""

from __future__ import annotations

import tomllib

import numpy as np
import pybullet as p
import pytest

from cogplan.backends.pybullet.items import COLOURS
from cogplan.world.scene import domains_root, scene_from_tables
from checks import body_of, finger_contacts, position, resting_on
from paths import PROJECT_ROOT

CATALOG = tomllib.loads((domains_root() / "household" / "items.toml").read_text())


def test_every_colour_the_catalog_names_is_known_to_the_simulation_or_to_the_catalog():
    for section in ("alfred", "nouns", "defaults"):
        for name, body in CATALOG[section].items():
            assert body["colour"] in COLOURS or body["colour"] in CATALOG["colours"], (section, name)


# --- physics ------------------------------------------------------------------------------------


@pytest.fixture
def stand_ins():
    """The item_shapes test scene, each item built with its ALFRED type's body from items.toml."""
    from cogplan.backends.pybullet import PyBulletBackend

    path = PROJECT_ROOT / "tests" / "data" / "scenes" / "item_shapes.toml"
    tables = tomllib.loads(path.read_text())
    for table in tables["items"].values():
        table.update(CATALOG["alfred"][table["alfred_type"]])
    sim = PyBulletBackend(scene_from_tables(path, tables), seed=0)
    yield sim
    sim.close()


def aabb(backend, name):
    lo, hi = p.getAABB(body_of(backend, name), physicsClientId=backend.client)
    return np.array(lo), np.array(hi)


def picked_up(backend, succeed, name, surface):
    """Pick the item up; check that it rose well clear of the surface, held by both fingers."""
    z0 = position(backend, name)[2]
    succeed(backend, "pick", name, surface)
    assert position(backend, name)[2] > z0 + 0.15, name
    assert all(n > 0 for n in finger_contacts(backend, name)), name


@pytest.mark.pybullet
@pytest.mark.parametrize("name", ["laptop", "pillow"])
def test_a_large_thing_made_to_fit_the_hand_goes_from_the_counter_to_the_table(stand_ins, succeed, name):
    height = aabb(stand_ins, name)[1][2] - aabb(stand_ins, name)[0][2]
    succeed(stand_ins, "navigate", "kitchen", "counter")
    picked_up(stand_ins, succeed, name, "counter")
    succeed(stand_ins, "navigate", "counter", "table")
    succeed(stand_ins, "place", name, "table")
    assert resting_on(stand_ins, name, "table")
    assert finger_contacts(stand_ins, name) == [0, 0]
    lo, hi = aabb(stand_ins, name)
    assert hi[2] - lo[2] == pytest.approx(height, abs=0.01)  # standing as it stood, not toppled


@pytest.mark.pybullet
def test_the_credit_card_lies_flat_on_the_drawers_floor(stand_ins, succeed):
    succeed(stand_ins, "navigate", "kitchen", "drawer")
    succeed(stand_ins, "open", "drawer")
    succeed(stand_ins, "navigate", "drawer", "counter")
    picked_up(stand_ins, succeed, "card", "counter")
    succeed(stand_ins, "navigate", "counter", "drawer")
    succeed(stand_ins, "put-in", "card", "drawer")
    c = stand_ins.client
    drawer = body_of(stand_ins, "drawer")
    box_lo, box_hi = (np.array(v) for v in p.getAABB(drawer, 0, physicsClientId=c))  # the sliding box
    lo, hi = aabb(stand_ins, "card")
    assert np.all(box_lo[:2] < lo[:2]) and np.all(hi[:2] < box_hi[:2]), (lo, hi, box_lo, box_hi)
    assert lo[2] - box_lo[2] < 0.02  # on the box's bottom board
    assert hi[2] - lo[2] < 0.03  # flat
    assert p.getClosestPoints(body_of(stand_ins, "card"), drawer, 0.003, linkIndexB=0, physicsClientId=c)  # on it
    assert finger_contacts(stand_ins, "card") == [0, 0]


@pytest.mark.pybullet
def test_the_plate_carries_the_apple_to_the_table(stand_ins, succeed):
    succeed(stand_ins, "navigate", "kitchen", "counter")
    succeed(stand_ins, "pick", "apple", "counter")
    succeed(stand_ins, "put-in-vessel", "apple", "plate", "counter")
    apple_z = position(stand_ins, "apple")[2]
    picked_up(stand_ins, succeed, "plate", "counter")
    assert position(stand_ins, "apple")[2] > apple_z + 0.15  # it rose in the plate
    assert finger_contacts(stand_ins, "apple") == [0, 0]  # carried by the plate, not the fingers
    succeed(stand_ins, "navigate", "counter", "table")
    succeed(stand_ins, "place", "plate", "table")
    assert resting_on(stand_ins, "plate", "table")
    apple_lo, apple_hi = aabb(stand_ins, "apple")
    plate_lo, plate_hi = aabb(stand_ins, "plate")
    assert np.all(plate_lo[:2] < apple_lo[:2]) and np.all(apple_hi[:2] < plate_hi[:2])
    assert apple_lo[2] < plate_hi[2]  # below the rim
    assert p.getClosestPoints(body_of(stand_ins, "apple"), body_of(stand_ins, "plate"), 0.003,
                              physicsClientId=stand_ins.client)  # lying on its bottom or against its wall
