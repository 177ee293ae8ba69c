"""What a running tree did, in the protocol's words: each step once as it ends, each action's start and end, retries,
recoveries, time-outs, faults and changes perceived, as events and as the report's steps and incidents."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from py_trees.common import Status

from cogplan.backends.base import Backend
from cogplan.events import Event, EventKind, StepStatus
from cogplan.trees.behaviours import Recover, RunAction, TimeLimit
from cogplan.trees.compiler import plan_steps
from cogplan.world import WorldState

if TYPE_CHECKING:
    from cogplan.trees.executor import ExecutionReport

# A py_trees status that ends a step or an action, in the protocol's words.
STATUS_OF = {Status.SUCCESS: StepStatus.SUCCEEDED, Status.FAILURE: StepStatus.FAILED}


class StepLog:
    """Puts each step of a plan's tree in the report once, as it ends (or is stopped)."""

    def __init__(self, root, report: ExecutionReport, stage: int, plan: int):
        self.steps = [(step, step.action) for step in plan_steps(root)]
        self.report, self.stage, self.plan = report, stage, plan
        self.logged: set = set()

    def ended(self) -> list:
        """The steps that ended since the last call, logged."""
        ended = []
        for step, action in self.steps:
            if step.status not in (Status.SUCCESS, Status.FAILURE) or step.id in self.logged:
                continue
            skipped = step.skipped
            if step.status is Status.SUCCESS and not skipped:
                self.report.executed.append(str(action))
            self._log(step, action, StepStatus.SKIPPED if skipped else STATUS_OF[step.status])
            ended.append(step)
        return ended

    def stopped(self) -> None:
        """Before the tree is stopped: what had ended, and the step that was running, cancelled."""
        self.ended()
        for step, action in self.steps:
            if step.status is Status.RUNNING and step.id not in self.logged:
                self._log(step, action, StepStatus.CANCELLED)

    def _log(self, step, action, status: StepStatus) -> None:
        self.logged.add(step.id)
        self.report.steps.append({"action": str(action), "status": status, "stage": self.stage, "plan": self.plan})


def clock(backend: Backend) -> float | None:
    clock = getattr(backend, "sim_time_s", None)
    return None if clock is None else float(clock)


class Monitor:
    """Turns what changed in the tree and the world during a tick into events and incidents:
    actions started and ended, retries, recoveries, time-outs, faults the backend reports and
    atoms perception saw appear or vanish."""

    def __init__(self, root, backend: Backend, report: ExecutionReport, stage: int, emit, state: WorldState,
                 seen: list | None = None):
        """`seen` holds the state last perceived, shared by the monitors of trees ticked together, so that
        each change of the world is told once, by whichever tree saw it first."""
        self._seen = seen if seen is not None else [state]
        self._seen[0] = state
        self.root, self.backend, self.report, self.stage, self.emit = root, backend, report, stage, emit
        self.seen: dict[Any, tuple[int, Status]] = {}
        self._before: dict[Any, tuple[int, Status]] = {}
        self.last_failure: dict[Any, str] = {}

    def after_tick(self) -> None:
        # In the order things happened: ends of what ran on, starts, what the world did, quick ends.
        changed = [node for node in self.root.iterate()
                   if isinstance(node, (RunAction, Recover)) and self._changed(node)]
        for node in changed:
            if node.starts == self._before[node.id][0]:
                self._ended(node)
        started = [node for node in changed if node.starts > self._before[node.id][0]]
        for node in started:
            self._started(node)
        for incident in getattr(self.backend, "take_incidents", lambda: [])():
            kind = EventKind(incident.get("kind", EventKind.FAULT))
            self.emit(Event(kind, self.stage, incident["message"], data=dict(incident)))
            self.report.incidents.append(incident["message"])
        for node in started:
            self._ended(node)
        for node in self.root.iterate():
            if isinstance(node, TimeLimit) and node.timed_out and self.seen.get(node.id) != (0, Status.FAILURE):
                self.seen[node.id] = (0, Status.FAILURE)
                self.emit(Event(EventKind.TIMEOUT, self.stage, f"{node.decorated.name}: {node.feedback_message}",
                                         data={"action": node.decorated.name}))
                self.report.incidents.append(f"{node.decorated.name} ran past its time limit and was stopped")

    @staticmethod
    def _label(node) -> str:
        return f"recovering from {node.action}" if isinstance(node, Recover) else str(node.action)

    def _changed(self, node) -> bool:
        before = self.seen.get(node.id, (0, Status.INVALID))
        now = (node.starts, node.status)
        self._before[node.id] = before
        self.seen[node.id] = now
        return now != before

    def _started(self, node) -> None:
        action = str(node.action)
        if isinstance(node, Recover):
            self.emit(Event(EventKind.RECOVERY, self.stage, f"{action}: back to a safe pose",
                                     data={"action": action}))
            self.report.incidents.append(f"after {action} failed, the arm went back to a safe pose")
        elif node.starts > 1:
            self.report.retries += 1
            why = self.last_failure.get(node.id, "it failed")
            self.emit(Event(EventKind.RETRY, self.stage, f"{action}: attempt {node.starts}",
                                     data={"action": action, "attempt": node.starts}))
            self.report.incidents.append(f"{action} was tried again after {why}")
        if self.report.first_start_s is None:
            self.report.first_start_s = clock(self.backend)
        self.emit(Event(EventKind.ACTION_START, self.stage, self._label(node),
                                 data={"action": action, "attempt": node.starts, "recover": isinstance(node, Recover)}))

    def _ended(self, node) -> None:
        before = self._before[node.id]
        action = str(node.action)
        if node.status in (Status.SUCCESS, Status.FAILURE) or (node.status is Status.INVALID and before[1] is Status.RUNNING):
            status = StepStatus.CANCELLED if node.status is Status.INVALID else STATUS_OF[node.status]
            self.report.last_end_s = clock(self.backend)
            if node.status is Status.FAILURE:
                self.last_failure[node.id] = "it failed: " + node.feedback_message.removeprefix("failed: ")
            self.emit(Event(EventKind.ACTION_END, self.stage, f"{self._label(node)}: {status} ({node.feedback_message})",
                                     data={"action": action, "status": status, "feedback": node.feedback_message,
                                           "recover": isinstance(node, Recover)}))
            self._state_change()

    def _state_change(self) -> None:
        state = self.backend.perceive_state()
        before = self._seen[0]
        added = sorted(str(a) for a in state.facts - before.facts)
        removed = sorted(str(a) for a in before.facts - state.facts)
        self._seen[0] = state
        if added or removed:
            self.emit(Event(EventKind.STATE, self.stage, " ".join([f"+{a}" for a in added] + [f"-{a}" for a in removed]),
                                     data={"added": added, "removed": removed}))
