"""Scene files: the objects of a world, the words for them, their initial facts and physical layout;
and the folders their domains are found in (cogplan's own, and those of $COGPLAN_DOMAINS first)."""

from __future__ import annotations

import importlib.resources
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from cogplan.errors import UsageError
from cogplan.world.atoms import Atom, WorldState, parse_atom
from cogplan.world.domain import DomainSpec, load_domain, read_tables

# Domain types each section of a scene file declares by default; [furniture.*] and
# [objects.*] tables name their own `type`, so a domain of any types uses [objects.*].
_SECTION_TYPES = {"rooms": "room", "locations": "location", "items": "item"}


def domains_root() -> Path:
    """The domains installed with cogplan: the package's own domains/ folder."""
    # A regular package installed as files (a wheel or an editable install), so this is a real folder.
    return Path(os.fspath(importlib.resources.files("cogplan") / "domains"))


def domain_roots() -> list[Path]:
    """The folders of domains, searched in order: each folder of $COGPLAN_DOMAINS, then domains_root()."""
    roots = []
    for text in os.environ.get("COGPLAN_DOMAINS", "").split(os.pathsep):
        if not text:
            continue
        folder = Path(text).expanduser()
        if not folder.is_dir():
            raise UsageError(
                f"COGPLAN_DOMAINS names {text!r}, which is not a folder: set it to folders of domains "
                f"(each domain a subfolder with its domain.pddl), joined by {os.pathsep!r}, or unset it")
        roots.append(folder)
    roots.append(domains_root())
    return roots


def domain_folders() -> dict[str, Path]:
    """Every domain by name; a domain in an earlier root hides one of the same name in a later root."""
    found: dict[str, Path] = {}
    for root in domain_roots():
        for pddl in sorted(root.glob("*/domain.pddl")):
            found.setdefault(pddl.parent.name, pddl.parent)
    return found


def domain_folder(name: str) -> Path:
    """The folder of the domain `name`, from the first root that has it."""
    folder = _find_domain_folder(name)
    if folder is None:
        raise UsageError(_no_domain(name))
    return folder


def _find_domain_folder(name: str) -> Path | None:
    for root in domain_roots():
        if (root / name / "domain.pddl").is_file():
            return root / name
    return None


def _no_domain(name: str) -> str:
    return f"no domain named {name!r}; known domains: {', '.join(domain_folders()) or 'none'}"


@dataclass(frozen=True)
class SceneObject:
    """One named thing of the scene, with what language needs to refer to it."""

    name: str
    type: str  # a type of the domain's PDDL: room, surface, container, item, ...
    noun: str  # what it is called: cup, table, room, ...
    colour: str | None = None
    names: tuple[str, ...] = ()  # whole phrases that name it: "kitchen table"
    room: str | None = None
    properties: Mapping[str, Any] = field(default_factory=dict, compare=False, hash=False)


@dataclass(frozen=True)
class Scene:
    """A whole scene: objects by name, initial state, and the file's raw tables for the physics."""

    name: str
    path: Path
    domain_path: Path
    objects: Mapping[str, SceneObject]
    synonyms: Mapping[str, str]
    initial_state: WorldState
    layout: Mapping[str, Any] = field(compare=False, hash=False, repr=False)
    domain: DomainSpec = field(compare=False, hash=False, repr=False, default=None)  # type: ignore[assignment]
    # Where the file puts items is a guess (ALFRED's distractors were spread by a rule), so "the cup
    # from the fridge" may mean a cup the file puts elsewhere.
    approximate_places: bool = False
    # A word naming things of several kinds, and the ones people usually mean by it: in a room with a
    # coffee table and a side table, "the table" is most often the coffee table.
    usual: Mapping[str, tuple[str, ...]] = field(default_factory=dict, compare=False, hash=False)
    # The robots' names when there are several (world.robots): their atoms name them. () for one robot.
    robots: tuple[str, ...] = ()

    def object(self, name: str) -> SceneObject:
        return self.objects[name]

    def of_type(self, *types: str) -> list[SceneObject]:
        """The objects of any of `types` or of their subtypes (a vessel is an item)."""
        return [obj for obj in self.objects.values() if self.domain.fits(obj.type, types)]

    def is_a(self, name: str, *types: str) -> bool:
        """Whether the object `name` is of one of `types` or of a subtype."""
        return name in self.objects and self.domain.fits(self.objects[name].type, types)

    def room_of(self, name: str) -> str | None:
        """The room a thing is in, from the scene; items take the room of what holds them."""
        obj = self.objects[name]
        if obj.type == "room":
            return name
        return obj.room


def resolve_scene_path(scene: str | os.PathLike) -> Path:
    """A scene given by file path or by name (looked up in every domain's scenes/ folder)."""
    candidate = Path(scene)
    if candidate.suffix == ".toml" or candidate.exists():
        if not candidate.is_file():
            raise UsageError(f"scene file {str(candidate)!r} does not exist")
        return candidate
    folders = domain_folders().values()
    matches = [folder / "scenes" / f"{scene}.toml" for folder in folders]
    matches = [path for path in matches if path.is_file()]
    if not matches:
        known = sorted({p.stem for folder in folders for p in folder.glob("scenes/*.toml")})
        raise UsageError(f"no scene named {str(scene)!r}; known scenes: {', '.join(known) or 'none'}", known)
    return matches[0]


def load_scene(scene: str | os.PathLike = "kitchen") -> Scene:
    """Read a scene file; a malformed file is a UsageError naming what is wrong."""
    path = resolve_scene_path(scene)
    return read_tables(path, "scene file", lambda data: scene_from_tables(path, data))


