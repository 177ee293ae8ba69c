"""Builds unified-planning problems from a domain file, a world state and goal atoms."""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path
from typing import Iterable

from unified_planning.exceptions import UPException
from unified_planning.io import PDDLReader, PDDLWriter
from unified_planning.io.pddl_reader import PDDLGrammar
from unified_planning.model import Object, Problem
from unified_planning.model.metrics import MinimizeSequentialPlanLength

from cogplan.caching import cached_pickle
from cogplan.errors import InvalidGoal, UsageError
from cogplan.planning.built import finished
from cogplan.planning.environment import planning_environment
from cogplan.world import AnyOf, Atom, Goal, GroundAction, Scene, WorldState


@functools.lru_cache(maxsize=8)
def _domain_problem(domain_path: str, mtime: float) -> Problem:
    planning_environment()
    try:
        return _read_domain(Path(domain_path).read_text(encoding="utf-8-sig"))
    except OSError as exc:
        raise UsageError(f"cannot read domain {domain_path}: {exc}") from exc
    except (UPException, SyntaxError, ValueError, KeyError) as exc:
        raise UsageError(f"cannot read domain {domain_path}: {exc}") from exc
    except Exception as exc:  # the PDDL grammar raises pyparsing's own errors
        raise UsageError(f"cannot read domain {domain_path}: {exc}") from exc


def _read_domain(text: str) -> Problem:
    """The domain `text` as unified-planning's PDDLReader reads it, its grammar's parse kept on disk.

    Parsing the domain with the PDDL grammar is most of what reading it costs (a tenth of a one-shot
    command); the parse is the same for the same text and the same pyparsing and unified-planning,
    so it is kept (cogplan.caching) and the reader builds the problem from it. A reader without
    that step reads the text itself.
    """
    reader = PDDLReader()
    lowered = text.replace("\t", " ").lower()  # as parse_problem_string does before parsing
    build = getattr(reader, "_parse_problem", None)
    if build is None:
        return reader.parse_problem_string(text)
    key = hashlib.sha256(lowered.encode()).hexdigest()
    parsed = cached_pickle("pddl-domain", key, lambda: PDDLGrammar().domain.parse_string(lowered, parse_all=True),
                           libraries=("pyparsing", "unified-planning"))
    return build(parsed, lowered, None, None)


def domain_problem(domain_path: Path, robot_predicates: tuple[str, ...] = ()) -> Problem:
    """A fresh copy of the domain as a problem without objects, initial state or goals; with
    `robot_predicates`, the domain for several robots (`planning.robots`)."""
    path = Path(domain_path)
    if not path.is_file():
        raise UsageError(f"domain file {path} does not exist")
    if robot_predicates:
        return _robots_problem(str(path.resolve()), path.stat().st_mtime, tuple(robot_predicates)).clone()
    return _domain_problem(str(path.resolve()), path.stat().st_mtime).clone()


@functools.lru_cache(maxsize=8)
def _robots_problem(domain_path: str, mtime: float, robot_predicates: tuple[str, ...]) -> Problem:
    from cogplan.planning.robots import robot_domain

    return robot_domain(_domain_problem(domain_path, mtime), robot_predicates)


def build_problem(
    scene: Scene, state: WorldState, goals: Iterable[Goal], name: str = "cogplan", objects: Iterable[str] | None = None,
    actions: Iterable[str] | None = None,
) -> Problem:
    """The problem of reaching `goals` from `state` with the objects of `scene` (only `objects`, if given)
    and the domain's actions (only those named in `actions`, if given)."""
    problem = domain_problem(scene.domain_path, scene.domain.robot if scene.robots else ())
    problem.name = name
    kept = None if objects is None else set(objects)
    for obj in scene.objects.values():
        if problem.has_object(obj.name) or (kept is not None and obj.name not in kept):
            continue  # a domain constant such as `user`, or an object that cannot matter
        if not problem.has_type(obj.type):
            raise UsageError(f"scene object {obj.name} has type {obj.type!r}, which domain {scene.domain_path} lacks")
        problem.add_object(Object(obj.name, problem.user_type(obj.type)))
    for atom in state:  # in sorted order: an engine's plan may hang on the order of its facts
        if kept is not None and not all(arg in kept or problem.has_object(arg) for arg in atom.args):
            continue
        try:
            problem.set_initial_value(_expression(problem, atom), True)
        except (UPException, KeyError, ValueError) as exc:
            raise UsageError(f"fact {atom} does not fit the domain: {exc}") from exc
    for atom in goals:
        problem.add_goal(goal_expression(problem, atom))
    # Every step costs the robot time alike: a shorter plan is a better one, which lets an
    # optimal engine say its plan is the shortest.
    problem.add_quality_metric(MinimizeSequentialPlanLength())
    if actions is not None or objects is not None:
        _keep_actions(problem, None if actions is None else set(actions))
    return finished(problem)


