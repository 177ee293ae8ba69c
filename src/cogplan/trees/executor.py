"""Executes goal stages: plan, compile, tick the tree against a backend, and replan from what is observed."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, Sequence

import py_trees
from py_trees.common import Status

from cogplan.backends.base import Backend
from cogplan.events import Event, EventKind, StepStatus
from cogplan.errors import CannotBeDone, CogplanError, ExecutionFailed, Interrupted, PlanningTimeout, Unsolvable
from cogplan.trees.behaviours import STATE_KEY, Recover, RunAction, TimeLimit
from cogplan.trees.compiler import DEFAULT_RETRIES, Recoverable, compile_plan_to_tree, no_recovery, plan_steps
from cogplan.trees.parallel import compile_parallel_plan
from cogplan.trees.monitoring import Monitor, StepLog
from cogplan.trees.render import render_tree
from cogplan.world import Atom, GroundAction, WorldState

DEFAULT_MAX_REPLANS = 3
DEFAULT_MAX_TICKS = 200_000


class _Plan(Protocol):
    actions: tuple[GroundAction, ...]


Planner = Callable[[WorldState, Sequence[Atom]], _Plan]
# What to undo to leave things as found (see goals.tidy_goals): (observed state, stage goals) -> atoms.
Tidier = Callable[[WorldState, Sequence[Atom]], Sequence[Atom]]
# How a plan's steps may run at once (the session's, from planning.scheduling): the plan's actions ->
# (the edges (i, j) between 0-based steps to keep, the robot's turns included; the order to tick branches in;
# the steps that need the robot).
Orderer = Callable[[Sequence[GroundAction]], tuple[Sequence[tuple[int, int]], Sequence[int], frozenset[int]]]


@dataclass
class ExecutionReport:
    """What happened in a run, for the JSON output and the account to the operator."""

    success: bool = False
    plans: list[list[str]] = field(default_factory=list)
    executed: list[str] = field(default_factory=list)  # steps that succeeded, in order
    replans: int = 0
    ticks: int = 0
    final_state: WorldState | None = None
    error: CogplanError | None = None
    tidied: list[str] = field(default_factory=list)  # atoms made true again to leave things as found
    notes: list[str] = field(default_factory=list)
    retries: int = 0  # attempts of a step after its first
    incidents: list[str] = field(default_factory=list)  # what went wrong, and what was done, in plain words
    # Tidying given up on at the end, the command done: {"goals": [atoms], "why": the reason}.
    tidy_left: list[dict] = field(default_factory=list)
    # Every step begun, in order: {"action", "status" (a StepStatus), "stage", "plan" (its index in plans)}.
    steps: list[dict] = field(default_factory=list)
    # The backend's clock (simulated seconds, where it simulates) when the first action began and the last ended.
    first_start_s: float | None = None
    last_end_s: float | None = None

    @property
    def makespan_s(self) -> float | None:
        """Simulated time from the first action's start to the last action's end; None without a clock or actions."""
        if self.first_start_s is None or self.last_end_s is None:
            return None
        return round(self.last_end_s - self.first_start_s, 3)


class ExecutionInterrupted(KeyboardInterrupt):
    """Ctrl-C (or a cancel) stopped the run: still a KeyboardInterrupt, carrying the report up to the stop.

    The report's error is an Interrupted naming the step that was stopped; its `steps` end with it.
    """

    def __init__(self, report: ExecutionReport) -> None:
        super().__init__(report.error.message if report.error is not None else "interrupted")
        self.report = report


def execute_stages(
    stages: Sequence[Sequence[Atom]],
    backend: Backend,
    planner: Planner,
    retries: int = DEFAULT_RETRIES,
    max_replans: int = DEFAULT_MAX_REPLANS,
    max_ticks: int = DEFAULT_MAX_TICKS,
    on_event: Callable[[Event], None] | None = None,
    recoverable: Recoverable = no_recovery,
    tidy: Tidier | None = None,
    orderer: Orderer | None = None,
) -> ExecutionReport:
    """Reach each stage's goals in turn; planning errors end the run, failures trigger replanning.

    `stages` are the goals that must hold after each stage (see GoalStages.cumulative). With
    `tidy`, each later stage also undoes what the stages before it left (a container open, a
    tool out), and a last stage what the last one left, planned with the stage's goals so that
    a door is shut while the robot stands at it. Tidying never fails a command: it replans on a
    budget of its own, and what it cannot do is put off to the end, then left, with a note, an
    incident and an entry in `tidy_left`; the stage's goals, if they no longer hold, are reached
    alone on theirs (`max_replans` for the goals of the whole command).

    With `orderer`, each plan runs as a parallel tree (trees.parallel): steps that need not wait for
    each other run at once, an appliance working while the robot does something else. Without it,
    one step at a time.
    """
    report = ExecutionReport()
    emit = _timestamped(on_event or (lambda event: None), backend)
    blackboard = py_trees.blackboard.Client(name="executor")
    blackboard.register_key(key=STATE_KEY, access=py_trees.common.Access.WRITE)
    run = dict(backend=backend, planner=planner, retries=retries, max_ticks=max_ticks,
               report=report, blackboard=blackboard, emit=emit, recoverable=recoverable, orderer=orderer,
               carried=[], seen=[backend.perceive_state()])
    budget = _Budget(max_replans)  # the goals'; tidying's attempts have budgets of their own
    try:
        for index, goals in enumerate(stages):
            # In parallel, a stage with more after it may leave an appliance working for the next (see _run_stage).
            hand_over = orderer is not None and (index < len(stages) - 1 or tidy is not None)
            if tidy is None or index == 0:
                _run_stage(index, tuple(goals), budget=budget, hand_over=hand_over, **run)
            else:
                _tidy_stage(index, tuple(goals), tidy, run, budget, hand_over=hand_over)
        if tidy is not None and stages:
            _tidy_stage(len(stages), tuple(stages[-1]), tidy, run, budget, name="tidy up")
        if stages and (run["carried"] or not backend.perceive_state().holds_all(stages[-1])):
            _run_stage(len(stages) - 1, tuple(stages[-1]), budget=budget, **run)  # what was carried on ends first
        report.success = True
    except CogplanError as error:
        report.error = error
    except KeyboardInterrupt as stop:  # the tree has been stopped (see _run_stage); the caller decides what next
        stopped = [step["action"] for step in report.steps if step["status"] == StepStatus.CANCELLED]
        during = f" during {stopped[-1]}" if stopped else ""
        report.error = Interrupted(f"interrupted{during}: the world is as the robot left it")
        report.final_state = backend.perceive_state()
        raise ExecutionInterrupted(report) from stop
    report.final_state = backend.perceive_state()
    return report


@dataclass
class _Budget:
    """Replans allowed, and those spent."""

    limit: int
    spent: int = 0


def _tidy_stage(index: int, goals: tuple, tidy: Tidier, run: dict, budget: _Budget, name: str | None = None,
                hand_over: bool = False) -> None:
    """Run a stage with what tidying adds to it, on a replan budget of its own. When the additions cannot
    be planned or done, they are put off to the end (a door an item lies in the way of shuts then), and
    there left as they are, the command done; the stage's goals, if they do not hold, are reached alone."""
    report, backend = run["report"], run["backend"]
    expected = carried_outcome(run["carried"], backend.perceive_state())  # an appliance at work switches itself off
    extra = tuple(atom for atom in tidy(expected, goals) if atom not in goals)
    if not extra:
        if name is None:
            _run_stage(index, goals, budget=budget, hand_over=hand_over, **run)
        return
    try:
        _run_stage(index, goals + extra, name=name, budget=_Budget(budget.limit), hand_over=hand_over, **run)
    except (Unsolvable, PlanningTimeout, CannotBeDone, ExecutionFailed) as error:
        state = backend.perceive_state()
        left = [str(atom) for atom in extra if not state.holds(atom)] or [str(atom) for atom in extra]
        at_the_end = name is not None
        report.notes.append(f"{'left as it is' if at_the_end else 'put off to the end'}: {' '.join(left)} "
                            f"({error.message})")
        if at_the_end:
            report.tidy_left.append({"goals": left, "why": error.message})
            report.incidents.append(f"tidying was given up, the command done: {' '.join(left)} left ({error.message})")
        if not state.holds_all(goals):
            _run_stage(index, goals, budget=budget, hand_over=hand_over, **run)
        return
    report.tidied.extend(str(atom) for atom in extra if str(atom) not in report.tidied)


