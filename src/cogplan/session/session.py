"""The run, put together once: a `Session` understands, plans, executes, traces and records each command.

Every front end is an adapter over it: `cogplan run` and `plan` make a session for one command,
`cogplan shell` keeps one for many, the server and the ROS 2 node keep one per client session
(through `LiveSession`), and the batch evaluations make one per description. A session holds a
world (the scene), the backend acting in it (started on the first command that needs it), what
earlier commands named (for "it") and what the household told (habits, names, preferences): in its memory (`config.memory`, shared by
every process that names the same file, `session/household.py`) or, without one, for the session's
length. Each command leaves things as
they were when it started; Ctrl-C stops the command (the tree halts the running skill), and a
cancel from another thread does the same at the next tick.
"""

from __future__ import annotations

import os
import threading
import time
import uuid
from dataclasses import replace
from typing import Callable, Sequence

from cogplan.backends.base import BackendMaker
from cogplan.errors import CogplanError, InternalError, Interrupted, Unsolvable, UsageError
from cogplan.events import Event, EventKind
from cogplan.session.config import RunConfig
from cogplan.session.plans import CommandPlan, plan_understanding
from cogplan.session.result import RunInterrupted, RunResult
from cogplan.session.understanding import Chooser, Understanding, understand
from cogplan.trees import ExecutionInterrupted, ExecutionReport
from cogplan.world import Atom, Scene, WorldState

MENTIONS_KEPT = 20  # what earlier commands named, for pronouns: enough to reach back, not the whole session
EventHandler = Callable[[Event], None]


class _Cancelled(KeyboardInterrupt):
    """Raised in the run's own thread at its next tick after `Session.cancel()`: the run stops as Ctrl-C stops it."""


