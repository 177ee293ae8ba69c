"""Solves planning problems with any installed unified-planning engine, under a time limit, and validates the plan."""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import io
import logging
import multiprocessing
import os
import signal
import sys
import tempfile
import threading
import time
import warnings
from dataclasses import dataclass
from typing import Sequence

from unified_planning.engines import CompilationKind, PlanGenerationResultStatus, ValidationResultStatus
from unified_planning.engines.results import POSITIVE_OUTCOMES
from unified_planning.model import Problem
from unified_planning.model.metrics import MinimizeSequentialPlanLength
from unified_planning.plans import ActionInstance, SequentialPlan
from unified_planning.shortcuts import Compiler, OneshotPlanner, PlanValidator

from cogplan.errors import PlannerError, PlanningTimeout, Unsolvable, UsageError
from cogplan.planning.built import finished
from cogplan.planning.environment import planning_environment
from cogplan.planning.problem import build_problem, goal_expression, ground_action
from cogplan.planning.relevance import cached_shape, relevance
from cogplan.planning.choices import expand_choices
from cogplan.world import AnyOf, Atom, Goal, GroundAction, Scene, WorldState

AUTO = "auto"
DEFAULT_PLANNER = AUTO
_UNSOLVABLE = (PlanGenerationResultStatus.UNSOLVABLE_PROVEN, PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY)
DEFAULT_TIMEOUT_S = 60.0
# `auto` tries optimal engines first, within OPTIMAL_BUDGET_S of the time limit (at most half
# of it): pyperplan's breadth-first search runs in this process and settles a pruned household
# problem in milliseconds (every step costs one, so the first plan it finds is a shortest; it
# measured faster there than pyperplan's A* with LM-cut, whose heuristic costs more per state
# than it saves), so it gets a short first try; Fast Downward's A* with LM-cut starts a
# separate program but searches far faster, and gets the rest of the budget. Then a
# satisficing engine has what is left of the limit.
# 8 s: Fast Downward's optimal search settles the mid-sized IPC problems (depot p03, p05) in about
# 5 s on a 2-core machine; a command's own problems take milliseconds.
OPTIMAL_BUDGET_S = 8.0
# (engine, its settings, seconds at most; None: the rest of the budget)
_OPTIMAL_PORTFOLIO = (("pyperplan-opt", {"search": "bfs"}, 0.5), ("fast-downward-opt", {}, None))
_SATISFICING_FALLBACK = ("fast-downward", "pyperplan")
# Engines written in Python, which an alarm signal can stop mid-search (see _solve_with_limit).
_ALARM_STOPPABLE = frozenset({"pyperplan", "pyperplan-opt"})
# Engines unified-planning runs as a program of their own and kills at the time limit; they
# write scratch files (Fast Downward's output.sas) into the working directory.
_OWN_PROCESS = frozenset({"fast-downward", "fast-downward-opt"})

# Compilers that bring a problem into an engine's kind, tried in this order when it lacks a
# feature; named, because choosing one by kind asks every installed engine.
_COMPILATIONS = {
    "NEGATIVE_CONDITIONS": (CompilationKind.NEGATIVE_CONDITIONS_REMOVING, "up_negative_conditions_remover"),
    "DISJUNCTIVE_CONDITIONS": (CompilationKind.DISJUNCTIVE_CONDITIONS_REMOVING, "up_disjunctive_conditions_remover"),
    "CONDITIONAL_EFFECTS": (CompilationKind.CONDITIONAL_EFFECTS_REMOVING, "up_conditional_effects_remover"),
    "EXISTENTIAL_CONDITIONS": (CompilationKind.QUANTIFIERS_REMOVING, "up_quantifiers_remover"),
    "UNIVERSAL_CONDITIONS": (CompilationKind.QUANTIFIERS_REMOVING, "up_quantifiers_remover"),
}


@dataclass(frozen=True)
class PlanResult:
    """A validated plan: its steps as ground actions, and how it was found."""

    actions: tuple[GroundAction, ...]
    planner: str
    status: str
    planning_time_s: float
    validation: str
    optimal: bool = False  # proven shortest by an optimal search
    validation_time_s: float = 0.0  # the plan validator's, after planning_time_s

    def as_strings(self) -> list[str]:
        return [str(action) for action in self.actions]


def available_planners() -> list[str]:
    """Names of the installed engines that can solve a problem in one shot."""
    return list(_installed_planners())


