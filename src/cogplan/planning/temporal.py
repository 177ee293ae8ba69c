"""Temporal problems of a scene's goals: each domain action a DurativeAction of its declared duration, solved by a temporal engine.

The classical problem (`problem.build_problem`, pruned as `solver` prunes it) is rebuilt action by
action, with the same names for fluents, objects and parameters:
- an action lasts the domain's [actions] duration; a drive lasts `drive-time(?from, ?to)`, a static
  fluent holding `scheduling.drive_duration` for each pair of places, as the schedule times it;
- an action that needs a robot (it reads or changes a [predicates] robot fact) takes the robot's
  `robot-free` token at its start and gives it back at its end, so each robot does one thing at a
  time; its conditions hold at its start and its effects come at its end;
- an appliance's work (heat, cool) needs no robot: its conditions hold at its start and on until its
  end (the tomato stays in the closed microwave), its effects come at its end, and the robot's
  actions go on meanwhile. The robot is needed only to start it (switch-on, close).
An engine that knows flat types only (Tamer: FLAT_TYPING) is given one type, `thing`, with a static
`type-T` fluent per domain type, against which each parameter is checked at the action's start:
unflattened, Tamer refuses `(clean apple)`, since `clean` takes an `object` and the apple is an `item`.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from unified_planning.model import (
    DurativeAction,
    EndTiming,
    Fluent,
    InstantaneousAction,
    Object,
    OpenTimeInterval,
    Parameter,
    Problem,
    StartTiming,
)

from cogplan.errors import PlannerError, PlanningTimeout, UsageError
from cogplan.planning.built import finished
from cogplan.planning.environment import PLANNING_LOCK, TEMPORAL_ONLY, planning_environment
from cogplan.planning.problem import build_problem
from cogplan.planning.relevance import domain_shape, relevance
from cogplan.planning.robots import ROBOT_PARAMETER, action_expressions, mentions_any
from cogplan.planning.scheduling import DEFAULT_DURATION_S, declared_duration, drive_duration
from cogplan.world import Goal, Scene, WorldState

# The temporal engines unified-planning reaches, each with the package that brings it.
# LPG through cogplan's reader of its temporal plans (planning/lpg.py); tamerlite 0.1.1 needs a newer
# unified-planning than 1.3.0 (it asks for the UNDEFINED_INITIAL_NUMERIC_REMOVING compiler).
TEMPORAL_ENGINES = {"tamer": "up-tamer==1.1.6", "lpg-temporal": "up-lpg==0.1.3", "tamerlite": "tamerlite==0.1.1"}
DEFAULT_TEMPORAL_ENGINE = "tamer"
INSTALL_HINT = "pip install 'cogplan[temporal]'"
ROBOT_FREE = "robot-free"
DRIVE_TIME = "drive-time"
FLAT_TYPE = "thing"


@dataclass(frozen=True)
class TimedStep:
    """One step of a temporal plan: the action and its arguments, when it starts, how long it lasts."""

    action: str
    args: tuple[str, ...]
    start_s: float
    duration_s: float

    @property
    def end_s(self) -> float:
        return self.start_s + self.duration_s

    def __str__(self) -> str:
        return f"{self.start_s:7.2f}: ({self.action} {' '.join(self.args)}) [{self.duration_s:.2f}]"


@dataclass(frozen=True)
class TemporalPlan:
    """A temporal engine's validated plan and how long finding it took."""

    steps: tuple[TimedStep, ...]
    engine: str
    status: str
    planning_time_s: float  # building the problem, solving and reading the plan back
    validation: str

    @property
    def makespan_s(self) -> float:
        return max((step.end_s for step in self.steps), default=0.0)