def _keep_actions(problem: Problem, wanted: set[str] | None) -> None:
    """Keep the actions named in `wanted` (all if None) that some objects of the problem can ground:
    one with a parameter no object can fill is in no plan."""
    filled = {obj.type for obj in problem.all_objects}

    kept = [action for action in problem.actions
            if (wanted is None or action.name in wanted)
            and all(any(param.type.is_compatible(t) for t in filled) for param in action.parameters)]
    if len(kept) < len(problem.actions):
        problem.clear_actions()
        problem.add_actions(kept)


def goal_expression(problem: Problem, atom: Goal):
    """The UP expression of a goal literal or AnyOf; InvalidGoal when the domain cannot express it."""
    if isinstance(atom, AnyOf):
        em = problem.environment.expression_manager
        return em.Or(*(em.And(*(goal_expression(problem, a) for a in option)) for option in atom.options))
    try:
        expression = _expression(problem, atom.positive)
    except KeyError as exc:
        raise InvalidGoal(f"the goal {atom} names {exc.args[0]}, which the domain or scene does not have") from exc
    except (UPException, ValueError) as exc:
        raise InvalidGoal(f"the goal {atom} does not fit the domain: {exc}") from exc
    return problem.environment.expression_manager.Not(expression) if atom.negated else expression


def _expression(problem: Problem, atom: Atom):
    if not problem.has_fluent(atom.predicate):
        raise KeyError(f"predicate {atom.predicate!r}")
    fluent = problem.fluent(atom.predicate)
    if fluent.arity != len(atom.args):
        raise ValueError(f"{atom.predicate} takes {fluent.arity} argument(s), not {len(atom.args)}")
    objects = []
    for arg in atom.args:
        if not problem.has_object(arg):
            raise KeyError(f"object {arg!r}")
        objects.append(problem.object(arg))
    for param, obj in zip(fluent.signature, objects):
        if not param.type.is_compatible(obj.type):
            raise ValueError(f"{obj.name} is a {obj.type}, and {atom.predicate} wants a {param.type} there")
    return fluent(*objects)


def load_pddl_problem(domain_file: Path, problem_file: Path) -> Problem:
    """Read a PDDL domain and problem; a missing or malformed file is a UsageError."""
    planning_environment()
    for path in (domain_file, problem_file):
        if not Path(path).is_file():
            raise UsageError(f"PDDL file {path} does not exist")
    try:
        return finished(PDDLReader().parse_problem(str(domain_file), str(problem_file)))
    except Exception as exc:  # pyparsing and UP raise many kinds; all mean "cannot read"
        raise UsageError(f"cannot read {domain_file} / {problem_file}: {exc}") from exc


def write_pddl(problem: Problem, directory: Path) -> tuple[Path, Path]:
    """Write domain.pddl and problem.pddl, so any other planner can be run on them."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    writer = PDDLWriter(problem)
    domain_path, problem_path = directory / "domain.pddl", directory / "problem.pddl"
    writer.write_domain(str(domain_path))
    writer.write_problem(str(problem_path))
    return domain_path, problem_path


def ground_action(instance) -> GroundAction:
    """A UP action instance as a GroundAction, its parameters substituted in conditions and effects."""
    action = instance.action
    binding = {param.name: arg.object().name for param, arg in zip(action.parameters, instance.actual_parameters)}
    preconditions: list[Atom] = []
    for condition in action.preconditions:
        preconditions.extend(_literals(condition, binding))
    add, delete = [], []
    for effect in action.effects:
        atom = _atom(effect.fluent, binding)
        (add if effect.value.is_true() else delete).append(atom)
    return GroundAction(action.name, tuple(binding[p.name] for p in action.parameters), tuple(preconditions), tuple(add), tuple(delete))


def _literals(node, binding) -> list[Atom]:
    if node.is_and():
        return [lit for arg in node.args for lit in _literals(arg, binding)]
    if node.is_not():
        return [lit.negate() for lit in _literals(node.arg(0), binding)]
    if node.is_fluent_exp():
        return [_atom(node, binding)]
    raise UsageError(f"cogplan's executor handles STRIPS conditions only, not {node}")


def _atom(node, binding) -> Atom:
    args = []
    for arg in node.args:
        args.append(binding[arg.parameter().name] if arg.is_parameter_exp() else arg.object().name)
    return Atom(node.fluent().name, tuple(args))
