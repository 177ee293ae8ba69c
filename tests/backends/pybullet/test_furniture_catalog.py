"""domains/household/furniture.toml against what the physics builds: every model it names exists,
every ALFRED receptacle type has one, switchable types get a switch, and each model builds wider."""

from __future__ import annotations

import tomllib

import pybullet as p
import pytest

from cogplan.backends.pybullet import appliances  # noqa: F401  (registers every model)
from cogplan.backends.pybullet.appliance_models import fixtures_for
from cogplan.backends.pybullet.furniture import BUILDERS
from cogplan.backends.pybullet.urdf import write_urdf
from cogplan.world.scene import domains_root

pytestmark = pytest.mark.pybullet

HOUSEHOLD = domains_root() / "household"
CATALOG = tomllib.loads((HOUSEHOLD / "furniture.toml").read_text(encoding="utf-8"))
ALFRED = tomllib.loads((HOUSEHOLD / "alfred.toml").read_text(encoding="utf-8"))["types"]
RECEPTACLES = {name: t for name, t in ALFRED.items() if t["type"] in ("surface", "container", "appliance")}


def test_the_catalog_has_a_table_for_every_model_and_names_no_other():
    assert set(CATALOG["models"]) == set(BUILDERS)
    named = [e["model"] for section in ("alfred", "nouns") for e in CATALOG[section].values()]
    assert set(named) | set(CATALOG["defaults"].values()) <= set(BUILDERS) | {"floor"}  # floor: the room's plane


@pytest.mark.parametrize("alfred_type", sorted(RECEPTACLES))
def test_every_alfred_receptacle_is_built_as_a_model_of_its_kind(alfred_type):
    entry = CATALOG["alfred"][alfred_type]
    depth, width, height = entry.get("size", CATALOG["models"][entry["model"]]["size"])
    shape = BUILDERS[entry["model"]](alfred_type, depth, width, height)
    kind = RECEPTACLES[alfred_type]["type"]
    if kind == "container":
        assert shape.interior is not None
        assert (shape.model.moving is not None) == bool(RECEPTACLES[alfred_type].get("properties", {}).get("openable"))
    if RECEPTACLES[alfred_type].get("properties", {}).get("switchable"):
        assert fixtures_for(entry["model"], depth, width, height) is not None
    if kind == "surface":
        assert 0.45 <= shape.top <= 1.0  # within the arm's reach


@pytest.mark.parametrize("name", sorted(BUILDERS))
def test_every_model_loads_at_its_size_and_wider(name, tmp_path):
    """Wider as the layout makes a surface or container for what starts on or in it; a switch's
    column or pole keeps its own width."""
    depth, width, height = CATALOG["models"][name]["size"]
    stretches = fixtures_for(name, depth, width, height) is None
    client = p.connect(p.DIRECT)
    try:
        for i, w in enumerate((width, 1.8 * width)):
            shape = BUILDERS[name](f"{name}{i}", depth, w, height)  # PyBullet caches a URDF by its path
            body = p.loadURDF(str(write_urdf(shape.model, tmp_path)), useFixedBase=True, physicsClientId=client)
            lo, hi = p.getAABB(body, physicsClientId=client)
            assert hi[1] - lo[1] >= w - 0.01 or not stretches  # it takes the width it is given
            if shape.interior is not None:
                assert shape.interior.hi[1] - shape.interior.lo[1] > 0.2
    finally:
        p.disconnect(client)
