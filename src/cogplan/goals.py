"""Turns what a command asks for (intents) into PDDL goal atoms, in the user's ordered stages.

An `Intent` is one verb frame with its grounded objects: ``Intent("place", "red_cup",
"table", "on")``. What each intent means is declared by the domain (``domain.toml``'s
[intents]): goal templates over the roles ``?object`` and ``?target``, the types each role
accepts, and static facts it needs. Each clause of a command becomes one stage; a stage keeps
the lasting results of the stages before it (an object put somewhere stays there) unless it
changes them: the domain's [slots] say which atoms exclude each other. An intent whose object
is any of several ("a cup") gives an `AnyOf` goal; AnyOfs choosing among the same objects, in
one stage or successive ones, are one choice ("heat a cup and put it in the sink": the same
cup). `tidy_goals` says what to undo at the end so that things are left as they were found.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Iterable, Sequence

from cogplan.errors import InvalidGoal
from cogplan.language.intent import Intent
from cogplan.world import AnyOf, Atom, Goal, Scene, WorldState, goal_objects, parse_atom
from cogplan.world.queries import situation
from cogplan.world.slots import goal_slots


@dataclass(frozen=True)
class GoalStages:
    """Goal atoms in the order the user gave them; `stages[i]` is what clause i asks for."""

    stages: tuple[tuple[Goal, ...], ...]
    scene: Scene | None = None  # whose domain says which atoms exclude each other

    def as_strings(self) -> list[list[str]]:
        return [[str(atom) for atom in stage] for stage in self.stages]

    def cumulative(self) -> list[tuple[Goal, ...]]:
        """What must hold after each stage: its own atoms plus earlier lasting ones it leaves alone."""
        kept: list[Goal] = []
        result = []
        for stage in self.stages:
            stage, kept = self._link_choices(stage, kept)
            taken = set().union(*(self._slots(atom) for atom in stage))
            kept = [atom for atom in kept if not (self._slots(atom) & taken) and self._lasting(atom)]
            kept += [atom for atom in stage if atom not in kept]
            result.append(tuple(kept))
        return result

    def _link_choices(self, stage: tuple[Goal, ...], kept: list[Goal]) -> tuple[tuple[Goal, ...], list[Goal]]:
        """AnyOfs choosing among the same objects are one choice ("heat an egg and put it on the
        table": the egg heated is the one put there; "put two plates on a table": the same table).
        A stage's AnyOf linked to an earlier one, kept from a stage before or of this stage, becomes
        one AnyOf of the pairs of options that choose alike; from a stage before, only the lasting
        atoms the later option leaves alone stay."""
        kept, linked = list(kept), []
        for goal in stage:
            earlier = next((k for k in reversed([*kept, *linked]) if _same_choice(k, goal)), None)
            if earlier is None:
                linked.append(goal)
                continue
            before = any(k is earlier for k in kept)
            options, over = [], []
            for chosen, option in zip(goal.over, goal.options):
                taken = set().union(*(self._slots(atom) for atom in option))
                for earlier_chosen, earlier_option in zip(earlier.over, earlier.options):
                    clash = not before and any(a not in option and self._slots(a) & taken for a in earlier_option)
                    if not chosen & earlier_chosen or clash:
                        continue  # "a cup in the sink and a cup on the table": not the same cup
                    carried = [a for a in earlier_option if a not in option and (
                        not before or (not (self._slots(a) & taken) and self._lasting(a)))]
                    options.append(tuple(dict.fromkeys((*carried, *option))))
                    over.append(chosen | earlier_chosen)
            if not options:
                linked.append(goal)
                continue
            merged = _combine_options(options, tuple(over))
            if before:
                kept = [k for k in kept if k is not earlier]
                linked.extend(merged)
            else:
                at = next(i for i, g in enumerate(linked) if g is earlier)
                linked[at : at + 1] = merged
        return tuple(linked), kept

    @property
    def final(self) -> tuple[Goal, ...]:
        return self.cumulative()[-1] if self.stages else ()

    def _slots(self, goal: Goal) -> set[tuple[str, ...]]:
        return goal_slots(goal, self.scene)

    def _lasting(self, goal: Goal) -> bool:
        passing = self.scene.domain.passing if self.scene is not None else ()
        atoms = goal.atoms if isinstance(goal, AnyOf) else (goal,)
        return not all(atom.predicate in passing for atom in atoms)


def _same_choice(earlier: Goal, later: Goal) -> bool:
    """Whether two AnyOfs choose among shared objects, each later option agreeing with some earlier one."""
    if not (isinstance(earlier, AnyOf) and isinstance(later, AnyOf) and earlier.over and later.over):
        return False
    return all(any(chosen & other for other in earlier.over) for chosen in later.over)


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
        return _combine_options(options, tuple(over))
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
    return _combine_options(options, tuple(over))


def _alike_first(names: Sequence[str], count: int, scene: Scene) -> Iterable[tuple[str, ...]]:
    """Ways to choose `count` of `names`, only those of one kind (named alike) when there are any:
    "two bottles" are two soap bottles or two spray bottles, not one of each."""
    combos = list(itertools.combinations(names, count))
    alike = [c for c in combos if len({scene.object(n).names for n in c}) == 1]
    return alike or combos


def _combine_options(options: list[tuple[Atom, ...]], over: tuple[frozenset[str], ...] = ()) -> list[Goal]:
    if len(options) == 1:
        return list(options[0])
    return [AnyOf(tuple(options), over)]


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


def tidy_goals(
    scene: Scene, initial: WorldState, now: WorldState, goals: Sequence[Goal], named: Iterable[str] | None = None
) -> tuple[Atom, ...]:
    """What leaving things as found asks for, from state `now`, along with `goals` (the domain's [tidy]).

    Containers and appliances opened or switched on since `initial` are closed and switched
    off, and tools taken go back where they were, unless `named` (by default the objects the
    goals name) holds them; nothing while the goals keep the slot the tidying needs (the hand)
    busy. Asked before each later stage as well as at the end, so that a tool is put back
    rather than disposed of on the way.
    """
    rules = scene.domain.tidy
    if rules.needs_free and any((rules.needs_free,) in goal_slots(goal, scene) for goal in goals):
        return ()
    named = set(goal_objects(goals) if named is None else named)
    final = now
    wanted: list[Atom] = []
    places = _only_put_into(goals, scene)
    for predicate in rules.undo:
        for atom in final.matching(predicate):
            if atom not in initial and not (set(atom.args) & (named - places)):
                wanted.append(atom.negate())
    for tool_predicate in rules.tools:
        for tool in sorted({atom.args[0] for atom in initial.matching(tool_predicate)} - named):
            start = [a for p in scene.domain.position for a in initial.matching(p, tool)]
            if start and not final.holds_all(start):
                wanted.extend(start)
    return tuple(dict.fromkeys(wanted))


def _only_put_into(goals: Iterable[Goal], scene: Scene) -> set[str]:
    """The places the goals put things in or on without asking them open or on: shut again after
    ("put the apple in the fridge"); one the goals open stays open."""
    literals = [a for goal in goals for option in (goal.options if isinstance(goal, AnyOf) else ((goal,),))
                for a in option]
    return {a.args[-1] for a in literals if a.predicate in scene.domain.position and not a.negated} - {
        a.args[0] for a in literals if a.predicate in scene.domain.tidy.undo and a.args
    }


def left_as_commanded(stages: Sequence[Sequence[Goal]], scene: Scene) -> set[str]:
    """The objects a command's goals name, over all its stages, that tidying leaves as they are: not a
    place the command only put things in, even in an earlier stage ("put the mug in the fridge, then on
    the coffee maker" shuts the fridge)."""
    goals = [goal for stage in stages for goal in stage]
    return goal_objects(goals) - _only_put_into(goals, scene)


def settle_choices(goals: Sequence[Goal], state: WorldState, scene: Scene | None = None) -> tuple[Goal, ...]:
    """A choice made stays made: an AnyOf one of whose options holds in `state` is that option, and
    of the options of one linked to an earlier stage, those furthest along (most atoms holding)
    remain: after "heat an egg", "... and put it on the table" plans only the egg heated. With the
    `scene`, of options alike but for objects in the same situation (two eggs on one counter) only
    the first is kept: they cost the same."""
    settled: list[Goal] = []
    for goal in goals:
        if not isinstance(goal, AnyOf):
            settled.append(goal)
            continue
        held = next((option for option in goal.options if state.holds_all(option)), None)
        if held is not None:
            settled.extend(a for a in held if a not in settled)
            continue
        done = [sum(state.holds(atom) for atom in option) for option in goal.options]
        furthest = [k for k, count in enumerate(done) if count == max(done) > 0] or list(range(len(done)))
        if scene is not None and goal.over:
            furthest = _unlike(goal, furthest, state, scene)
        options = tuple(goal.options[k] for k in furthest)
        over = tuple(goal.over[k] for k in furthest) if goal.over else ()
        settled.extend(_combine_options(list(options), over))
    return tuple(settled)


def _unlike(goal: AnyOf, indices: list[int], state: WorldState, scene: Scene) -> list[int]:
    """The first of each set of options that differ only by objects in the same situation."""
    seen, kept = set(), []
    for k in indices:
        chosen = sorted(goal.over[k])
        marks = {name: repr(situation(name, scene, state)) for name in chosen}
        shape = tuple(sorted((a.predicate, a.negated, tuple(marks.get(arg, arg) for arg in a.args)) for a in goal.options[k]))
        key = (tuple(sorted(marks.values())), shape)
        if key not in seen:
            seen.add(key)
            kept.append(k)
    return kept


def expand_choices(goals: Sequence[Goal], limit: int = 16) -> list[tuple[Atom, ...]] | None:
    """Every concrete goal set the AnyOf goals allow, in order; None when there are more than `limit`."""
    choices = [goal.options if isinstance(goal, AnyOf) else ((goal,),) for goal in goals]
    count = 1
    for options in choices:
        count *= len(options)
    if count > limit:
        return None
    return [tuple(dict.fromkeys(a for option in combo for a in option)) for combo in itertools.product(*choices)]
