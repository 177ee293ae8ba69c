"""ALFRED tasks as household scenes: one room, its receptacles and items, the words for each, the initial facts.

A task's receptacle of ALFRED type T becomes a ``[furniture.NAME]`` table and its item a
``[items.NAME]`` table, with the household type, noun, names and properties the catalog
(``domains/household/alfred.toml``) gives T; furniture is also named by room and noun
("kitchen shelf"). The room, its floor (``ROOM_floor``) and the operator's spot ``user`` are
added. The facts: the robot in the room with its hand empty, each item ``(on ITEM R)`` on a
surface or ``(in ITEM R)`` in a container, containers without a door open. The scenes give no poses: the physics lays them out
(world/layout.py). They declare ``backend = "symbolic"``, the faster, as `cogplan run`'s default for them.
The task's ``goal`` is never read here.
"""

from __future__ import annotations

import functools
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

from cogplan.alfred.tasks import task_slug
from cogplan.errors import UsageError
from cogplan.world.generate import toml_key, toml_value
from cogplan.world.scene import domain_folder

DOMAIN = "household"
CATALOG_FILE = "alfred.toml"
_CONTAINERS = ("container",)
_SURFACES = ("surface",)


@dataclass(frozen=True)
class TypeEntry:
    """How one ALFRED type appears in a household scene."""

    alfred_type: str
    type: str
    noun: str
    names: tuple[str, ...] = ()
    synonyms: tuple[str, ...] = ()
    properties: Mapping[str, Any] = field(default_factory=dict)
    faucet_of: tuple[str, ...] = ()
    beside: tuple[str, ...] = ()  # the surface types something put next to it stands on, in order
    under: tuple[str, ...] = ()  # the types something put under it goes in or on, in order (its own: itself)
    # phrases naming objects of the type in a scene where no other object has the phrase's last word
    # as its noun or name: a kitchen's side table is "the shelf" when the kitchen has no shelf
    stand_in_names: tuple[str, ...] = ()
    inside: tuple[str, ...] = ()  # surfaces: the types something put in it goes in ("in the desk": its drawer)
    takes: tuple[str, ...] = ()  # the only item types put there (a coffee machine: mugs)
    otherwise: tuple[str, ...] = ()  # where what it does not take goes, in order ("in the cabinet", a fork: a drawer)
    kinds: tuple[str, ...] = ()  # items: the domain's categories it belongs to (an apple: fruit)


@dataclass(frozen=True)
class Catalog:
    """The whole of alfred.toml: types, rooms and the scene-wide settings."""

    types: Mapping[str, TypeEntry]
    rooms: Mapping[str, tuple[str, ...]]
    clean_items: bool
    floor_noun: str
    floor_names: tuple[str, ...]
    user_names: tuple[str, ...]
    approximate_places: bool = False
    usual: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # word -> ALFRED types, most often meant first
    room_usual: Mapping[str, Mapping[str, tuple[str, ...]]] = field(default_factory=dict)  # room -> its own usual
    floorplan_usual: Mapping[str, Mapping[str, tuple[str, ...]]] = field(default_factory=dict)  # one room's own

    def entry(self, alfred_type: str, receptacle: bool) -> TypeEntry:
        """The catalog's entry, or one made from the type's words: a surface or an item."""
        if alfred_type in self.types:
            return self.types[alfred_type]
        words = _words(alfred_type)
        return TypeEntry(alfred_type, "surface" if receptacle else "item", words[-1], (" ".join(words),))


def catalog_path() -> Path:
    return domain_folder(DOMAIN) / CATALOG_FILE


def load_catalog(path: str | Path | None = None) -> Catalog:
    """Read the ALFRED type catalog; a missing or malformed one is a UsageError naming the problem."""
    path = Path(path) if path is not None else catalog_path()
    try:
        return _load_catalog(str(path.resolve()), path.stat().st_mtime)
    except OSError as exc:
        raise UsageError(f"cannot read the ALFRED type catalog {path}: {exc.strerror}") from exc