class Session:
    """One world and its backend, and what was said, kept from one command to the next."""

    def __init__(self, config: RunConfig | None = None, scene: Scene | None = None, *, backend=None,
                 choose: Chooser | None = None, front_end: str = "session",
                 make_backend: BackendMaker | None = None, acts: bool = True) -> None:
        """`scene` defaults to `config.scene` read from its file; `backend` to one started on the first
        command that acts (by `make_backend` when given, again after each reset, else by name); `choose`
        answers "which one?" (a person at a terminal, or a chooser of one's own), else `config.chooser`
        says who does; `front_end` names the front end in the run records. A session that only plans
        (not `acts`) leaves the room unlaid: a layout is the backend's."""
        from cogplan.world import load_scene

        self.config = config or RunConfig()
        self.scene = scene if scene is not None else load_scene(self.config.scene)
        if not self.scene.robots:
            from cogplan.world.robots import robots_in, with_robots

            self.scene = with_robots(self.scene, self.config.robots or robots_in(self.scene))
        self._make_backend = make_backend
        self.backend_name = make_backend.name if make_backend is not None else self.config.backend_for(self.scene)
        self._options = self.config.backend_options(self.backend_name)  # what the backend cannot do is said now
        if acts and self.backend_name == "pybullet" and backend is None:
            from cogplan.world.layout import laid_out

            laid_out(self.scene)  # a room that cannot be laid out is a usage error now, not a failed run
        self.id = uuid.uuid4().hex[:12]
        self.choose = choose
        self.front_end = front_end
        self.mentions: tuple = ()
        self.memory = None  # the household's memory (session.household.HouseholdMemory), where the config names one
        from cogplan.session.household import HouseholdMemory, ToldInSession

        if self.config.memory:
            self.memory = HouseholdMemory(self.config.memory, self.scene)
            self.memory.habits()  # a file that cannot be used is said now, not at the first command
        self._told = self.memory or ToldInSession(self.scene)  # what the household told: kept in memory, or here
        self.last: RunResult | None = None
        self.last_tree = ""  # the last command's tree as text, with its statuses
        self._backend = backend
        self._cancel = threading.Event()
        self._closed = False

    # --- the world ------------------------------------------------------------------------------

    @property
    def backend(self):
        """The backend, started now if no command has needed it yet."""
        if self._closed:
            raise UsageError(f"session {self.id} is closed")
        if self._backend is None and self._make_backend is not None:
            self._backend = self._make_backend(self.scene)
        elif self._backend is None:
            from cogplan.backends import create_backend

            self._backend = create_backend(self.backend_name, self.scene, **self._options)
        return self._backend

    @property
    def started(self) -> bool:
        """Whether the backend is running (it starts with the first command that acts)."""
        return self._backend is not None

    @property
    def state(self) -> WorldState:
        """The state as the backend observes it now; the scene's own before the backend starts."""
        return self._backend.perceive_state() if self._backend is not None else self.scene.initial_state

    def warm_up(self) -> None:
        """Load the language model and the planning layer now, and start the backend, rather than on the first command."""
        from cogplan.language import language_model
        from cogplan.planning import warm_up

        language_model()
        warm_up(self.scene)
        self.backend  # noqa: B018 - started now

    # --- understanding and planning ----------------------------------------------------------------

    @property
    def habits(self) -> tuple:
        """The household's habits in force: its memory's now (another process may have told one), else those
        told in this session."""
        return self._told.habits()

    def understand(self, command: str) -> Understanding:
        """`command` read against the state now, with what earlier commands named and the habits told;
        the session remembers what this one names and the habits it states (in the memory, committed
        before this returns, so a habit acknowledged is a habit kept)."""
        understanding = understand(command, self.scene, self.state, choose=self._chooser(command),
                                   mentions=self.mentions, nlu=self.config.reader, **self._told.known())
        self.mentions = (understanding.mentions or self.mentions)[-MENTIONS_KEPT:]
        told = understanding.reading.told if understanding.reading is not None else ()
        if understanding.noted or told:
            understanding = replace(understanding, habits=self._told.tell(understanding.noted, told))
        return understanding

    def plan(self, command: str) -> CommandPlan:
        """Understand and plan `command` from the state now, without running it."""
        from cogplan.planning import plans_remembered

        with plans_remembered():
            understanding = understand(command, self.scene, self.state, choose=self._chooser(command),
                                       mentions=self.mentions, nlu=self.config.reader, **self._told.known())
            planned = plan_understanding(understanding, self.scene, self.state, self.config.planner, self.config.timeout)
            return replace(planned, sequential=self.config.sequential)

    def _chooser(self, command: str) -> Chooser | None:
        if self.choose is not None:
            return self.choose
        if self.config.chooser == "nearest":
            from cogplan.session.choosing import nearest_chooser

            return nearest_chooser(command, self.scene, self.config.planner, self.config.timeout)
        return None

    # --- running -------------------------------------------------------------------------------------

    def run(self, command: str, on_event: EventHandler | None = None, *, argv: Sequence[str] | None = None,
            last: bool = False) -> RunResult:
        """Understand `command` against the observed state, then plan and execute it; trace and record it.

        Errors of understanding, planning and execution are in the result, never raised. Ctrl-C stops
        the command, is recorded, and raises RunInterrupted with the result; `cancel()` stops it the
        same way but the result is returned. With `last`, the session closes before the run is
        recorded, so that the record names the recording the backend saved on closing.
        """
        from cogplan.planning import plans_remembered

        self._cancel.clear()
        started = time.monotonic()
        trace = self._open_trace(command)
        before = backend_figures(self._backend)
        understanding, stop = None, None
        try:
            with plans_remembered():  # choosing a candidate plans what executing it plans again
                understanding = self.understand(command)
                report = self._execute(understanding, self._watching(trace, on_event))
                understanding = answered_after_looking(understanding, self.scene, report)
        except CogplanError as error:  # not understood, or the backend could not start
            report = self._nothing_done(error)
        except ExecutionInterrupted as interrupt:  # stopped mid-plan: the steps done and the one stopped
            stop, report = interrupt, interrupt.report
            report.error = Interrupted(f"interrupted: stopped {command!r} {_during(report.error.message)}")
        except KeyboardInterrupt as interrupt:  # before anything ran
            stop = interrupt
            report = self._nothing_done(Interrupted(f"interrupted: stopped {command!r} before it ran: nothing was done"))
        except Exception as exc:  # a bug in cogplan: this command fails, the session goes on
            if os.environ.get("COGPLAN_DEBUG"):
                raise
            report = self._nothing_done(InternalError(f"internal error: {type(exc).__name__}: {exc}"))
        figures = _since(before, backend_figures(self._backend))
        result = RunResult(command, self.backend_name, report, understanding, time.monotonic() - started, figures,
                           self.id, str(trace.path) if trace is not None else None)
        by_the_operator = stop is not None and not self._cancel.is_set()  # Ctrl-C, not a cancel
        _end_trace(trace, result, by_the_operator)
        if last:
            result = replace(result, recording=self.close())
        result = self._record(result, argv)
        self.last = result
        if by_the_operator:
            raise RunInterrupted(result) from stop
        return result

    def _execute(self, understanding: Understanding, emit: EventHandler) -> ExecutionReport:
        """Plan and execute an understood command on the backend. Before the backend started, the command
        was read against the scene's file; a question is then answered again from what the robot observes."""
        fresh = not self.started
        found = self.scene.initial_state if fresh else self.state
        backend = self.backend
        if fresh and understanding.answer is not None:
            from cogplan.language.readers.questions import read_question

            understanding = replace(understanding, answer=read_question(
                understanding.command, self.scene, backend.perceive_state()) or understanding.answer)
        return execute_understanding(understanding, self.scene, backend, self.config, found, emit)

    def _watching(self, trace, on_event: EventHandler | None) -> EventHandler:
        def watch(event: Event) -> None:
            if event.kind is EventKind.TICK and self._cancel.is_set():
                raise _Cancelled()
            if trace is not None:
                trace.event(event)
            if event.tree_text:
                self.last_tree = event.tree_text
            if on_event is not None:
                on_event(event)
        return watch

    def _nothing_done(self, error: CogplanError) -> ExecutionReport:
        return ExecutionReport(success=False, error=error,
                               final_state=self._backend.perceive_state() if self._backend is not None else None)

    def cancel(self) -> None:
        """Stop the running command at its next tick (from another thread); the robot halts where it is."""
        self._cancel.set()

    # --- traces and records ----------------------------------------------------------------------------

    def _open_trace(self, command: str):
        """The command's trace, its run_start written: `config.trace`, else beside the run records; none when
        records are not kept, or when the default folder cannot be written (the run still runs)."""
        from cogplan.records import trace_path
        from cogplan.trace import TraceWriter

        if not self.config.keep_records and self.config.trace is None:
            return None
        path = self.config.trace or trace_path(command)
        try:
            trace = TraceWriter(path, durable=self.config.durable_trace)
        except OSError as exc:
            if self.config.trace is not None:
                raise UsageError(f"cannot write the trace {path}: {exc.strerror or exc}") from None
            return None
        trace.write(EventKind.RUN_START, command=command, scene=self.scene.name, backend=self.backend_name,
                    seed=self.config.seed, inject=self._options.get("faults", {}), session=self.id)
        return trace

    def _record(self, result: RunResult, argv: Sequence[str] | None) -> RunResult:
        if not self.config.keep_records:
            return result
        from cogplan.records import record_run

        path = record_run({"argv": list(argv) if argv is not None else [self.front_end, result.command],
                           **result.to_json()})
        return replace(result, record=str(path)) if path is not None else result

    # --- what the session remembers ------------------------------------------------------------------

    def forget(self, what: str = "") -> tuple:
        """Drop what the household told about `what` (everything when empty): its habits, the names it gave
        and its preferences (`HouseholdMemory.forget`, `ToldInSession.forget`); what was forgotten."""
        return self._told.forget(what)

    def reset(self) -> None:
        """Back to the scene's start: a new backend, nothing mentioned, no last command (habits stay)."""
        if self._backend is not None:
            self._backend.close()
            self._backend = None
        self.mentions, self.last, self.last_tree = (), None, ""

    def close(self) -> str | None:
        """Close the backend (a recording is saved); the recording's path, where one was made."""
        backend, self._backend, self._closed = self._backend, None, True
        if backend is None:
            return None
        backend.close()
        recording = getattr(backend, "recording_path", None)
        return str(recording) if recording else None

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def answered_after_looking(understanding: Understanding, scene: Scene, report: ExecutionReport) -> Understanding:
    """A question the robot went to look for first ("see if the apple is in the fridge"), answered from what
    it perceived by the end of the run."""
    asked = understanding.reading.asked if understanding.reading is not None else None
    if not asked or report.final_state is None:
        return understanding
    from cogplan.language.readers.questions import read_question

    return replace(understanding, answer=read_question(asked, scene, report.final_state))


