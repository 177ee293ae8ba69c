"""The item catalog, domains/household/items.toml: a body of a known shape for every ALFRED item
type and every noun of generated homes, sized to the gripper, the drawer and the vessels."""

from __future__ import annotations

import math
import tomllib

from cogplan.world.generate import _ITEMS, _VESSELS
from cogplan.world.scene import domains_root

HOUSEHOLD = domains_root() / "household"
CATALOG = tomllib.loads((HOUSEHOLD / "items.toml").read_text())
ALFRED_TYPES = tomllib.loads((HOUSEHOLD / "alfred.toml").read_text())["types"]
SIZE_LENGTHS = {"box": 3, "cylinder": 2, "bowl": 2, "sphere": 1}
FINGER_SPAN = 0.08  # both fingers open
BOWL_WALL = 0.008


def alfred_items() -> dict[str, str]:
    """ALFRED's item and vessel types, each with its household type."""
    return {name: t["type"] for name, t in ALFRED_TYPES.items() if t.get("type") in ("item", "vessel")}


def footprint(body) -> tuple[float, float]:
    """Narrowest and widest horizontal sides."""
    size = body["size"]
    if body["shape"] == "box":
        return min(size[:2]), max(size[:2])
    return 2 * size[0], 2 * size[0]


def every_body():
    for section in ("alfred", "nouns", "defaults"):
        for name, body in CATALOG[section].items():
            yield f"{section}.{name}", body


def test_every_alfred_item_type_has_a_body_of_a_known_shape():
    types = alfred_items()
    missing = sorted(set(types) - set(CATALOG["alfred"]))
    assert not missing, f"items.toml lacks [alfred.TYPE] for {missing}"
    assert not set(CATALOG["alfred"]) - set(types), "items.toml names types alfred.toml does not have"
    for name, body in every_body():
        assert body["shape"] in SIZE_LENGTHS, name
        assert len(body["size"]) == SIZE_LENGTHS[body["shape"]], name
        assert all(s > 0 for s in body["size"]) and body["mass"] > 0, name


def test_every_generated_noun_has_a_body_and_vessels_are_bowls():
    assert set(_ITEMS) <= set(CATALOG["nouns"])
    vessels = {f"alfred.{n}" for n, t in alfred_items().items() if t == "vessel"}
    vessels |= {f"nouns.{n}" for n in _VESSELS} | {"defaults.vessel"}
    for name, body in every_body():
        assert (body["shape"] == "bowl") == (name in vessels), name


def test_what_is_not_a_vessel_fits_between_the_fingers():
    for name, body in every_body():
        if body["shape"] != "bowl":
            narrow, _ = footprint(body)
            assert narrow <= FINGER_SPAN - 0.008, (name, narrow)  # clear of the pads on both sides
            assert body["size"][-1] >= 0.02 or body["shape"] == "sphere", name  # tall enough to pinch
            assert body["mass"] >= 0.1, name  # heavy enough not to tip when a finger lands off centre
            if body["size"][-1] <= 0.025:
                assert body["mass"] >= 0.15, name  # flat: heavy enough to fall off an opening finger


def test_what_alfred_puts_in_a_drawer_or_a_cabinet_fits_under_its_top():
    for kind in ("Drawer", "Cabinet"):
        for name in ALFRED_TYPES[kind]["takes"]:
            body = CATALOG["alfred"][name]
            height = 2 * body["size"][0] if body["shape"] == "sphere" else body["size"][-1]
            assert height <= 0.12, (kind, name, height)
            assert footprint(body)[1] <= 0.24, (kind, name)


def test_what_alfred_heats_fits_the_microwaves_cavity():
    for name in ALFRED_TYPES["Microwave"]["takes"]:
        assert footprint(CATALOG["alfred"][name])[1] <= 0.20, name


def test_a_generated_home_can_start_any_item_inside_any_of_its_vessels():
    vessels = [CATALOG["nouns"][n] for n in _VESSELS]
    room = min(v["size"][0] - BOWL_WALL for v in vessels)
    for noun in set(_ITEMS) - _VESSELS:
        body = CATALOG["nouns"][noun]
        size = body["size"]
        half_diagonal = math.hypot(*size[:2]) / 2 if body["shape"] == "box" else size[0]
        assert half_diagonal < room - 0.005, (noun, half_diagonal, room)
