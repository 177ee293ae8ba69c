"""Generated household scenes of any size: the kitchen's objects, then more rooms, furniture and items.

`generate_scene_tables(n, seed)` gives the tables of a scene file with `n` objects in all (rooms,
furniture, items and the operator's spot). The kitchen scene's objects come first, under their
own names, so the commands said in the kitchen ("put the red cup on the table") mean the same
in every generated scene; below the kitchen's size its rooms and furniture are kept and its
items cut short. The rest is drawn with `random.Random(seed)`: rooms, each with a floor and
surfaces, containers (some with a door, a freezer that cools, a basin with a tap), switchable
appliances, and items with a noun and a colour on or in them, a few inside vessels. No
generated object shares a kitchen object's noun and colour, so no kitchen phrase becomes
ambiguous. Generated scenes give no poses: the physics lays them out (world/layout.py); they
declare ``backend = "symbolic"``, the faster, as the backend `cogplan run` uses unless told.
"""

from __future__ import annotations

import json
import random
import re
import tomllib
from pathlib import Path
from typing import Any, Mapping

from cogplan.world.scene import resolve_scene_path

BASE_SCENE = "kitchen"
# Poses are left out, for the layout to give (world/layout.py); an item's body (shape, size, mass) and a piece's
# model are the kitchen's own. A piece's size is in the kitchen's axes, so it goes with its pose.
_POSE_KEYS = {"items": frozenset({"at"}),
              "furniture": frozenset({"position", "size", "approach"}),
              "rooms": frozenset({"extent", "waypoint"}), "locations": frozenset({"waypoint"})}
# Kitchen objects that stay even in the smallest scene, so its example commands still plan.
_CORE = ("kitchen", "living_room", "user", "table", "counter", "kitchen_floor", "red_cup")

_ROOMS = ("bedroom", "bathroom", "study", "hallway", "dining_room", "garage", "laundry", "pantry", "nursery",
          "office", "guest_room", "playroom", "attic", "basement", "porch", "workshop")
# (noun, household type, keys) per kind of furniture a generated room may hold.
_SURFACES = ("nightstand", "dresser", "bench", "stool", "windowsill", "ottoman", "sideboard", "workbench", "cart")
_CONTAINERS = (("cupboard", {"openable": True}), ("wardrobe", {"openable": True}), ("chest", {"openable": True}),
               ("crate", {"openable": True}), ("basket", {}), ("bin", {}), ("hamper", {}), ("tub", {}))
_APPLIANCES = ("fan", "radio", "heater", "television", "kettle")
_ITEMS = ("plate", "jar", "vase", "towel", "sock", "shirt", "remote", "phone", "key", "candle", "pillow", "comb",
          "brush", "bottle", "soap", "hat", "shoe", "glove", "scarf", "watch", "wallet", "battery", "hammer",
          "marker", "pencil", "stapler", "banana", "potato", "bread", "lemon", "carrot", "onion")
_VESSELS = frozenset({"plate", "jar", "vase"})
_SLICEABLE = frozenset({"banana", "potato", "bread", "lemon", "carrot", "onion"})
_COLOURS = ("red", "blue", "green", "yellow", "white", "black", "grey", "brown", "pink", "purple")
_FOOD_COLOURS = {"banana": ("yellow", "green"), "potato": ("brown", "red"), "bread": ("brown", "white"),
                 "lemon": ("yellow", "green"), "carrot": ("orange",), "onion": ("white", "red", "brown")}


def generate_scene_tables(objects: int, seed: int = 0) -> dict:
    """The tables of a scene file with `objects` objects in all (see the module docstring)."""
    base = tomllib.loads(resolve_scene_path(BASE_SCENE).read_text())
    rng = random.Random(seed)
    tables = {
        "name": f"generated-{objects}-seed{seed}",
        "domain": base.get("domain", "household"),
        "backend": "symbolic",
        "description": f"The kitchen and living room, and rooms made up to {objects} objects (seed {seed}); "
                       "laid out automatically for the physics",
        "synonyms": dict(base.get("synonyms", {})),
        "rooms": {}, "locations": {}, "furniture": {}, "items": {},
    }
    for section in ("rooms", "locations", "furniture", "items"):
        for name, table in base.get(section, {}).items():
            tables[section][name] = {k: v for k, v in table.items() if k not in _POSE_KEYS[section]}
    facts = list(base.get("state", {}).get("facts", ()))
    fixed = sum(len(tables[s]) for s in ("rooms", "locations", "furniture"))
    if objects < len(_CORE):
        raise ValueError(f"a generated scene needs at least {len(_CORE)} objects, the kitchen's core")
    if objects < fixed + len(tables["items"]):
        _cut_kitchen(tables, facts, objects)
    else:
        _add_rooms(tables, facts, objects - fixed - len(tables["items"]), rng)
    tables["state"] = {"facts": facts}
    return tables


def _cut_kitchen(tables: dict, facts: list[str], objects: int) -> None:
    """Keep the core, then the kitchen's other objects in file order, up to `objects`; drop facts on the rest."""
    order = [*_CORE] + [n for s in ("rooms", "locations", "furniture", "items") for n in tables[s] if n not in _CORE]
    kept = set(order[:objects])
    for section in ("rooms", "locations", "furniture", "items"):
        tables[section] = {n: t for n, t in tables[section].items() if n in kept}
    for table in tables["furniture"].values():
        if table.get("faucet_of") not in (None, *kept):
            del table["faucet_of"]
    facts[:] = [f for f in facts if all(arg in kept for arg in _args(f))]


def _args(fact: str) -> list[str]:
    return fact.strip("()").replace("not (", "").split()[1:]