@functools.lru_cache(maxsize=1)
def _installed_planners() -> tuple[str, ...]:
    factory = planning_environment().factory
    names = []
    for name in factory.engines:
        try:
            if factory.engine(name).is_oneshot_planner():
                names.append(name)
        except Exception as exc:  # an engine whose package is broken is simply not available
            logging.getLogger(__name__).debug("planning engine %s unavailable: %s", name, exc)
            continue
    return tuple(names)


# The plans found while plans_remembered() is in force, each thread its own (a server's sessions plan at once).
_memo = threading.local()
# unified-planning's environment (its expression manager and caches) is not safe for threads: one planning
# call at a time, which costs a server nothing, as planning holds the interpreter anyway.
_PLANNING = threading.RLock()


@contextlib.contextmanager
def plans_remembered():
    """Within the block, the same goals from the same state with the same engine are planned once.

    One command plans a problem more than once: choosing which cup costs a plan per candidate,
    and executing the command plans the chosen one's stages again from the same states.
    """
    outer = getattr(_memo, "plans", None)
    _memo.plans = {} if outer is None else outer
    try:
        yield
    finally:
        _memo.plans = outer


def plan_for_goals(
    scene: Scene,
    state: WorldState,
    goals: Sequence[Goal],
    planner: str = DEFAULT_PLANNER,
    timeout: float = DEFAULT_TIMEOUT_S,
    prune: bool = True,
) -> PlanResult:
    """A validated plan reaching `goals` from `state` (see _plan_for_goals); remembered within plans_remembered()."""
    remembered = getattr(_memo, "plans", None)
    if remembered is None:
        with _PLANNING:
            return _plan_for_goals(scene, state, goals, planner, timeout, prune)
    key = (id(scene), state.facts, tuple(goals), planner, prune)
    if key not in remembered:
        try:
            with _PLANNING:
                remembered[key] = _plan_for_goals(scene, state, goals, planner, timeout, prune)
        except (Unsolvable, PlanningTimeout) as failure:
            remembered[key] = failure
    found = remembered[key]
    if isinstance(found, Exception):
        raise found
    return found


def _plan_for_goals(
    scene: Scene, state: WorldState, goals: Sequence[Goal], planner: str, timeout: float, prune: bool
) -> PlanResult:
    """A validated plan reaching `goals` from `state`; names the goal atom that cannot be reached.

    With `prune`, objects that cannot matter to the goals are left out of the problem first
    (see relevance.py); the plan is valid in the full problem either way. An AnyOf goal ("a cup
    in the sink") is met by its cheapest option: each choice is planned and the shortest plan
    wins (the first in order on a tie), which measured faster than one optimal search over the
    disjunction; with too many choices the disjunction goes to the planner as it is.
    """
    if state.holds_all(goals):
        return PlanResult((), planner, "ALREADY_TRUE", 0.0, "VALID", optimal=True)
    if any(isinstance(goal, AnyOf) for goal in goals):
        choices = expand_choices(goals)
        if choices is not None:
            return _cheapest(scene, state, choices, planner, timeout, prune)
    return _solve_goals(scene, state, goals, planner, timeout, prune, time.monotonic())


def _solve_goals(scene: Scene, state: WorldState, goals: Sequence[Goal], planner: str, timeout: float, prune: bool,
                 started: float) -> PlanResult:
    """The goals planned in the pruned problem, else in the full one; an unreachable goal is named."""
    if prune:
        needed = relevance(_shape(scene), scene, state, goals)
        if len(needed.objects) < len(scene.objects) or len(needed.actions) < len(_shape(scene).actions):
            pruned = build_problem(scene, state, goals, objects=needed.objects, actions=needed.actions)
            try:
                return solve_problem(pruned, planner, timeout, started=started)
            except Unsolvable:
                pass  # the pruned problem lost a way the full one has: plan in full
    problem = build_problem(scene, state, goals)
    try:
        return solve_problem(problem, planner, timeout, started=started)
    except Unsolvable:
        # Both engines give up at once on a goal unreachable even ignoring deletes; name it.
        unreachable = unreachable_goals(problem, [g for g in goals if not isinstance(g, AnyOf)])
        if unreachable:
            names = " and ".join(map(str, unreachable))
            raise Unsolvable(f"no plan reaches {names} from the current state", [str(a) for a in unreachable]) from None
        together = " and ".join(map(str, state.unmet(goals)))
        raise Unsolvable(
            f"each goal can be reached alone, but not all at once: {together}", [str(a) for a in state.unmet(goals)]
        ) from None


def _shape(scene: Scene):
    path = scene.domain_path
    return cached_shape(str(path.resolve()), path.stat().st_mtime)


