"""Problems marked finished, whose kind, initial values and static fluents are worked out once."""

from __future__ import annotations

import itertools

import unified_planning as up
from unified_planning.model import OperatorKind, Problem
from unified_planning.model.types import domain_item, domain_size


class BuiltProblem(Problem):
    """A problem cogplan has finished building, whose kind, initial values and static fluents
    are worked out once.

    UP recomputes each on every access (its own docs ask to call `kind` and `initial_values`
    "as seldom as possible"), and one solve asks for them again and again: the engine check,
    the compiler, the planner's conversion, the validator and its simulator. cogplan never
    changes a problem once built, so the first answers stand.
    """

    @property
    def kind(self) -> "up.model.ProblemKind":
        return self._once("kind", lambda: Problem.kind.fget(self))

    @property
    def initial_values(self) -> dict:
        return self._once("initial_values", lambda: every_initial_value(self))

    def _get_static_and_unused_fluents(self):
        static, unused = self._once("static_and_unused", lambda: Problem._get_static_and_unused_fluents(self))
        return set(static), set(unused)  # callers may change the sets they get

    def _once(self, name: str, compute):
        cache = self.__dict__.setdefault("_cogplan_once", {})
        if name not in cache:
            cache[name] = compute()
        return cache[name]


def every_initial_value(problem: Problem) -> dict:
    """UP's `initial_values` (each grounded fluent's value, defaults included), in its order.

    UP's own builds every ground fluent through type-checked calls and then copies the
    defaults into the problem's explicit values, so that every state a simulator starts from
    the explicit values carries them all. This builds the same table from UP's expression
    manager directly and leaves the explicit values as they were set.
    """
    manager = problem.environment.expression_manager
    values = dict(problem.explicit_initial_values)
    defaults = problem.fluents_defaults
    for fluent in problem.fluents:
        default = defaults.get(fluent)
        if default is None:
            continue  # without a default, only the explicit values exist
        domains = [_domain(problem, parameter.type) for parameter in fluent.signature]
        # UP numbers groundings with the first parameter varying fastest.
        for reversed_args in itertools.product(*reversed(domains)):
            ground = manager.create_node(OperatorKind.FLUENT_EXP, tuple(reversed(reversed_args)), payload=fluent)
            values.setdefault(ground, default)
    return values


def _domain(problem: Problem, parameter_type) -> list:
    if parameter_type.is_user_type():
        manager = problem.environment.expression_manager
        return [manager.ObjectExp(obj) for obj in problem.objects(parameter_type)]
    return [domain_item(problem, parameter_type, index) for index in range(domain_size(problem, parameter_type))]


def finished(problem: Problem, kind: "up.model.ProblemKind | None" = None) -> Problem:
    """Mark `problem` as built: no more changes, so what it is can be kept (see BuiltProblem).

    `kind`, when given, is taken as the problem's kind without working it out: a compiler's
    own account of the kind it produces.
    """
    if type(problem) is Problem:
        # UP's clone() and compilers make plain Problems by name, so a BuiltProblem can only be had
        # by copying every part of one (what clone() does, at the cost of a clone) or by giving
        # this one the subclass's type: BuiltProblem adds methods and no fields, so the object is
        # the same, and the change costs nothing.
        problem.__class__ = BuiltProblem
    if kind is not None and isinstance(problem, BuiltProblem):
        problem._once("kind", lambda: kind)
    return problem