def scene_from_tables(path: Path, data: Mapping[str, Any]) -> Scene:
    """A scene from a scene file's tables, read from `path` (which names its domain folder)."""
    domain_name = data.get("domain", path.parent.parent.name if path.parent.name == "scenes" else "")
    if not domain_name:
        raise ValueError('it names no domain: add a line such as domain = "household" (a folder of domains/)')
    domain_path = (path.parent.parent / "domain.pddl") if path.parent.name == "scenes" else None
    if domain_path is None or not domain_path.is_file():
        folder = _find_domain_folder(domain_name)
        if folder is None:
            raise ValueError(_no_domain(domain_name))
        domain_path = folder / "domain.pddl"
    domain = load_domain(domain_path)
    objects: dict[str, SceneObject] = {}
    for section, default_type in (*_SECTION_TYPES.items(), ("furniture", None), ("objects", None)):
        for name, table in data.get(section, {}).items():
            obj_type = table.get("type", default_type)
            if obj_type is None:
                raise ValueError(f"{section}.{name} needs a type")
            if obj_type not in domain.parents:
                known = ", ".join(sorted(domain.parents))
                raise ValueError(f"{section}.{name} has type {obj_type!r}, which domain {domain.name!r} lacks ({known})")
            noun = table.get("noun", "room" if obj_type == "room" else name.replace("_", " "))
            objects[name] = SceneObject(
                name=name,
                type=obj_type,
                noun=noun,
                colour=table.get("colour"),
                names=tuple(table.get("names", ())),
                room=table.get("room"),
                properties=dict(table),
            )
    facts = {parse_atom(text) for text in data.get("state", {}).get("facts", ())}
    facts |= _implied_facts(objects, domain)
    for atom in facts:
        unknown = [arg for arg in atom.args if arg not in objects]
        if unknown:
            raise ValueError(f"fact {atom} names unknown object(s) {', '.join(unknown)}")
    _refuse_impossible_facts(facts, domain)
    return Scene(
        name=data.get("name", path.stem),
        path=path,
        domain_path=domain_path,
        objects=objects,
        synonyms=dict(data.get("synonyms", {})),
        initial_state=WorldState(frozenset(facts)),
        layout=data,
        domain=domain,
        approximate_places=bool(data.get("approximate_places", False)),
        usual=_usual_senses(data.get("usual", {}), objects),
    )


def _refuse_impossible_facts(facts: set[Atom], domain: DomainSpec) -> None:
    """A ValueError naming the facts that cannot hold together: a thing on or in itself (or in what is in it),
    and two facts filling one of the domain's [slots] (a thing in two places at once, two things in one hand).
    A location fact (the domain's [predicates] position) with no slot declared takes the slot of its first argument."""
    problems = []
    holders: dict[tuple[str, ...], list[Atom]] = {}
    for atom in sorted(facts, key=str):
        for slot in _slots_of(atom, domain):
            holders.setdefault(slot, []).append(atom)
    for slot, atoms in holders.items():
        if len(atoms) < 2:
            continue
        named = " and ".join(map(str, atoms))
        if all(atom.predicate in domain.position for atom in atoms):
            problems.append(f"{named} put {atoms[0].args[0]} in {len(atoms)} places at once")
        else:
            problems.append(f"{named} cannot hold together: they fill one slot, {' '.join(slot)!r} of the domain's [slots]")
    where = {atom.args[0]: atom for atom in facts if atom.predicate in domain.position and len(atom.args) == 2}
    for thing in sorted(where):
        chain, place = [where[thing]], where[thing].args[1]
        while place != thing and place in where and len(chain) <= len(where):
            chain.append(where[place])
            place = where[place].args[1]
        if place == thing:
            how = "itself" if len(chain) == 1 else "what is " + ("in" if chain[-1].predicate == "in" else "on") + " it"
            problems.append(f"{' '.join(map(str, chain))} put{'s' if len(chain) == 1 else ''} {thing} "
                            f"{chain[0].predicate} {how}")
    if problems:
        raise ValueError("its facts cannot all hold: " + "; ".join(dict.fromkeys(problems)))


def _slots_of(atom: Atom, domain: DomainSpec) -> list[tuple[str, ...]]:
    declared = domain.slots.get(atom.predicate)
    if declared is None:
        return [("position of", atom.args[0])] if atom.predicate in domain.position and atom.args else []
    return [tuple(atom.args[int(word[1:]) - 1] if word.startswith("?") and word[1:].isdigit() else word
                  for word in slot.split()) for slot in declared]


def _usual_senses(table: Mapping[str, Any], objects: Mapping[str, SceneObject]) -> dict[str, tuple[str, ...]]:
    """The scene's [usual] table: word -> the objects it usually means; every name must be an object."""
    if not isinstance(table, Mapping):
        raise ValueError("usual must be a table of word = [object names]")
    usual: dict[str, tuple[str, ...]] = {}
    for word, names in table.items():
        names = (names,) if isinstance(names, str) else tuple(names)
        unknown = [n for n in names if n not in objects]
        if unknown:
            raise ValueError(f"usual.{word} names unknown object(s) {', '.join(unknown)}")
        usual[" ".join(word.lower().split())] = names
    return usual


def _implied_facts(objects: Mapping[str, SceneObject], domain: DomainSpec) -> set[Atom]:
    """The static facts the domain's [implied] table derives from the objects' tables."""
    facts: set[Atom] = set()
    for obj in objects.values():
        for key, template in domain.implied.items():
            value = obj.properties.get(key)
            if value is None or value is False:
                continue
            text = template.replace("?self", obj.name).replace("?value", str(value))
            facts.add(parse_atom(text))
    return facts