def action_parameters(scene: Scene) -> dict[str, tuple[str, ...]]:
    """Each action of the scene's domain and its PDDL parameter names, without the ``?``: ``pick`` → ``(o, s)``."""
    return {action.name: action.parameters for action in _shape(scene).actions}


def _cheapest(scene: Scene, state: WorldState, choices, planner: str, timeout: float, prune: bool) -> PlanResult:
    started = time.monotonic()
    best: PlanResult | None = None
    failure: Exception | None = None
    for goals in choices:
        remaining = timeout - (time.monotonic() - started)
        if remaining <= 0:
            break
        try:
            result = plan_for_goals(scene, state, goals, planner, remaining, prune)
        except (Unsolvable, PlanningTimeout) as exc:
            failure = failure or exc
            continue
        if best is None or len(result.actions) < len(best.actions):
            best = result
    if best is None:
        raise failure or PlanningTimeout(f"{planner} found no plan within {timeout:g} s")
    return best


def unreachable_goals(problem: Problem, goals: Sequence[Atom]) -> list[Atom]:
    """Goal literals that no sequence of actions can make true, even ignoring deletes.

    Fast Downward's reachability grounder keeps only the actions reachable in the delete
    relaxation, so an atom no kept action adds (and the initial state lacks) is unreachable.
    """
    try:
        with Compiler(name="fast-downward-reachability-grounder") as grounder:
            grounded = grounder.compile(problem, CompilationKind.GROUNDING).problem
    except Exception as exc:  # without the grounder the planner's own verdict stands
        logging.getLogger(__name__).debug("reachability grounder unavailable: %s", exc)
        return []
    added: set[str] = set()
    deleted: set[str] = set()
    for action in grounded.actions:
        for effect in action.effects:
            (added if effect.value.is_true() else deleted).add(str(effect.fluent))
    initial = {str(fluent) for fluent, value in problem.initial_values.items() if value.is_true()}
    unreachable = []
    for atom in goals:
        key = str(goal_expression(problem, atom.positive))
        if atom.negated and key in initial and key not in deleted:
            unreachable.append(atom)
        elif not atom.negated and key not in initial and key not in added:
            unreachable.append(atom)
    return unreachable


def solve_problem(
    problem: Problem, planner: str = DEFAULT_PLANNER, timeout: float = DEFAULT_TIMEOUT_S, started: float | None = None,
    optimal_budget: float = OPTIMAL_BUDGET_S,
) -> PlanResult:
    """Solve with engine `planner` (or `auto`) within `timeout` seconds, then validate the plan.

    The limit runs from `started` (a time.monotonic() reading) when given, else from now.
    `auto` gives an optimal plan when an optimal engine proves one within `optimal_budget`
    seconds (and half the limit), else the plan of a satisficing engine; `optimal` says which.
    """
    if timeout <= 0:
        raise UsageError("the time limit must be positive")
    with _PLANNING:
        started = time.monotonic() if started is None else started
        if planner == AUTO:
            return _solve_auto(problem, timeout, started, optimal_budget)
        return _solve_with(problem, planner, timeout, started)


def _solve_auto(problem: Problem, timeout: float, started: float, optimal_budget: float) -> PlanResult:
    installed = set(available_planners())
    measured = _with_length_metric(problem)  # without a metric, engines never report an optimal plan
    budget_ends = started + min(optimal_budget, timeout / 2)
    for engine, settings, cap in _OPTIMAL_PORTFOLIO:
        left = budget_ends - time.monotonic()
        if engine not in installed or left <= 0.05:
            continue
        try:
            result = _solve_with(measured, engine, left if cap is None else min(left, cap), time.monotonic(), settings)
            return dataclasses.replace(result, planning_time_s=time.monotonic() - started)
        except (PlanningTimeout, PlannerError):
            continue  # the next engine, or a satisficing one, may still find a plan
    engine = next((name for name in _SATISFICING_FALLBACK if name in installed), None)
    if engine is None:
        raise UsageError(f"--planner auto needs one of {', '.join(_SATISFICING_FALLBACK)} installed")
    try:
        result = _solve_with(measured, engine, timeout - (time.monotonic() - started), time.monotonic())
        return dataclasses.replace(result, planning_time_s=time.monotonic() - started)  # every attempt counts
    except PlanningTimeout:
        raise PlanningTimeout(f"no engine found a plan within {timeout:g} s; raise --timeout") from None


def _with_length_metric(problem: Problem) -> Problem:
    if problem.quality_metrics:
        return problem
    measured = problem.clone()
    measured.add_quality_metric(MinimizeSequentialPlanLength())
    return finished(measured)


