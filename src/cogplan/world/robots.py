"""Scenes with several robots: robot1 is the scene's own, the others start where it does; their atoms name them.

With one robot a scene keeps the domain's atoms as written (`(holding red_cup)`, `(robot-at kitchen)`).
With several, each atom of a predicate the domain declares the robot's own ([predicates] robot)
names its robot first: `(holding robot1 red_cup)`, `(robot-at robot2 kitchen)`. The robots are
objects of type `robot`, called "robot 1", "robot one", "the first robot"; a scene's `[[robots]]`
tables name where the others start (`at = "living_room"`), else they start where robot1 does.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any, Mapping, Sequence

from cogplan.errors import UsageError
from cogplan.world.atoms import Atom, WorldState
from cogplan.world.domain import DomainSpec
from cogplan.world.scene import Scene, SceneObject

ROBOT_TYPE = "robot"
MAX_ROBOTS = 9
ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth")
NUMBERS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine")


def robot_names(count: int) -> tuple[str, ...]:
    return tuple(f"robot{number}" for number in range(1, count + 1))


def robots_in(scene: Scene) -> int:
    """How many robots the scene asks for itself: one, plus one for each of its `[[robots]]` tables."""
    return 1 + len(_robot_tables(scene))


def with_robots(scene: Scene, count: int) -> Scene:
    """`scene` with `count` robots; with one, the scene as it is."""
    if count == 1 and not scene.robots:
        return scene
    if not 1 <= count <= MAX_ROBOTS:
        raise UsageError(f"a scene has 1 to {MAX_ROBOTS} robots, not {count}")
    if scene.robots:
        raise UsageError(f"scene {scene.name!r} has its robots already")
    domain = scene.domain
    if not domain.robot:
        raise UsageError(f"domain {domain.name!r} declares no robot predicates ([predicates] robot in domain.toml), "
                         "so its actions cannot be shared among robots")
    names = robot_names(count)
    starts = _starts(scene, names)
    facts: set[Atom] = set()
    own = set(domain.robot)
    for atom in scene.initial_state.facts:
        if atom.predicate not in own:
            facts.add(atom)
            continue
        facts.add(Atom(atom.predicate, (names[0], *atom.args), atom.negated))
        if not any(scene.is_a(arg, domain.role("graspable", "item")) for arg in atom.args):
            for name in names[1:]:  # the others' hands are empty where robot1's is; held things are robot1's
                args = (starts[name],) if starts.get(name) and _is_position(atom, domain) else atom.args
                facts.add(Atom(atom.predicate, (name, *args), atom.negated))
    objects = dict(scene.objects)
    for number, name in enumerate(names, start=1):
        if name in objects:
            raise UsageError(f"scene {scene.name!r} has an object named {name!r}, the name of a robot")
        objects[name] = SceneObject(name, ROBOT_TYPE, "robot", names=_said_as(number))
    return replace(scene, objects=objects, initial_state=WorldState(frozenset(facts)), domain=robots_domain(domain),
                   robots=names)


def robots_domain(domain: DomainSpec) -> DomainSpec:
    """The domain's declaration as it reads with several robots: the robot a type, each robot atom's slots
    shifted one place along (the robot is the first argument), the robot's place one slot per robot."""
    slots = {}
    for predicate, declared in domain.slots.items():
        if predicate in domain.robot:
            slots[predicate] = tuple(_shifted(slot) for slot in declared)
        else:
            slots[predicate] = declared
    return replace(domain, parents={**domain.parents, ROBOT_TYPE: "object"},
                   type_phrases={**domain.type_phrases, ROBOT_TYPE: "a robot"}, slots=slots)


def robot_of(action_args: Sequence[str], robots: Sequence[str]) -> str | None:
    """The robot an action's arguments name first, if any: who does it."""
    return next((arg for arg in action_args if arg in robots), None)


def _shifted(slot: str) -> str:
    """A slot with each ?k one along, and a bare slot made the robot's own: "where ?1" -> "where ?2", "hand" -> "hand ?1"."""
    words = [f"?{int(w[1:]) + 1}" if re.fullmatch(r"\?\d+", w) else w for w in slot.split()]
    if not any(w.startswith("?") for w in words):
        words.append("?1")
    return " ".join(words)


def _said_as(number: int) -> tuple[str, ...]:
    said = [f"robot {number}", f"robot{number}", f"robot number {number}"]
    if number <= len(NUMBERS):
        said += [f"robot {NUMBERS[number - 1]}", f"{ORDINALS[number - 1]} robot"]
    return tuple(said)


def _robot_tables(scene: Scene) -> list[Mapping[str, Any]]:
    tables = scene.layout.get("robots", [])
    if not isinstance(tables, list) or not all(isinstance(table, Mapping) for table in tables):
        raise UsageError(f"scene {scene.name!r}: [[robots]] must be tables, e.g. [[robots]] with at = \"kitchen\"")
    return tables


def _starts(scene: Scene, names: Sequence[str]) -> dict[str, str]:
    """Where each robot after the first starts, by the scene's [[robots]] tables in turn."""
    starts = {}
    for name, table in zip(names[1:], _robot_tables(scene)):
        place = table.get("at")
        if place is not None and place not in scene.objects:
            raise UsageError(f"scene {scene.name!r}: [[robots]] at = {place!r} names nothing in the scene")
        if place is not None:
            starts[name] = str(place)
    return starts


def _is_position(atom: Atom, domain: DomainSpec) -> bool:
    """An atom saying where the robot is (its slot is the robot's place)."""
    return any(slot.split()[0] == "robot" for slot in domain.slots.get(atom.predicate, ())) and len(atom.args) == 1