def execute_understanding(understanding: Understanding, scene: Scene, backend, config: RunConfig,
                          found: WorldState, on_event: EventHandler | None = None) -> ExecutionReport:
    """Plan and execute an understood command on a backend that is running, stage after stage.

    What the command opens or takes on the way is put back as it was in `found`; without
    `config.recovery`, no step gets a recovery branch. A question is answered: nothing is done.
    """
    from cogplan.goals import left_as_commanded, tidy_goals
    from cogplan.session.unreachable import explained
    from cogplan.planning import settle_choices
    from cogplan.planning.allocation import plan_for_robots
    from cogplan.planning.scheduling import plan_orderer
    from cogplan.trees import execute_stages

    if understanding.answer is not None:
        return ExecutionReport(success=True, final_state=backend.perceive_state())
    kept = understanding.constraints

    def plan(state: WorldState, goals: Sequence[Atom]):
        planning = kept.planning_state(state) if kept else state
        settled = settle_choices(goals, state, scene)
        try:
            return plan_for_robots(scene, planning, settled, config.planner, config.timeout, understanding.robots(scene))
        except Unsolvable as error:  # the world changed under the run: say what blocks the goal now
            raise explained(error, scene, kept.planning_state(found) if kept else found, planning, settled) from None

    named = left_as_commanded(understanding.goals.stages, scene)

    def tidy(state: WorldState, goals: Sequence[Atom]):
        return tidy_goals(scene, found, state, goals, named)

    return execute_stages(
        understanding.goals.cumulative(), backend, plan, retries=config.retries, max_replans=config.max_replans,
        on_event=on_event, recoverable=scene.domain.recovers if config.recovery else (lambda name: False), tidy=tidy,
        orderer=None if config.sequential else plan_orderer(scene),
    )


