"""Intents compiled to goal atoms, checked against the scene; what the domain cannot express is refused.

What each intent means is declared by the domain (``domain.toml``'s [intents]): goal templates
over the roles ``?object`` and ``?target``, the types each role accepts, and static facts it
needs. An intent whose object is any of several ("a cup") gives an `AnyOf` goal. A refusal
(`InvalidGoal`) says in the user's words why: "the table cannot be picked up: it is a surface".
"""

from __future__ import annotations

import itertools
from typing import Iterable, Sequence

from cogplan.errors import InvalidGoal
from cogplan.goals.stages import GoalStages, one_choice
from cogplan.language.intent import Intent
from cogplan.world import Atom, Goal, Scene, parse_atom
from cogplan.world.slots import goal_slots


def intents_to_goals(intents: Iterable[Sequence[Intent]], scene: Scene) -> GoalStages:
    """One stage per group of intents; raises InvalidGoal for what the domain cannot express.

    A stage whose goals cannot hold together is left out when the next one is about each of its
    objects: "take the apples and put them in the fridge" holds them one at a time on the way.
    """
    groups = [tuple(group) for group in intents]
    stages = []
    for index, group in enumerate(groups):
        try:
            atoms = _stage_atoms(group, scene)
        except _Clash as clash:
            following = {n for intent in groups[index + 1] for n in _intent_objects(intent)} if index + 1 < len(groups) else set()
            if following and all(set(_intent_objects(intent)) <= following for intent in group):
                continue
            raise InvalidGoal(clash.message) from None
        if atoms:
            stages.append(tuple(atoms))
    return GoalStages(tuple(stages), scene)


class _Clash(Exception):
    def __init__(self, message: str):
        self.message = message


def _intent_objects(intent: Intent) -> tuple[str, ...]:
    return intent.any_of or ((intent.obj,) if intent.obj else ())


def _stage_atoms(group: Sequence[Intent], scene: Scene) -> list[Goal]:
    atoms: list[Goal] = []
    for intent in group:
        for atom in intent_to_atoms(intent, scene):
            clash = next(
                (other for other in atoms if other != atom and goal_slots(other, scene) & goal_slots(atom, scene)),
                None,
            )
            if clash is not None:
                raise _Clash(_clash_message(clash, atom, scene))
            if atom not in atoms:
                atoms.append(atom)
    return atoms


def intent_to_atoms(intent: Intent, scene: Scene) -> list[Goal]:
    """The goal atoms of one intent, checked against the types of the scene's objects."""
    domain = scene.domain
    spec = domain.intents.get(intent.verb)
    if spec is None or not spec.goals:
        known = ", ".join(name for name, i in domain.intents.items() if i.goals)
        raise InvalidGoal(f"cogplan cannot {intent.verb} in the {domain.name} domain; it can {known}")
    if intent.count > 1 and len(intent.any_of) > intent.count:
        return _count_options(spec, intent, scene)
    if intent.any_of or intent.any_target:
        pairs = [(obj, target) for obj in intent.any_of or (intent.obj,) for target in intent.any_target or (intent.target,)]
        options = [tuple(_atoms_for(spec, Intent(intent.verb, obj, target, intent.relation, states=intent.states), scene))
                   for obj, target in pairs]
        over = [frozenset(n for n, varies in ((obj, intent.any_of), (target, intent.any_target)) if varies)
                for obj, target in pairs]
        return one_choice(options, tuple(over))
    return list(_atoms_for(spec, intent, scene))


def _state_atoms(intent: Intent, scene: Scene) -> list[Atom]:
    """The states the object's phrase asks for, but none that an intent giving it needs and lacks
    ("the sliced bread" of bread that cannot be sliced describes it)."""
    atoms = []
    for template in intent.states:
        atom = parse_atom(template.replace("?object", intent.obj or ""))
        needed = [parse_atom(r.replace("?object", intent.obj or "")) for i in scene.domain.intents.values()
                  if any(template in t.atoms for t in i.goals) for r in i.requires if "?target" not in r]
        if intent.obj is not None and all(n in scene.initial_state for n in needed):
            atoms.append(atom)
    return atoms


# At most this many ways to choose `count` objects are offered: the planner takes the cheapest.
MAX_COUNT_OPTIONS = 6