def _solve_with(problem: Problem, planner: str, timeout: float, started: float, settings: dict | None = None
                ) -> PlanResult:
    """One engine's plan, validated; `settings` are the engine's own parameters."""
    engine_problem, back = _fit_to_engine(problem, planner)
    remaining = max(timeout - (time.monotonic() - started), 0.1)  # compiling counts against the limit
    status, steps, log = _solve_with_limit(engine_problem, planner, remaining, settings or {})
    elapsed = time.monotonic() - started
    status_enum = PlanGenerationResultStatus[status] if status != "TIMEOUT" else PlanGenerationResultStatus.TIMEOUT
    if status_enum is PlanGenerationResultStatus.TIMEOUT:
        raise PlanningTimeout(f"{planner} found no plan within {timeout:g} s; raise --timeout or try --planner fast-downward")
    if status_enum in _UNSOLVABLE:
        raise Unsolvable(f"{planner} found that no plan reaches the goal")
    if status_enum not in POSITIVE_OUTCOMES:
        raise PlannerError(f"{planner} failed ({status}) without a plan{': ' + log if log else ''}")
    plan = SequentialPlan([
        ActionInstance(engine_problem.action(name), [engine_problem.object(arg) for arg in args]) for name, args in steps
    ])
    if back is not None:
        plan = plan.replace_action_instances(back)
    checked = time.monotonic()
    validation = _validate(problem, plan, planner)
    optimal = status_enum is PlanGenerationResultStatus.SOLVED_OPTIMALLY
    return PlanResult(tuple(ground_action(step) for step in plan.actions), planner, status,
                      elapsed, validation, optimal, time.monotonic() - checked)


def _fit_to_engine(problem: Problem, planner: str):
    """The problem in a kind the engine takes, and the map from its plan back; or why it cannot be."""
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


class _OutOfTime(BaseException):
    """Raised by the alarm inside an engine running in this process; a BaseException, so the
    engine's own `except Exception` cannot swallow it."""


def _solve_with_limit(problem: Problem, planner: str, timeout: float, settings: dict) -> tuple[str, list, str]:
    """The engine's answer as (status name, steps, log), or TIMEOUT once `timeout` seconds pass.

    Pure-Python engines run here, stopped at the limit by `deadline`, and engines that are
    programs of their own run here in a private working directory; a forked child would cost
    more than planning a pruned household problem. Anything else runs in a child process,
    killed at the limit.
    """
    if planner in _ALARM_STOPPABLE:
        try:
            with deadline(timeout), contextlib.redirect_stdout(io.StringIO()):  # stdout may be JSON
                return _engine_answer(problem, planner, timeout, settings)
        except PlanningTimeout:
            return "TIMEOUT", [], ""
    if planner in _OWN_PROCESS:
        with _scratch_directory():
            return _engine_answer(problem, planner, timeout, settings)
    return _solve_in_child(problem, planner, timeout, settings)


@contextlib.contextmanager
def _scratch_directory():
    """Work in a fresh temporary folder for the block, so two runs never share scratch files."""
    previous = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="cogplan-plan-") as scratch:
        os.chdir(scratch)
        try:
            yield
        finally:
            os.chdir(previous)


@contextlib.contextmanager
def deadline(seconds: float):
    """Raise PlanningTimeout in the block once `seconds` pass: by an alarm signal in the main thread,
    by an exception a timer thread raises in any other (Python code only, as pure-Python engines are)."""
    if threading.current_thread() is threading.main_thread():
        with _alarm_deadline(seconds):
            yield
    else:
        with _thread_deadline(seconds):
            yield


@contextlib.contextmanager
def _thread_deadline(seconds: float):
    """PlanningTimeout in this (not the main) thread after `seconds`: the timer thread raises _OutOfTime in
    it, and again every 50 ms, since one raised in a finaliser is swallowed there."""
    import ctypes

    target = ctypes.c_ulong(threading.get_ident())
    guard = threading.Lock()
    armed = True
    stop = threading.Event()

    def fire() -> None:
        if not stop.wait(max(seconds, 0.001)):
            while True:
                with guard:
                    if not armed:
                        return
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(target, ctypes.py_object(_OutOfTime))
                if stop.wait(0.05):
                    return

    timer = threading.Thread(target=fire, name="cogplan-deadline", daemon=True)
    timer.start()
    try:
        yield
    except _OutOfTime:
        raise PlanningTimeout(f"no plan within {seconds:g} s") from None
    finally:
        while True:
            try:
                with guard:
                    armed = False
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(target, None)  # one raised but not yet delivered
                break
            except _OutOfTime:  # delivered just as the block ended: it ended in time
                continue
        stop.set()