def _run_stage(
    index, goals, backend, planner, retries, budget: _Budget, max_ticks, report, blackboard, emit, recoverable,
    orderer: Orderer | None = None, carried: list | None = None, seen: list | None = None, name: str | None = None,
    hand_over: bool = False,
) -> None:
    """Plan and run until `goals` hold. With `hand_over` (a stage with one after it, run in parallel), the
    stage ends once only an appliance's work is left running: that tree is carried on, ticked beside the
    next stage's, whose plan starts from the state it will leave; the next stage without hand-over waits
    for what is carried before it checks its goals."""
    carried = carried if carried is not None else []
    attempts = 0
    hopeless: dict[str, tuple[str, WorldState]] = {}  # action -> why it cannot be done, and the state it failed in
    while True:
        if not hand_over:
            _finish_carried(carried, max_ticks, report, backend)
        state = backend.perceive_state()
        expected = carried_outcome(carried, state)
        if expected.holds_all(goals):
            emit(Event(EventKind.STAGE_DONE, index, "goals hold: " + " ".join(map(str, goals))
                       + (" once what is running ends" if expected is not state else "")))
            return
        if attempts > 0:
            if budget.spent >= budget.limit:
                raise ExecutionFailed(
                    f"{name or f'stage {index + 1}'} failed after {budget.spent} replan(s); still unmet: "
                    + " ".join(map(str, state.unmet(goals))),
                    [str(atom) for atom in state.unmet(goals)],
                )
            report.replans += 1
            budget.spent += 1
            emit(Event(EventKind.REPLAN, index, f"replanning from the observed state (replan {report.replans})",
                                data={"replan": report.replans, "unmet": [str(a) for a in state.unmet(goals)]}))
        attempts += 1
        plan = planner(expected, goals)
        _give_up_on_repeats(plan.actions, hopeless, state, goals)
        steps = [str(action) for action in plan.actions]
        report.plans.append(steps)
        if attempts > 1:
            report.incidents.append(
                "the robot replanned from what it saw and went on with " + (", ".join(steps) or "nothing left to do"))
        root, robot_steps = _compiled(plan.actions, orderer, carried, retries=retries, name=name or f"stage {index + 1}",
                                      recoverable=recoverable)
        tree = py_trees.trees.BehaviourTree(root)
        tree.setup(backend=backend)
        blackboard.set(STATE_KEY, state)
        emit(Event(EventKind.PLAN, index, "plan: " + " ".join(steps), render_tree(root), data={"steps": steps}))
        own = Running(tree, root, Monitor(root, backend, report, index, emit, state, seen),
                      StepLog(root, report, index, len(report.plans) - 1), robot_steps if hand_over else None)
        try:
            handed = _tick_until_done(own, carried, max_ticks, report, index, emit, getattr(backend, "begin_tick", None))
        except KeyboardInterrupt:  # Ctrl-C: the running skills are cancelled and the robot halts where it is
            for running in (*carried, own):
                running.stop()
            carried.clear()
            raise
        if handed:
            carried.append(own)
            emit(Event(EventKind.STAGE_DONE, index, "goals hold: " + " ".join(map(str, goals)) + " once what is running ends"))
            return
        tree.shutdown()
        cannot = {str(node.action): node.cannot for node in root.iterate() if isinstance(node, RunAction) and node.cannot}
        if cannot:
            failed_in = backend.perceive_state()
            hopeless.update((action, (why, failed_in)) for action, why in cannot.items())


