"""The containers of other rooms, judged on the physics: doors swing, items lie inside, water runs;
and a potato is sliced on the counter they are filled from.

The scene (tests/data/scenes/containers.toml) stands each new model where a kitchen container
stands in kitchen.toml, and a bathtub with its faucet in the next room.
"""

from __future__ import annotations

import numpy as np
import pybullet as p
import pytest
from checks import finger_contacts, joint, lying_in, position

from cogplan.backends.pybullet.appliances import appliances_of
from cogplan.world import Atom

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

SCENE = "containers"  # tests/data/scenes/containers.toml


@pytest.fixture
def backend(scene_backend):
    return scene_backend


def door_reach(backend, name):
    """How far the door's bounding box reaches past its hinge's edge towards the opening's middle."""
    furn = backend.world.furniture[name]
    lo, hi = p.getAABB(furn.body, 0, physicsClientId=backend.client)
    sideways = [furn.to_local_xy(x, y)[1] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
    return max(sideways) + furn.width / 2


@pytest.mark.parametrize("container, items", [("cabinet", ["tomato", "spoon"]), ("safe", ["apple", "potato"])])
def test_a_hinged_door_opens_takes_items_and_shuts_on_them(backend, succeed, container, items):
    """Two items go in, the second beside the first."""
    assert joint(backend, container) < 0.03
    succeed(backend, "open", container)
    assert joint(backend, container) > 1.3  # radians
    assert door_reach(backend, container) < 0.03  # the open door keeps to its hinge's side of the opening
    for item in items:
        succeed(backend, "pick", item, "counter")
        succeed(backend, "put-in", item, container)
        assert lying_in(backend, item, container)
        assert finger_contacts(backend, item) == [0, 0]
    succeed(backend, "close", container)
    assert joint(backend, container) < 0.03
    assert all(lying_in(backend, item, container) for item in items)
    perceived = backend.perceive_state()
    assert all(Atom("in", (item, container)) in perceived for item in items)
    assert Atom("open", (container,)) not in perceived


def test_the_bin_and_the_toaster_take_an_item_in_and_give_it_back(backend, succeed):
    succeed(backend, "pick", "spoon", "counter")
    for container in ("bin", "toaster"):
        succeed(backend, "put-in", "spoon", container)
        assert lying_in(backend, "spoon", container), container
        assert Atom("in", ("spoon", container)) in backend.perceive_state()
        low = position(backend, "spoon")[2]
        succeed(backend, "take-out", "spoon", container)
        assert position(backend, "spoon")[2] > low + 0.05
        assert all(n > 0 for n in finger_contacts(backend, "spoon"))


def test_the_cup_is_rinsed_in_the_bathtub_and_taken_out(backend, succeed):
    state = appliances_of(backend.ctx)
    assert lying_in(backend, "cup", "tub") and state.items["cup"].dirt > 0.0
    succeed(backend, "rinse", "cup", "tub", "tap")
    sx, sy, reach = state.stream_footprint("tap")
    x, y, _ = position(backend, "cup")
    assert np.hypot(x - sx, y - sy) <= reach and lying_in(backend, "cup", "tub")
    assert state.items["cup"].dirt == 0.0 and not state.is_on("tap")
    succeed(backend, "take-out", "cup", "tub")
    assert all(n > 0 for n in finger_contacts(backend, "cup"))
    perceived = backend.perceive_state()
    assert Atom("clean", ("cup",)) in perceived and Atom("holding", ("cup",)) in perceived


def test_the_potato_is_sliced_on_the_counter(backend, succeed):
    c, counter = backend.client, backend.world.furniture["counter"]
    succeed(backend, "pick", "knife", "counter")
    succeed(backend, "slice", "potato", "counter", "knife")
    pieces = appliances_of(backend.ctx).items["potato"].pieces
    assert len(pieces) >= 2
    for piece in pieces:
        assert abs(p.getAABB(piece, physicsClientId=c)[0][2] - counter.shape.top) < 0.01  # on its stone top
        assert p.getContactPoints(piece, counter.body, physicsClientId=c)
    assert Atom("sliced", ("potato",)) in backend.perceive_state()