@functools.lru_cache(maxsize=4)
def _load_catalog(path: str, _stamp: float) -> Catalog:
    try:
        data = tomllib.loads(Path(path).read_text())
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"the ALFRED type catalog {path} is malformed: {exc}") from exc
    try:
        types = {
            name: TypeEntry(
                name, str(table["type"]), str(table["noun"]), tuple(table.get("names", ())),
                tuple(table.get("synonyms", ())), dict(table.get("properties", {})), tuple(table.get("faucet_of", ())),
                tuple(table.get("beside", ())), tuple(table.get("under", ())), tuple(table.get("stand_in_names", ())),
                tuple(table.get("inside", ())), tuple(table.get("takes", ())), tuple(table.get("otherwise", ())),
                tuple(table.get("is", ())),
            )
            for name, table in data.get("types", {}).items()
        }
        scene = data.get("scene", {})
        return Catalog(
            types=types,
            rooms={name: tuple(table.get("names", ())) for name, table in data.get("rooms", {}).items()},
            clean_items=bool(scene.get("clean_items", False)),
            floor_noun=str(scene.get("floor_noun", "floor")),
            floor_names=tuple(scene.get("floor_names", ())),
            user_names=tuple(scene.get("user_names", ("user", "me"))),
            approximate_places=bool(scene.get("approximate_places", False)),
            usual={word: tuple(kinds) for word, kinds in data.get("usual", {}).items()},
            room_usual={name: {word: tuple(kinds) for word, kinds in table.get("usual", {}).items()}
                        for name, table in data.get("rooms", {}).items()},
            floorplan_usual={name: {word: tuple(kinds) for word, kinds in table.get("usual", {}).items()}
                             for name, table in data.get("floorplans", {}).items()},
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"the ALFRED type catalog {path} is malformed: {exc!r}") from exc