def _compiled(actions: Sequence[GroundAction], orderer: Orderer | None, carried: Sequence["Running"],
              **options: Any) -> tuple[py_trees.behaviour.Behaviour, frozenset[str]]:
    """The plan's tree, and which of its actions need the robot: parallel where an orderer says how
    its steps may overlap, its steps waiting for carried ones they interfere with; else one step after another."""
    if orderer is None or not actions:
        return compile_plan_to_tree(actions, **options), frozenset(map(str, actions))
    pending = [step for running in carried for step in running.pending()]
    edges, branch_order, robot = orderer([step.action for step in pending] + list(actions))
    shift = len(pending)
    waits_on: dict[int, list] = {}
    for i, j in edges:
        if i < shift <= j:
            waits_on.setdefault(j - shift, []).append(pending[i])
    own = [(i - shift, j - shift) for i, j in edges if i >= shift and j >= shift]
    branches = [step - shift for step in branch_order if step >= shift]
    root = compile_parallel_plan(actions, own, branch_order=branches, waits_on=waits_on, **options)
    return root, frozenset(str(actions[step - shift]) for step in robot if step >= shift)


def _give_up_on_repeats(actions: Sequence[GroundAction], hopeless: dict[str, tuple[str, WorldState]],
                        state: WorldState, goals: Sequence[Atom]) -> None:
    """A replan that would run again an action that said it cannot be done, in the state it said
    so, would fail the same way: the run ends, saying plainly what cannot be done and why."""
    for action in actions:
        why, failed_in = hopeless.get(str(action), (None, None))
        if why is not None and failed_in.facts == state.facts:
            raise CannotBeDone(f"{action} cannot be done: {why}", [str(atom) for atom in state.unmet(goals)])