@contextlib.contextmanager
def _alarm_deadline(seconds: float):
    """PlanningTimeout in the block once `seconds` pass, by an alarm signal (the main thread only).

    The alarm repeats every 50 ms after the limit: an exception raised while Python runs a
    finaliser or a weakref callback is swallowed there (quietly), and the next one lands in
    the search.
    """
    armed = True  # off as soon as the block is left: a late alarm must not escape past here

    def out_of_time(signum, frame) -> None:
        if armed:
            raise _OutOfTime

    def unraisable(report) -> None:
        if not isinstance(report.exc_value, _OutOfTime):
            outer_hook(report)

    previous, outer_hook = signal.signal(signal.SIGALRM, out_of_time), sys.unraisablehook
    sys.unraisablehook = unraisable
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 0.001), 0.05)
    try:
        yield
    except _OutOfTime:
        armed = False
        raise PlanningTimeout(f"no plan within {seconds:g} s") from None
    finally:
        armed = False
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        sys.unraisablehook = outer_hook


def _solve_in_child(problem: Problem, planner: str, timeout: float, settings: dict) -> tuple[str, list, str]:
    """Run the engine in a forked process group, so a time limit holds even for engines that ignore it."""
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    scratch = tempfile.TemporaryDirectory(prefix="cogplan-plan-")
    child = context.Process(target=_child_solve, args=(problem, planner, timeout, settings, scratch.name, sender),
                            daemon=True)
    child.start()
    sender.close()
    try:
        if receiver.poll(timeout + 0.25):
            try:
                return receiver.recv()
            except EOFError:
                pass
            child.join(2)
            raise PlannerError(f"{planner} stopped without an answer (exit status {child.exitcode})")
        return "TIMEOUT", [], ""
    finally:
        _kill_group(child)
        receiver.close()
        scratch.cleanup()


def _child_solve(problem: Problem, planner: str, timeout: float, settings: dict, scratch: str, sender) -> None:
    os.setpgid(0, 0)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)  # engines print progress; the parent's stdout may be JSON
    # Engines write scratch files (Fast Downward's output.sas) into the working directory:
    # a folder of its own keeps two runs from overwriting each other's.
    os.chdir(scratch)
    try:
        sender.send(_engine_answer(problem, planner, timeout, settings))
    finally:
        sender.close()


def _engine_answer(problem: Problem, planner: str, timeout: float, settings: dict) -> tuple[str, list, str]:
    """Run the engine once: (status name, steps as (action, argument names), log); engine failures
    come back as INTERNAL_ERROR with the exception's text."""
    try:
        with OneshotPlanner(name=planner, params=settings or None) as engine:
            engine.skip_checks = True  # _fit_to_engine brought the problem into the engine's kind
            try:
                with warnings.catch_warnings():
                    # Engines that ignore the limit say so; the caller stops them at the limit anyway.
                    warnings.simplefilter("ignore")
                    result = engine.solve(problem, timeout=timeout)
            except BaseException:
                _stop_engine_program(engine)  # Ctrl-C or the alarm: the engine's program must not run on
                raise
    except Exception as exc:  # reported to the caller as an engine failure
        return "INTERNAL_ERROR", [], f"{type(exc).__name__}: {exc}"
    steps = [] if result.plan is None else [
        (step.action.name, [arg.object().name for arg in step.actual_parameters]) for step in result.plan.actions
    ]
    log = "; ".join(message.message for message in result.log_messages or [])[:500]
    return result.status.name, steps, log


def _stop_engine_program(engine) -> None:
    """Kill the program an engine started (unified-planning keeps it as `_process`), with its own children."""
    process = getattr(engine, "_process", None)
    if process is not None and process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGKILL)  # it runs in a session of its own
        except (ProcessLookupError, PermissionError):
            process.kill()
        process.wait()


def _kill_group(child) -> None:
    if child.pid is None:
        return
    try:
        os.killpg(child.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    child.join(5)


def _validate(problem: Problem, plan: SequentialPlan, planner: str) -> str:
    with PlanValidator(name="sequential_plan_validator") as validator:
        validator.skip_checks = True  # it takes any sequential plan of a classical problem
        result = validator.validate(problem, plan)
    if result.status is not ValidationResultStatus.VALID:
        reason = getattr(result, "reason", None) or getattr(result, "inapplicable_action", None) or ""
        raise PlannerError(f"the plan from {planner} does not validate ({result.status.name}) {reason}".strip())
    return result.status.name

