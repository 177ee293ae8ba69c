"""Relevance pruning: the objects a goal can need, so that a large room plans as fast as a small one.

The analysis runs backward over the domain's lifted actions. A goal literal is relevant; an
action that can make a relevant literal true makes its preconditions relevant. The objects kept
are those the goals name, those the analysis cannot do without, and the ones holding them:

- a parameter of a relevant action that its achieved effect does not bind (the microwave of
  ``heat ?o ?c`` when the goal is ``(hot tomato)``) must be found among the objects that satisfy
  its static preconditions (``(heats ?c)``): every such object is kept; a fluent precondition
  of one argument on such a parameter keeps the objects it holds for now (where the robot
  stands for ``navigate ?from``, what it holds for ``place ?o`` to free the hand), except on
  a parameter a fluent precondition ties to a bound one (the container in ``(in ?o ?c)``):
  the holders below find that one;
- whatever holds a kept object by a position predicate (``on``, ``in``) is kept, transitively.

A fact of no arguments that holds already (``hand-empty``) keeps nothing through its achievers.

Dropping objects is sound: a plan over the kept objects is applicable in the full problem
because every condition it meets mentions only kept objects, whose facts are unchanged. It may
lose completeness, so a pruned problem found unsolvable is planned again in full.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Iterable, Sequence

from unified_planning.model import Problem

from cogplan.planning.problem import domain_problem
from cogplan.world import AnyOf, Atom, Goal, Scene, WorldState


@dataclass(frozen=True)
class _Literal:
    predicate: str
    args: tuple[str, ...]  # parameter names or object names
    positive: bool


@dataclass(frozen=True)
class _Action:
    name: str
    parameters: tuple[str, ...]
    preconditions: tuple[_Literal, ...]
    effects: tuple[_Literal, ...]


@dataclass(frozen=True)
class DomainShape:
    """The lifted actions and the static predicates of a domain, as the analysis reads them."""

    actions: tuple[_Action, ...]
    static: frozenset[str]


def shape_of(domain: Problem) -> DomainShape:
    """The shape of a domain read as a problem."""
    actions = []
    changed: set[str] = set()
    for action in domain.actions:
        params = tuple(p.name for p in action.parameters)
        pre: list[_Literal] = []
        for condition in action.preconditions:
            pre.extend(_literals(condition, True))
        effects = []
        for effect in action.effects:
            args = tuple(_name(a) for a in effect.fluent.args)
            effects.append(_Literal(effect.fluent.fluent().name, args, effect.value.is_true()))
            changed.add(effect.fluent.fluent().name)
        actions.append(_Action(action.name, params, tuple(pre), tuple(effects)))
    static = frozenset(f.name for f in domain.fluents) - changed
    return DomainShape(tuple(actions), static)


def _literals(node, positive: bool) -> list[_Literal]:
    if node.is_and():
        return [lit for arg in node.args for lit in _literals(arg, positive)]
    if node.is_not():
        return _literals(node.arg(0), not positive)
    if node.is_fluent_exp():
        return [_Literal(node.fluent().name, tuple(_name(a) for a in node.args), positive)]
    return []  # anything else (equality, quantifiers) adds no relevance of its own


def _name(arg) -> str:
    return arg.parameter().name if arg.is_parameter_exp() else arg.object().name


@dataclass(frozen=True)
class Relevance:
    """What a plan for the goals can need: the objects, and the actions that can achieve a needed literal."""

    objects: frozenset[str]
    actions: frozenset[str]


def relevant_objects(shape: DomainShape, scene: Scene, state: WorldState, goals: Sequence[Goal]) -> set[str]:
    """The objects of `scene` a plan for `goals` from `state` can need (see the module docstring)."""
    return set(relevance(shape, scene, state, goals).objects)


def relevance(shape: DomainShape, scene: Scene, state: WorldState, goals: Sequence[Goal]) -> Relevance:
    """The objects and actions a plan for `goals` from `state` can need.

    An action none of whose effects is a needed literal (a goal, or a precondition of a needed
    action, with its sign) can be cut from any plan without breaking it, so leaving such actions
    out loses no plan; it only makes the problem smaller to check, compile, ground and validate.
    """
    literals = _goal_literals(goals)
    keep = {arg for atom in literals for arg in atom.args}
    wanted = {(atom.predicate, not atom.negated) for atom in literals}
    relevant_actions: list[tuple[_Action, set[str]]] = []
    frontier = list(wanted)
    seen_actions: set[tuple[str, frozenset[str]]] = set()
    while frontier:
        predicate, positive = frontier.pop()
        for action in shape.actions:
            achieved = [e for e in action.effects if e.predicate == predicate and e.positive == positive]
            if not achieved:
                continue
            bound = {arg for effect in achieved for arg in effect.args}
            key = (action.name, frozenset(bound))
            if key in seen_actions:
                continue
            seen_actions.add(key)
            if not (achieved[0].args or (Atom(predicate) in state.facts) != positive):
                # A fact of no arguments that holds now (the hand is empty): its achievers matter
                # only after something undoes it, with objects kept for that something.
                relevant_actions.append((action, set(action.parameters)))
            else:
                relevant_actions.append((action, bound))
            for pre in action.preconditions:
                if (pre.predicate, pre.positive) not in wanted:
                    wanted.add((pre.predicate, pre.positive))
                    frontier.append((pre.predicate, pre.positive))
    facts_by_predicate: dict[str, list[Atom]] = {}
    for atom in state.facts:
        facts_by_predicate.setdefault(atom.predicate, []).append(atom)
    for action, bound in relevant_actions:
        free = set(action.parameters) - bound
        tied = _tied(action, bound, shape)
        for pre in action.preconditions:
            args = set(pre.args)
            if not pre.positive or not free & args:
                continue
            if pre.predicate in shape.static or (len(pre.args) == 1 and not args & tied):
                for fact in facts_by_predicate.get(pre.predicate, ()):
                    keep.update(fact.args)
    actions = frozenset(action.name for action, _ in relevant_actions)
    return Relevance(frozenset(_with_holders(keep, scene, state)), actions)


def _tied(action: _Action, bound: set[str], shape: DomainShape) -> set[str]:
    """The parameters a fluent precondition ties to the bound ones: the container of
    ``take-out ?o ?c`` is wherever ``(in ?o ?c)`` puts the item, found by following its holders."""
    determined = set(bound)
    grew = True
    while grew:
        grew = False
        for pre in action.preconditions:
            if pre.positive and pre.predicate not in shape.static and len(pre.args) > 1 and determined & set(pre.args):
                new = set(pre.args) - determined
                if new & set(action.parameters):
                    determined |= new
                    grew = True
    return determined - bound


def _goal_literals(goals: Iterable[Goal]) -> list[Atom]:
    out: list[Atom] = []
    for goal in goals:
        out.extend(goal.atoms if isinstance(goal, AnyOf) else (goal,))
    return out


def _with_holders(keep: set[str], scene: Scene, state: WorldState) -> set[str]:
    """`keep` and, transitively, whatever holds one of its objects by a position predicate."""
    holders: dict[str, list[str]] = {}
    for atom in state.facts:
        if atom.predicate in scene.domain.position and len(atom.args) == 2:
            holders.setdefault(atom.args[0], []).append(atom.args[1])
    todo = list(keep)
    while todo:
        name = todo.pop()
        for holder in holders.get(name, ()):
            if holder not in keep:
                keep.add(holder)
                todo.append(holder)
    return {name for name in keep if name in scene.objects}


def domain_shape(scene: Scene) -> DomainShape:
    """The shape of the scene's domain, read once per domain file (again once the file changes)."""
    path = scene.domain_path
    return _cached_shape(str(path.resolve()), path.stat().st_mtime, scene.domain.robot if scene.robots else ())


@functools.lru_cache(maxsize=8)
def _cached_shape(domain_path: str, mtime: float, robot_predicates: tuple[str, ...] = ()) -> DomainShape:
    return shape_of(domain_problem(domain_path, robot_predicates))
