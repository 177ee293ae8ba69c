"""Problems brought into the kind an engine takes by unified-planning's compilers, with the map of its plans back."""

from __future__ import annotations

from typing import Callable

from unified_planning.engines import CompilationKind
from unified_planning.model import Problem
from unified_planning.shortcuts import Compiler

from cogplan.errors import PlannerError, UsageError
from cogplan.planning.built import finished
from cogplan.planning.environment import AUTO, available_planners, planning_environment

# Compilers that bring a problem into an engine's kind, tried in this order when it lacks a
# feature; named, because choosing one by kind asks every installed engine.
_COMPILATIONS = {
    "NEGATIVE_CONDITIONS": (CompilationKind.NEGATIVE_CONDITIONS_REMOVING, "up_negative_conditions_remover"),
    "DISJUNCTIVE_CONDITIONS": (CompilationKind.DISJUNCTIVE_CONDITIONS_REMOVING, "up_disjunctive_conditions_remover"),
    "CONDITIONAL_EFFECTS": (CompilationKind.CONDITIONAL_EFFECTS_REMOVING, "up_conditional_effects_remover"),
    "EXISTENTIAL_CONDITIONS": (CompilationKind.QUANTIFIERS_REMOVING, "up_quantifiers_remover"),
    "UNIVERSAL_CONDITIONS": (CompilationKind.QUANTIFIERS_REMOVING, "up_quantifiers_remover"),
}


def fit_to_engine(problem: Problem, planner: str) -> tuple[Problem, Callable | None]:
    """The problem in a kind the engine takes, and the map from its plan's action instances back
    (None when the problem fits as it is); a UsageError or PlannerError says why it cannot be."""
    factory = planning_environment().factory
    if planner not in factory.engines:
        raise UsageError(
            f"unknown planner {planner!r}; choose auto or an installed one: {', '.join(available_planners())}",
            [AUTO, *available_planners()]
        )
    engine = factory.engine(planner)
    if not engine.is_oneshot_planner():
        raise UsageError(f"{planner!r} is not a planner; installed planners: {', '.join(available_planners())}")
    kind = problem.kind
    if engine.supports(kind):
        return problem, None
    lacking = sorted(kind.features - engine.supported_kind().features)
    compilations = []
    for feature in lacking:
        compilation = _COMPILATIONS.get(feature)
        if compilation is None:
            raise PlannerError(
                f"{planner} cannot take this problem: it does not support {', '.join(lacking)} "
                f"(and cogplan has no compiler for {feature}); try --planner fast-downward"
            )
        if compilation not in compilations:
            compilations.append(compilation)
    compiled_problem, maps_back = problem, []
    for compilation, compiler_name in compilations:
        with Compiler(name=compiler_name) as compiler:
            compiler.skip_checks = True  # it takes any classical problem
            result = compiler.compile(compiled_problem, compilation)
            # The compiler's own statement of the kind it makes, rather than walking the result again.
            made = compiler.resulting_problem_kind(compiled_problem.kind, compilation)
        compiled_problem = finished(result.problem, kind=made)
        maps_back.append(result.map_back_action_instance)
    if not engine.supports(compiled_problem.kind):
        still = sorted(compiled_problem.kind.features - engine.supported_kind().features)
        raise PlannerError(f"{planner} cannot take this problem even after compiling: it lacks {', '.join(still)}")

    def map_back(instance):
        for mapping in reversed(maps_back):
            instance = mapping(instance)
        return instance

    return compiled_problem, map_back