def _words(camel: str) -> list[str]:
    """'CounterTop' -> ['counter', 'top']."""
    return [w.lower() for w in re.findall(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+", camel)] or [camel.lower()]


def scene_tables(task: Mapping[str, Any], catalog: Catalog | None = None, name: str | None = None) -> dict:
    """The tables of a household scene file for one task (see the module docstring)."""
    catalog = catalog or load_catalog()
    room = task["room"]
    floor = f"{room}_floor"
    room_words = catalog.rooms.get(room, (room.replace("_", " "),))[0]
    furniture: dict[str, dict] = {}
    items: dict[str, dict] = {}
    present: list[TypeEntry] = []
    for receptacle in task["receptacles"]:
        entry = catalog.entry(receptacle["type"], receptacle=True)
        present.append(entry)
        table = {"type": entry.type, "noun": entry.noun, "alfred_type": entry.alfred_type, "room": room}
        table["names"] = list(dict.fromkeys([*entry.names, *_room_name(entry, room_words, task, catalog)]))
        table.update(entry.properties)
        if entry.type in _CONTAINERS:
            table["openable"] = bool(receptacle.get("openable", entry.properties.get("openable", False)))
        furniture[receptacle["name"]] = table
    furniture[floor] = {"type": "surface", "noun": catalog.floor_noun, "room": room,
                        "names": [f"{room_words} {catalog.floor_noun}", *catalog.floor_names]}
    _connect_faucets(task["receptacles"], furniture, catalog)
    for key in ("beside", "under", "inside"):
        _place_by_kind(task["receptacles"], furniture, catalog, key)
    for item in task["items"]:
        entry = catalog.entry(item["type"], receptacle=False)
        present.append(entry)
        table = {"type": entry.type, "noun": entry.noun, "alfred_type": entry.alfred_type}
        if entry.names:
            table["names"] = list(entry.names)
        if entry.kinds:
            table["is"] = list(entry.kinds)
        table.update(entry.properties)
        items[item["name"]] = table
    _add_stand_in_names({**furniture, **items}, catalog)
    _mark_what_each_takes(task, {**furniture, **items}, catalog)
    _mark_where_the_rest_goes(task["receptacles"], furniture, catalog)
    facts = [f"(robot-at {room})", "(hand-empty)"]
    for item in task["items"]:
        support = furniture[item["at"]]
        facts.append(f"({'in' if support['type'] in _CONTAINERS else 'on'} {item['name']} {item['at']})")
    facts += [f"(open {name})" for name, table in furniture.items()
              if table["type"] in _CONTAINERS and not table.get("openable")]
    if catalog.clean_items:
        facts += [f"(clean {name})" for name in items]
    for table in furniture.values():  # False keys imply nothing; leave them out of the file
        for key in [k for k, v in table.items() if v is False]:
            del table[key]
    return {
        "name": name or task_slug(task["id"]),
        "domain": DOMAIN,
        "backend": "symbolic",
        "description": f"ALFRED {task.get('floorplan', '')} {room}, laid out automatically for the physics".replace("  ", " "),
        "approximate_places": catalog.approximate_places,
        "synonyms": _synonyms(present, furniture, items, catalog),
        "usual": _usual_senses({**furniture, **items}, catalog, room, task.get("floorplan", "")),
        "rooms": {room: {"names": list(catalog.rooms.get(room, (room.replace("_", " "),)))}},
        "locations": {"user": {"names": list(catalog.user_names), "room": room}},
        "furniture": furniture,
        "items": items,
        "state": {"facts": facts},
    }


def _room_name(entry: TypeEntry, room_words: str, task: Mapping[str, Any], catalog: Catalog) -> list[str]:
    """ "kitchen shelf": room and noun, unless another type of the room has that phrase as its own name
    (the kitchen table is the dining table, not the side table)."""
    phrase = f"{room_words} {entry.noun}"
    others = [catalog.entry(r["type"], receptacle=True) for r in task["receptacles"] if r["type"] != entry.alfred_type]
    return [] if any(phrase in other.names for other in others) else [phrase]


def _usual_senses(tables: Mapping[str, dict], catalog: Catalog, room: str, floorplan: str) -> dict[str, list[str]]:
    """word -> the objects of the first of the word's usual types the room has; a kind of room, or
    one ALFRED floor plan, may order a word's types its own way (a bedroom's "table" is its dining table)."""
    by_type: dict[str, list[str]] = {}
    for name, table in tables.items():
        by_type.setdefault(table.get("alfred_type", ""), []).append(name)
    usual: dict[str, list[str]] = {}
    own = {**catalog.room_usual.get(room, {}), **catalog.floorplan_usual.get(floorplan, {})}
    for word, kinds in {**catalog.usual, **own}.items():
        first = next((by_type[kind] for kind in kinds if kind in by_type), None)
        if first is not None:
            usual[word] = first
    return usual


def _place_by_kind(receptacles: Iterable[Mapping], furniture: dict[str, dict], catalog: Catalog, key: str) -> None:
    """``furniture[R][key]``: the room's first receptacle of the first of the types R's catalog entry
    lists under `key` that the room has, R's own type meaning R itself. What is put next to a sink
    stands on the counter ("beside"); what is put under a coffee maker stands on it, under a sink goes
    in a cabinet ("under"); what is put in a desk or a dresser goes in a drawer ("inside")."""
    for receptacle in receptacles:
        for kind in getattr(catalog.entry(receptacle["type"], receptacle=True), key):
            places = [receptacle["name"]] if kind == receptacle["type"] else [r["name"] for r in receptacles if r["type"] == kind]
            if places:
                furniture[receptacle["name"]][key] = places[0]
                break


def _mark_what_each_takes(task: Mapping[str, Any], tables: dict[str, dict], catalog: Catalog) -> None:
    """A place or vessel that takes only some item types lists the room's items of them (``takes``) and
    the words that name those types (``takes_words``): "put the cup in the coffee machine" means a mug."""
    for thing, receptacle in [*((r, True) for r in task["receptacles"]), *((i, False) for i in task["items"])]:
        kinds = catalog.entry(thing["type"], receptacle=receptacle).takes
        taken = [item["name"] for item in task["items"] if item["type"] in kinds and item is not thing]
        if taken:
            entries = [catalog.entry(kind, receptacle=False) for kind in kinds]
            tables[thing["name"]]["takes"] = taken
            tables[thing["name"]]["takes_words"] = list(dict.fromkeys(
                word for entry in entries for word in (entry.noun, *entry.synonyms)))


def _mark_where_the_rest_goes(receptacles: Iterable[Mapping], furniture: dict[str, dict], catalog: Catalog) -> None:
    """``furniture[R]["otherwise"]``: the room's receptacles of each type R's catalog entry lists under
    ``otherwise``, a list per type in order, for what R does not take ("put the fork in the cabinet":
    ALFRED's cabinets hold no cutlery, its drawers do)."""
    for receptacle in receptacles:
        kinds = catalog.entry(receptacle["type"], receptacle=True).otherwise
        places = [[r["name"] for r in receptacles if r["type"] == kind] for kind in kinds]
        if any(places):
            furniture[receptacle["name"]]["otherwise"] = [group for group in places if group]


def _add_stand_in_names(tables: Mapping[str, dict], catalog: Catalog) -> None:
    """Give each object its type's stand-in names whose last word no other type of the scene uses."""
    used: dict[str, set[str]] = {}  # word -> the ALFRED types whose noun, names or synonyms end in it
    for table in tables.values():
        entry = catalog.types.get(table.get("alfred_type", ""))
        for phrase in (table["noun"], *table.get("names", ()), *(entry.synonyms if entry else ())):
            used.setdefault(phrase.split()[-1], set()).add(table.get("alfred_type", ""))
    for table in tables.values():
        entry = catalog.types.get(table.get("alfred_type", ""))
        if entry is None:
            continue
        free = [p for p in entry.stand_in_names if used.get(p.split()[-1], set()) <= {entry.alfred_type}]
        if free:
            table["names"] = list(dict.fromkeys([*table.get("names", ()), *free]))


def _connect_faucets(receptacles: Iterable[Mapping], furniture: dict[str, dict], catalog: Catalog) -> None:
    """The room's k-th faucet runs into its k-th basin of the first type its catalog entry names."""
    used: dict[str, int] = {}
    for receptacle in receptacles:
        entry = catalog.entry(receptacle["type"], receptacle=True)
        for basin_type in entry.faucet_of:
            basins = [r["name"] for r in receptacles if r["type"] == basin_type]
            if basins:
                index = used.get(basin_type, 0)
                furniture[receptacle["name"]]["faucet_of"] = basins[min(index, len(basins) - 1)]
                used[basin_type] = index + 1
                break


def _synonyms(present: list[TypeEntry], furniture: Mapping, items: Mapping, catalog: Catalog) -> dict[str, str]:
    """word -> noun for the types in the scene; a word that is some object's noun is left to mean that."""
    nouns = {table["noun"] for table in (*furniture.values(), *items.values())}
    order = {name: index for index, name in enumerate(catalog.types)}
    synonyms: dict[str, str] = {}
    unique = {entry.alfred_type: entry for entry in present}.values()
    for entry in sorted(unique, key=lambda e: order.get(e.alfred_type, len(order))):
        for word in entry.synonyms:
            if word not in nouns and word not in synonyms and word != entry.noun:
                synonyms[word] = entry.noun
    return synonyms


# --- writing TOML ----------------------------------------------------------------------------



def scene_text(tables: Mapping[str, Any], source: str = "") -> str:
    """A scene's tables as a TOML file, scalars first, then one [section.name] table per object."""
    lines = [f"# {tables.get('description', 'An ALFRED task')}"]
    if source:
        lines.append(f"# Written by `cogplan alfred import` from {source}.")
    lines.append("")
    nested = {}
    for key, value in tables.items():
        if isinstance(value, dict):
            nested[key] = value
        else:
            lines.append(f"{toml_key(key)} = {toml_value(value)}")
    for section, table in nested.items():
        scalars = {k: v for k, v in table.items() if not isinstance(v, dict)}
        if scalars or not table:
            lines += ["", f"[{toml_key(section)}]"]
            lines += [f"{toml_key(k)} = {toml_value(v)}" for k, v in scalars.items()]
        for name, sub in table.items():
            if isinstance(sub, dict):
                lines += ["", f"[{toml_key(section)}.{toml_key(name)}]"]
                lines += [f"{toml_key(k)} = {toml_value(v)}" for k, v in sub.items()]
    return "\n".join(lines) + "\n"


def write_scenes(tasks: Iterable[Mapping[str, Any]], out: str | Path, source: str = "") -> list[Path]:
    """One scene file per task, ``OUT/<slug>.toml``; the folder is made if need be."""
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot make the folder {out}: {exc.strerror}") from exc
    catalog = load_catalog()
    written = []
    for task in tasks:
        path = out / f"{task_slug(task['id'])}.toml"
        try:
            path.write_text(scene_text(scene_tables(task, catalog), source))
        except OSError as exc:
            raise UsageError(f"cannot write {path}: {exc.strerror}") from exc
        written.append(path)
    return written