def _count_options(spec, intent: Intent, scene: Scene) -> list[Goal]:
    """Any `count` of the objects, each with the intent's atoms: an AnyOf over the first few choices."""
    options, over = [], []
    for chosen in itertools.islice(_alike_first(intent.any_of, intent.count, scene), MAX_COUNT_OPTIONS):
        for target in intent.any_target or (intent.target,):
            atoms = [a for obj in chosen
                     for a in _atoms_for(spec, Intent(intent.verb, obj, target, intent.relation, states=intent.states), scene)]
            options.append(tuple(dict.fromkeys(atoms)))
            over.append(frozenset((*chosen, *((target,) if intent.any_target else ()))))
    return one_choice(options, tuple(over))


def _alike_first(names: Sequence[str], count: int, scene: Scene) -> Iterable[tuple[str, ...]]:
    """Ways to choose `count` of `names`, only those of one kind (named alike) when there are any:
    "two bottles" are two soap bottles or two spray bottles, not one of each."""
    combos = list(itertools.combinations(names, count))
    alike = [c for c in combos if len({scene.object(n).names for n in c}) == 1]
    return alike or combos


def _atoms_for(spec, intent: Intent, scene: Scene) -> list[Atom]:
    roles = {"object": intent.obj, "target": intent.target}
    domain = scene.domain
    for role, allowed in (("object", spec.object_types), ("target", spec.target_types)):
        name = roles[role]
        if name is None:
            continue
        if name not in scene.objects:
            raise InvalidGoal(f"{name!r} is not an object of scene {scene.name!r}")
        if allowed and not scene.is_a(name, *allowed):
            raise InvalidGoal(_refusal(spec, intent, role, scene))
    for needed in spec.requires:
        if any(f"?{role}" in needed and name is None for role, name in roles.items()):
            continue  # about a role the command left out: "heat the tomato" names no oven
        atom = parse_atom(_substitute(needed, roles, spec.name))
        if atom not in scene.initial_state:
            where = f" {intent.relation or 'in'} the {_noun(intent.target, scene)}" if "?target" in needed else ""
            raise InvalidGoal(f"the {_noun(intent.obj or intent.target or '', scene)} cannot be {spec.refusal}{where}")
    for template in spec.goals:
        if all(roles.get(role) is not None and scene.is_a(roles[role], kind) for role, kind in template.when.items()):
            atoms = [parse_atom(_substitute(text, roles, spec.name)) for text in template.atoms]
            return atoms + [a for a in _state_atoms(intent, scene) if a not in atoms]
    if intent.target is not None and any("target" in t.when for t in spec.goals):
        target_kind = scene.object(intent.target).type
        wanted = " or ".join(domain.phrase(t) for t in spec.target_types)
        raise InvalidGoal(
            f"the {_noun(intent.obj or '', scene)} cannot be put {intent.relation or 'on'} the "
            f"{_noun(intent.target, scene)}: it is {domain.phrase(target_kind)}, not {wanted}"
        )
    raise InvalidGoal(f"'{intent.verb}' needs {'where to put it' if spec.target_types else 'what to act on'}")


def _substitute(text: str, roles: dict[str, str | None], verb: str) -> str:
    for role, name in roles.items():
        if f"?{role}" in text:
            if name is None:
                what = "where to put it" if role == "target" else "what to act on"
                raise InvalidGoal(f"'{verb}' needs {what}")
            text = text.replace(f"?{role}", name)
    return text


def _refusal(spec, intent: Intent, role: str, scene: Scene) -> str:
    name = intent.obj if role == "object" else intent.target
    kind = scene.domain.phrase(scene.object(name).type)
    if "{" in spec.refusal:
        return spec.refusal.format(noun=_noun(name, scene), kind=kind)
    if role == "target":
        wanted = " or ".join(scene.domain.phrase(t) for t in spec.target_types)
        return f"the {_noun(intent.obj or '', scene)} cannot be {spec.refusal} to the {_noun(name, scene)}: it is {kind}, not {wanted}"
    return f"the {_noun(name, scene)} cannot be {spec.refusal}: it is {kind}"


def _clash_message(first: Goal, second: Goal, scene: Scene) -> str:
    shared = goal_slots(first, scene) & goal_slots(second, scene)
    if ("hand",) in shared and isinstance(first, Atom) and isinstance(second, Atom):
        return (f"the robot has one gripper and cannot hold the {_noun(first.args[0], scene)} and the "
                f"{_noun(second.args[0], scene)} at once; ask for one, then the other")
    return f"{first} and {second} cannot both hold at once; ask for one after the other"


def _noun(name: str, scene: Scene) -> str:
    return name.replace("_", " ")