def temporal_engines() -> list[str]:
    """The temporal engines installed here, of TEMPORAL_ENGINES."""
    import importlib.util

    factory = planning_environment().factory
    # Added here, not when the factory is made (environment.TEMPORAL_ONLY); UP lists neither tamerlite nor lpg-temporal.
    wanted = {"tamer": ("up_tamer", *TEMPORAL_ONLY.get("tamer", ("up_tamer.engine", "EngineImpl"))),
              "lpg-temporal": ("up_lpg", "cogplan.planning.lpg", "LPGTemporal"),
              "tamerlite": ("tamerlite", "tamerlite.engine", "TamerLite")}
    for name, (package, module, class_name) in wanted.items():
        if name not in factory.engines and importlib.util.find_spec(package) is not None:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # tamerlite says it runs its Python core, without the Rust one
                factory.add_engine(name, module, class_name)
    installed = set(factory.engines)
    return [name for name in TEMPORAL_ENGINES if name in installed]


def needs_flat_types(engine: str) -> bool:
    """Whether `engine` knows flat types only, and so gets the problem with one type (see the module's docstring)."""
    return not planning_environment().factory.engine(engine).supported_kind().has_hierarchical_typing()


def temporal_problem(scene: Scene, state: WorldState, goals: Sequence[Goal], flat: bool = False,
                     prune: bool = True) -> Problem:
    """The temporal problem of reaching `goals` from `state` (see the module's docstring); with `flat`, one type."""
    if prune:
        needed = relevance(domain_shape(scene), scene, state, goals)
        # every robot kept, with where it stands and what it holds: the engine chooses who does each part
        robots = set(scene.robots)
        kept = {*needed.objects, *robots, *(arg for atom in state if robots & set(atom.args) for arg in atom.args)}
        classical = build_problem(scene, state, goals, objects=kept, actions=needed.actions)
    else:
        classical = build_problem(scene, state, goals)
    return finished(_Rebuilt(scene, classical, flat).problem)


