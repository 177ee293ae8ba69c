"""The household's physical catalogs: furniture models with their sizes, and the bodies of items.

A domain names them in its ``[layout]`` table (``furniture.toml``, ``items.toml``). A piece of
furniture's model and size, or an item's shape, size, mass and colour, are its scene table's
own keys, else its ALFRED type's entry, else its noun's, else the default for its domain type.
"""

from __future__ import annotations

import functools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from cogplan.errors import UsageError

@dataclass(frozen=True)
class Model:
    """A furniture model's defaults, in its own frame: x out of its front."""

    name: str
    size: tuple[float, float, float]  # depth, width, height
    approach: tuple[float, float]  # the base: metres in front of the front edge, and sideways
    clearance: float  # floor in front kept free for its door or drawer
    hinge_side: float = 0.0  # wall kept free beside its -y edge, where the base walks a hinged door round


@dataclass(frozen=True)
class Catalog:
    """The domain's physical catalogs: furniture models and the bodies of items."""

    models: Mapping[str, Model]
    furniture: Mapping[str, Mapping[str, Mapping[str, Any]]]  # "alfred" | "nouns" -> name -> {model, size}
    furniture_defaults: Mapping[str, str]
    items: Mapping[str, Mapping[str, Mapping[str, Any]]]  # "alfred" | "nouns" -> name -> {shape, size, ...}
    item_defaults: Mapping[str, Mapping[str, Any]]  # domain type -> body
    colours: Mapping[str, tuple[float, ...]] = field(default_factory=dict)  # colour name -> RGBA


def load_catalog(domain_dir: str | Path) -> Catalog:
    """The catalogs the domain's ``[layout]`` table names; a missing or malformed one is a UsageError."""
    domain_dir = Path(domain_dir)
    declaration = domain_dir / "domain.toml"
    stamps = tuple(p.stat().st_mtime if p.exists() else 0.0 for p in
                   (declaration, domain_dir / "furniture.toml", domain_dir / "items.toml"))
    return _load_catalog(str(domain_dir.resolve()), stamps)


@functools.lru_cache(maxsize=8)
def _load_catalog(domain_dir: str, _stamps: tuple) -> Catalog:
    folder = Path(domain_dir)
    names = _read(folder / "domain.toml").get("layout", {})
    if not names:
        raise UsageError(f"domain {folder.name!r} declares no physical catalogs ([layout] in its domain.toml), "
                         "so scenes without poses cannot be laid out")
    furniture = _read(folder / names.get("furniture", "furniture.toml"))
    items = _read(folder / names.get("items", "items.toml"))
    try:
        models = {
            name: Model(name, tuple(map(float, t["size"])), tuple(map(float, t.get("approach", (0.5, 0.0)))),
                        float(t.get("clearance", 0.0)), float(t.get("hinge_side", 0.0)))
            for name, t in furniture.get("models", {}).items()
        }
    except (KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"the furniture catalog of domain {folder.name!r} is malformed: {exc}") from exc
    return Catalog(
        models=models,
        furniture={k: furniture.get(k, {}) for k in ("alfred", "nouns")},
        furniture_defaults=furniture.get("defaults", {}),
        items={k: items.get(k, {}) for k in ("alfred", "nouns")},
        item_defaults=items.get("defaults", {}),
        colours={name: tuple(map(float, rgba)) for name, rgba in items.get("colours", {}).items()},
    )


def _read(path: Path) -> dict:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise UsageError(f"cannot read the physical catalog {path}: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"the physical catalog {path} is malformed: {exc}") from exc



@dataclass
class Piece:
    """A piece of furniture to stand against a wall, in its own frame."""

    name: str
    room: str
    model: str
    depth: float
    width: float
    height: float
    approach: tuple[float, float]
    clearance: float
    hinge_side: float = 0.0

    @property
    def reach(self) -> float:
        """Floor it needs in front of its front edge."""
        return max(self.clearance, self.approach[0] + 0.35)


FLOOR = "floor"  # the model of a room's floor: no body of its own, items lie on the room's floor


def _catalog_entry(table: Mapping[str, Any], catalog: Catalog) -> dict[str, Any]:
    entry = dict(catalog.furniture["nouns"].get(table.get("noun", ""), {}))
    entry.update(catalog.furniture["alfred"].get(table.get("alfred_type", ""), {}))
    return entry


def model_name(table: Mapping[str, Any], catalog: Catalog) -> str:
    """A piece's model: its own, its ALFRED type's, its noun's, else its domain type's default."""
    return table.get("model") or _catalog_entry(table, catalog).get("model") or _default_model(table, catalog)


def furniture_piece(name: str, table: Mapping[str, Any], catalog: Catalog) -> Piece:
    """The model and frame sizes of an unposed piece: its own keys, its ALFRED type's, its noun's, its type's."""
    entry = _catalog_entry(table, catalog)
    model_name_ = model_name(table, catalog)
    model = catalog.models.get(model_name_)
    if model is None:
        known = ", ".join(sorted(catalog.models))
        raise UsageError(f"furniture.{name}: no furniture model {model_name_!r} (known: {known})")
    size = tuple(map(float, table.get("size") or entry.get("size") or model.size))
    if len(size) != 3:
        raise UsageError(f"furniture.{name}: size must be [depth, width, height], got {list(size)}")
    approach = tuple(map(float, entry.get("approach", model.approach)))
    clearance = float(entry.get("clearance", model.clearance))
    return Piece(name, str(table.get("room", "")), model_name_, *size, approach, clearance, model.hinge_side)


def _default_model(table: Mapping[str, Any], catalog: Catalog) -> str:
    defaults = catalog.furniture_defaults
    kind = table.get("type", "surface")
    if kind == "container":
        for key, role in (("cools", "cooling_container"), ("heats", "heating_container"),
                          ("openable", "openable_container")):
            if table.get(key) and role in defaults:
                return defaults[role]
    if kind == "appliance" and table.get("switchable") and "switchable_appliance" in defaults:
        return defaults["switchable_appliance"]
    if kind in defaults:
        return defaults[kind]
    raise UsageError(f"the furniture catalog names no default model for a {kind!r}")


def item_body(name: str, table: Mapping[str, Any], catalog: Catalog) -> dict[str, Any]:
    """shape, size, mass and colour of an item: its own keys over its ALFRED type's, its noun's, its type's."""
    body = dict(catalog.item_defaults.get(table.get("type", "item"), catalog.item_defaults.get("item", {})))
    body.update(catalog.items["nouns"].get(table.get("noun", ""), {}))
    body.update(catalog.items["alfred"].get(table.get("alfred_type", ""), {}))
    body.update({k: table[k] for k in ("shape", "size", "mass", "colour") if k in table})
    if "shape" not in body or "size" not in body:
        raise UsageError(f"items.{name}: the item catalog gives it no shape and size")
    return body


def item_radius(body: Mapping[str, Any]) -> float:
    """Half the widest horizontal extent of an item's body."""
    size = body["size"]
    if body["shape"] in ("cylinder", "bowl", "sphere"):
        return float(size[0])
    return math.hypot(size[0], size[1]) / 2