def _timestamped(emit: Callable[[Event], None], backend: Backend) -> Callable[[Event], None]:
    """`emit` with the backend's simulated time put in each event's data (where it simulates)."""
    def stamped(event: Event) -> None:
        clock = getattr(backend, "sim_time_s", None)
        if clock is not None and "t" not in event.data:
            event.data["t"] = round(float(clock), 3)
        emit(event)
    return stamped


def _tick_until_done(own: "Running", carried: list, max_ticks, report, index, emit,
                     begin_tick: Callable[[], None] | None = None) -> bool:
    """Tick the stage's tree, and the trees carried from stages before, until it ends (False) or may be
    handed over (True): only work that needs no robot left, all of it begun."""
    said: dict[Any, str] = {}  # what each running action last said, so that each change is told once
    while True:
        if begin_tick is not None:
            begin_tick()  # actions running side by side step the world once a tick between them
        for running in (*carried, own):
            running.tree.tick()
            running.monitor.after_tick()
        report.ticks += 1
        emit(Event(EventKind.TICK, index, "", data={"root": own.root}))  # for live viewers; traces keep no ticks
        for running in (*carried, own):
            for node in running.root.iterate():
                if isinstance(node, (RunAction, Recover)) and node.status is Status.RUNNING \
                        and node.feedback_message != said.get(node.id):
                    said[node.id] = node.feedback_message
                    emit(Event(EventKind.FEEDBACK, index, f"{node.name}: {node.feedback_message}"))
            for step in running.log.ended():
                emit(Event(EventKind.STEP, index, f"{step.name}: {step.status.value}",
                           render_tree(running.root, show_status=True)))
        carried[:] = [running for running in carried if running.root.status is Status.RUNNING]
        if own.root.status is not Status.RUNNING:
            return False
        if own.may_hand_over():
            return True
        if report.ticks >= max_ticks:
            for running in (*carried, own):
                running.stop()
            raise ExecutionFailed(f"the run used up its {max_ticks} ticks")


def _finish_carried(carried: list, max_ticks: int, report: ExecutionReport, backend: Backend) -> None:
    """Tick what earlier stages left running until it ends: the next check of goals reads what it did."""
    begin_tick = getattr(backend, "begin_tick", None)
    while carried:
        if begin_tick is not None:
            begin_tick()
        for running in carried:
            running.tree.tick()
            running.monitor.after_tick()
            running.log.ended()
        report.ticks += 1
        carried[:] = [running for running in carried if running.root.status is Status.RUNNING]
        if report.ticks >= max_ticks:
            for running in carried:
                running.stop()
            raise ExecutionFailed(f"the run used up its {max_ticks} ticks")


@dataclass
class Running:
    """A stage's tree being ticked, with its monitor and step log; `robot_steps`, when it may be handed
    over, says which of its actions need the robot."""

    tree: py_trees.trees.BehaviourTree
    root: py_trees.behaviour.Behaviour
    monitor: Monitor
    log: StepLog
    robot_steps: frozenset[str] | None = None

    def pending(self) -> list:
        """Its steps not yet ended."""
        return [step for step in plan_steps(self.root) if step.status not in (Status.SUCCESS, Status.FAILURE)]

    def may_hand_over(self) -> bool:
        """Every robot step ended well and what is left, needing no robot, has begun."""
        if self.robot_steps is None or self.root.status is not Status.RUNNING:
            return False
        pending = self.pending()
        return bool(pending) and all(str(step.action) not in self.robot_steps and step.status is Status.RUNNING
                                     for step in pending)

    def stop(self) -> None:
        self.log.stopped()
        self.root.stop(Status.INVALID)
        self.monitor.after_tick()


def carried_outcome(carried: Sequence[Running], state: WorldState) -> WorldState:
    """`state` as it will be once the carried steps still running have done their work; `state` itself when none run."""
    outcome = state
    for running in carried:
        for step in running.pending():
            outcome = step.action.apply(outcome)
    return outcome