class _Rebuilt:
    """`classical` rebuilt as a temporal problem: its types (or one), fluents, objects, durative actions, goals."""

    def __init__(self, scene: Scene, classical: Problem, flat: bool):
        self.scene, self.classical, self.flat = scene, classical, flat
        env = classical.environment
        self.em, self.tm = env.expression_manager, env.type_manager
        self.problem = Problem(f"{classical.name}-temporal", env)
        self.thing = self.tm.UserType(FLAT_TYPE) if flat else None
        actions = {a.name for a in classical.actions}
        # Tamer keeps actions and fluents in one scope: a predicate named as an action (`open`) is renamed.
        self.fluents = {f.name: self._fluent(f"{f.name}-holds" if f.name in actions else f.name, f.signature)
                        for f in classical.fluents}
        self.type_fluents = {t.name: Fluent(f"type-{t.name}", self.tm.BoolType(), [Parameter("x", self.thing, env)], env)
                             for t in classical.user_types} if flat else {}
        robot_type = classical.user_type("robot") if classical.has_type("robot") else None
        self.robot_free = Fluent(ROBOT_FREE, self.tm.BoolType(), [Parameter("r", self._type(robot_type), env)]
                                 if robot_type is not None else [], env)
        for fluent in [*self.fluents.values(), *self.type_fluents.values(), self.robot_free]:
            self.problem.add_fluent(fluent, default_initial_value=False)
        self.drives = [a for a in classical.actions if declared_duration(scene, a.name) is None and len(a.parameters) > 1]
        ends = self.drives[0].parameters[-2:] if self.drives else ()
        self.drive_time = Fluent(DRIVE_TIME, self.tm.RealType(), [Parameter(f"p{i}", self._type(p.type), env)
                                                                  for i, p in enumerate(ends)], env)
        if self.drives:
            unknown = scene.domain.schedule.get("unknown_drive", 6.0)
            self.problem.add_fluent(self.drive_time, default_initial_value=_exact(unknown))
        self.objects = {o.name: Object(o.name, self._type(o.type), env) for o in classical.all_objects}
        self.problem.add_objects(self.objects.values())
        self._initial_state(robot_type)
        self.robot_predicates = set(scene.domain.robot)
        for action in classical.actions:
            self.problem.add_action(self._durative(action))
        for goal in classical.goals:
            self.problem.add_goal(self._expression(goal, {}))

    def _type(self, declared):
        """The type a declared one becomes: itself, or the one flat type."""
        return self.thing if self.flat else declared

    def _fluent(self, name: str, signature) -> Fluent:
        parameters = [Parameter(p.name, self._type(p.type), self.problem.environment) for p in signature]
        return Fluent(name, self.tm.BoolType(), parameters, self.problem.environment)

    def _initial_state(self, robot_type) -> None:
        for fluent, value in self.classical.explicit_initial_values.items():
            self.problem.set_initial_value(self._expression(fluent, {}), self._expression(value, {}))
        for obj in self.classical.all_objects:
            declared = obj.type
            while declared is not None and self.flat:
                self.problem.set_initial_value(self.type_fluents[declared.name](self.objects[obj.name]), True)
                declared = declared.father
        robots = [o for o in self.classical.all_objects if robot_type is not None and o.type == robot_type]
        for robot in robots:
            self.problem.set_initial_value(self.robot_free(self.objects[robot.name]), True)
        if robot_type is None:
            self.problem.set_initial_value(self.robot_free(), True)
        places = {o.name for a in self.drives for p in a.parameters[-2:] for o in self.classical.objects(p.type)}
        for start in sorted(places):
            for end in sorted(places - {start}):
                seconds = _exact(drive_duration(self.scene, start, end))
                self.problem.set_initial_value(self.drive_time(self.objects[start], self.objects[end]), seconds)

    def _durative(self, action: InstantaneousAction) -> DurativeAction:
        env = self.problem.environment
        parameters = {p.name: Parameter(p.name, self._type(p.type), env) for p in action.parameters}
        durative = DurativeAction(action.name, {name: p.type for name, p in parameters.items()}, env)
        declared = declared_duration(self.scene, action.name)
        if action in self.drives:
            ends = [self.em.ParameterExp(parameters[p.name]) for p in action.parameters[-2:]]
            durative.set_fixed_duration(self.drive_time(*ends))
        else:
            durative.set_fixed_duration(_exact(declared if declared is not None else DEFAULT_DURATION_S))
        start, end = StartTiming(), EndTiming()
        for p in action.parameters if self.flat else ():
            if p.type.is_user_type():
                durative.add_condition(start, self.type_fluents[p.type.name](self.em.ParameterExp(parameters[p.name])))
        conditions = [self._expression(c, parameters) for c in action.preconditions]
        robot = any(mentions_any(e, self.robot_predicates) for e in action_expressions(action))
        for condition in conditions:
            durative.add_condition(start, condition)
            if not robot:  # an appliance's work: what it works on stays as it was until it ends
                durative.add_condition(OpenTimeInterval(start, end), condition)
        if robot:
            token = self.robot_free(*([self.em.ParameterExp(parameters[ROBOT_PARAMETER])]
                                      if ROBOT_PARAMETER in parameters and self.robot_free.arity else []))
            durative.add_condition(start, token)
            durative.add_effect(start, token, False)
            durative.add_effect(end, token, True)
        for effect in action.effects:
            durative.add_effect(end, self._expression(effect.fluent, parameters), self._expression(effect.value, parameters),
                                self._expression(effect.condition, parameters))
        return durative

    def _expression(self, node, parameters: dict):
        """`node` of the classical problem in the temporal one's fluents, objects and parameters."""
        if node.is_fluent_exp():
            return self.fluents[node.fluent().name](*(self._expression(a, parameters) for a in node.args))
        if node.is_object_exp():
            return self.em.ObjectExp(self.objects[node.object().name])
        if node.is_parameter_exp():
            return self.em.ParameterExp(parameters[node.parameter().name])
        if node.is_exists() or node.is_forall():
            raise UsageError(f"a temporal problem takes no quantified conditions, as in {node}")
        if not node.args:
            return node
        return self.em.create_node(node.node_type, tuple(self._expression(a, parameters) for a in node.args))