def _add_rooms(tables: dict, facts: list[str], extra: int, rng: random.Random) -> None:
    """Rooms of about six pieces of furniture and a dozen items each, until `extra` objects are added."""
    taken = {(t.get("colour"), t.get("noun")) for t in tables["items"].values()}
    supports = [n for n, t in tables["furniture"].items() if t["type"] in ("surface", "container")]
    room_count = max(1, round(extra / 20)) if extra >= 8 else 0
    for index in range(room_count):
        if extra < 3:
            break
        room = _ROOMS[index % len(_ROOMS)] + (f"_{index // len(_ROOMS) + 1}" if index >= len(_ROOMS) else "")
        words = room.replace("_", " ")
        tables["rooms"][room] = {"names": [words]}
        furniture = _furniture_for(room, words, min(6, extra - 2), rng)
        tables["furniture"].update(furniture)
        extra -= 1 + len(furniture)
        for name, table in furniture.items():
            if table["type"] == "container" and not table.get("openable"):
                facts.append(f"(open {name})")
            elif table.get("openable") and rng.random() < 0.25:
                facts.append(f"(open {name})")
            if table["type"] in ("surface", "container"):
                supports.append(name)
    vessels: list[str] = []
    for number in range(extra):
        noun = rng.choice(_ITEMS)
        colours = _FOOD_COLOURS.get(noun, _COLOURS)
        colour = rng.choice(colours)
        if (colour, noun) in taken:
            colour = next((c for c in colours if (c, noun) not in taken), colour)
        name = _fresh(f"{colour}_{noun}", tables["items"])
        table: dict[str, Any] = {"type": "vessel" if noun in _VESSELS else "item", "noun": noun, "colour": colour}
        if noun in _SLICEABLE:
            table["sliceable"] = True
        if noun == "towel":
            table["wipes"] = True
        tables["items"][name] = table
        taken.add((colour, noun))
        if vessels and rng.random() < 0.1:
            vessel = rng.choice(vessels)
            facts.append(f"(in {name} {vessel})")
        else:
            support = rng.choice(supports)
            kind = tables["furniture"][support]["type"]
            facts.append(f"({'on' if kind == 'surface' else 'in'} {name} {support})")
            if table["type"] == "vessel" and kind == "surface":
                vessels.append(name)  # things can be put in a vessel that stands on a surface
        if rng.random() < 0.8:
            facts.append(f"(clean {name})")


def _furniture_for(room: str, words: str, count: int, rng: random.Random) -> dict[str, dict]:
    """A room's floor and `count - 1` more pieces: surfaces, containers, now and then an appliance."""
    pieces = {f"{room}_floor": {"type": "surface", "noun": "floor", "names": [f"{words} floor"], "room": room}}
    for _ in range(count - 1):
        roll = rng.random()
        if roll < 0.4:
            noun, table = rng.choice(_SURFACES), {"type": "surface"}
        elif roll < 0.8:
            noun, keys = rng.choice(_CONTAINERS)
            table = {"type": "container", **keys}
        elif roll < 0.9:
            noun, table = rng.choice(_APPLIANCES), {"type": "appliance", "switchable": True}
        else:
            noun, table = "freezer", {"type": "container", "openable": True, "cools": True}
        name = _fresh(f"{room}_{noun}", pieces)
        pieces[name] = {**table, "noun": noun, "names": [f"{words} {noun}"], "room": room}
    if room.startswith("bathroom"):
        pieces[f"{room}_washbasin"] = {"type": "container", "noun": "washbasin", "names": [f"{words} washbasin"], "room": room}
        pieces[f"{room}_tap"] = {"type": "appliance", "noun": "tap", "names": [f"{words} tap"], "room": room,
                                 "switchable": True, "faucet_of": f"{room}_washbasin"}
    return pieces


def _fresh(name: str, taken: Mapping[str, Any]) -> str:
    if name not in taken:
        return name
    number = 2
    while f"{name}_{number}" in taken:
        number += 1
    return f"{name}_{number}"


# --- writing ----------------------------------------------------------------------------------

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def scene_toml(tables: Mapping[str, Any], written_by: str = "cogplan scene --generate") -> str:
    """The tables as a scene file: top-level keys, plain tables ([synonyms], [walls]), then one
    [section.name] table per object."""
    lines = [f"# {tables.get('description', 'A generated scene')}", f"# Written by `{written_by}`.", ""]
    lines += [f"{key} = {toml_value(value)}" for key, value in tables.items() if not isinstance(value, dict)]
    for section, table in tables.items():
        if not isinstance(table, dict):
            continue
        if section in ("synonyms", "state") or not all(isinstance(v, dict) for v in table.values()):
            lines += ["", f"[{section}]", *(f"{toml_key(k)} = {toml_value(v)}" for k, v in table.items())]
            continue
        for name, fields in table.items():
            lines += ["", f"[{section}.{toml_key(name)}]", *(f"{toml_key(k)} = {toml_value(v)}" for k, v in fields.items())]
    return "\n".join(lines) + "\n"


def toml_key(key: str) -> str:
    """A TOML key: bare when it can be, quoted otherwise."""
    return key if _BARE_KEY.match(key) else json.dumps(key)


def toml_value(value: Any) -> str:
    """A TOML value for the scalars and lists scene files hold; a long list one item a line."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple)):
        inner = [toml_value(v) for v in value]
        return "[\n" + "".join(f"  {v},\n" for v in inner) + "]" if len(inner) > 4 else "[" + ", ".join(inner) + "]"
    raise TypeError(f"cannot write {value!r} to TOML")


def write_generated_scene(objects: int, seed: int, path: str | Path) -> Path:
    """Write a generated scene of `objects` objects to `path`."""
    path = Path(path)
    path.write_text(scene_toml(generate_scene_tables(objects, seed)))
    return path