def run_once(command: str, config: RunConfig | None = None, scene: Scene | None = None, *,
             on_event: EventHandler | None = None, choose: Chooser | None = None,
             argv: Sequence[str] | None = None, front_end: str = "run") -> RunResult:
    """One command in a world of its own, started and closed for it (`cogplan run`)."""
    session = Session(config, scene, choose=choose, front_end=front_end)
    try:
        return session.run(command, on_event, argv=argv, last=True)
    finally:
        session.close()


def backend_figures(backend) -> dict[str, float]:
    """Simulated seconds and the wall seconds spent simulating them, where the backend simulates."""
    figures = {}
    for name, key in (("sim_time_s", "sim_time_s"), ("wall_time_s", "physics_wall_time_s")):
        value = getattr(backend, name, None) if backend is not None else None
        if value is not None:
            figures[key] = round(float(value), 3)
    return figures


def _since(before: dict[str, float], after: dict[str, float]) -> dict[str, float]:
    return {key: round(after[key] - before.get(key, 0.0), 3) for key in after}


def _during(message: str) -> str:
    """The executor's "interrupted during X: …" as "during X: …"."""
    return message.removeprefix("interrupted").lstrip(": ") or "while it ran"


def _end_trace(trace, result: RunResult, by_the_operator: bool) -> None:
    """The trace's last line: `interrupted` when Ctrl-C stopped the run (a trace cut short by its operator),
    else `run_end` with how it ended (a cancel included), and the file closed."""
    if trace is None:
        return
    report = result.report
    if by_the_operator:
        trace.write(EventKind.INTERRUPTED, message="interrupted by the operator (Ctrl-C)")
    else:
        trace.write(EventKind.RUN_END, success=report.success, replans=report.replans, retries=report.retries,
                    message=report.error.message if report.error is not None else "")
    trace.close()