def plan_temporally(scene: Scene, state: WorldState, goals: Sequence[Goal], engine: str = DEFAULT_TEMPORAL_ENGINE,
                    timeout: float = 60.0) -> TemporalPlan:
    """Engine `engine`'s temporal plan for `goals` from `state`, validated by unified-planning's time-triggered
    plan validator; the engine runs in a child process, killed at `timeout` seconds."""
    from cogplan.planning.deadlines import in_child

    if engine not in TEMPORAL_ENGINES:
        raise UsageError(f"no temporal engine {engine!r}; the engines are {', '.join(TEMPORAL_ENGINES)}")
    if engine not in temporal_engines():
        raise UsageError(f"the temporal engine {engine} is not installed here: {INSTALL_HINT} "
                         f"(or pip install {TEMPORAL_ENGINES[engine]})")
    with PLANNING_LOCK:
        started = time.monotonic()
        problem = temporal_problem(scene, state, goals, flat=needs_flat_types(engine))
        try:
            status, steps, log = in_child(lambda: _engine_answer(problem, engine, timeout), timeout, engine)
        except PlanningTimeout:
            raise PlanningTimeout(f"{engine} found no temporal plan within {timeout:g} s") from None
        elapsed = time.monotonic() - started
        if steps is None:
            raise PlannerError(f"{engine} found no temporal plan ({status}){': ' + log if log else ''}")
        validation = validate_temporal_plan(problem, steps)
        timed = tuple(TimedStep(name, tuple(args), float(start), float(duration)) for start, name, args, duration in steps)
        return TemporalPlan(timed, engine, status, elapsed, validation)


def _exact(seconds: float) -> Fraction:
    """Seconds to the hundredth, exactly: engines and the validator compute with exact times, and LPG
    prints a step's duration to four decimals, which must read back as the same number."""
    return Fraction(round(seconds * 100), 100)


def _engine_answer(problem: Problem, engine: str, timeout: float) -> tuple[str, list | None, str]:
    """(status name, steps as (start, action, arguments, duration) or None, log), picklable for the parent."""
    from unified_planning.shortcuts import OneshotPlanner

    try:
        with OneshotPlanner(name=engine) as planner, warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an engine without a time limit says so; the child is killed at it
            result = planner.solve(problem, timeout=timeout)
    except Exception as exc:  # reported to the caller as the engine's failure
        return "INTERNAL_ERROR", None, f"{type(exc).__name__}: {exc}"
    log = "; ".join(message.message for message in result.log_messages or [])[:500]
    if result.plan is None:
        return result.status.name, None, log
    steps = [(start, step.action.name, [a.object().name for a in step.actual_parameters], duration or 0)
             for start, step, duration in result.plan.timed_actions]
    return result.status.name, steps, log


def validate_temporal_plan(problem: Problem, steps: Sequence[tuple]) -> str:
    """Unified-planning's time-triggered validator's verdict (``VALID``) on `steps`, each (start, action,
    arguments, duration) in exact times; a PlannerError if it refuses them."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.plans import ActionInstance, TimeTriggeredPlan
    from unified_planning.shortcuts import PlanValidator

    plan = TimeTriggeredPlan([
        (Fraction(start), ActionInstance(problem.action(name), [problem.object(a) for a in args]), Fraction(duration))
        for start, name, args, duration in steps])
    with PlanValidator(name="up_time_triggered_validator") as validator:
        result = validator.validate(problem, plan)
    if result.status is not ValidationResultStatus.VALID:
        raise PlannerError(f"the temporal plan does not validate ({result.status.name}) {result.reason or ''}".strip())
    return result.status.name
