"""The leaf behaviours of cogplan's trees: state checks, actions and recovery, on py_trees' life cycle.

The observed world state lives on the blackboard under ``/cogplan/state``; actions
write it after every skill ends (from the backend's perception), conditions read it.
"""

from __future__ import annotations

from typing import Any, Sequence

import py_trees
from py_trees.common import Access, Status

from cogplan.backends.base import Backend, Skill, SkillStatus
from cogplan.world import Atom, GroundAction, WorldState

STATE_KEY = "/cogplan/state"


def _state_client(owner: str, write: bool) -> py_trees.blackboard.Client:
    client = py_trees.blackboard.Client(name=owner)
    client.register_key(key=STATE_KEY, access=Access.WRITE if write else Access.READ)
    return client


class AtomsHold(py_trees.behaviour.Behaviour):
    """Succeeds when every literal in `atoms` holds in the observed state, fails otherwise."""

    def __init__(self, name: str, atoms: Sequence[Atom]) -> None:
        super().__init__(name)
        self.atoms = tuple(atoms)
        self.blackboard = _state_client(name, write=False)

    def update(self) -> Status:
        state: WorldState = self.blackboard.get(STATE_KEY)
        unmet = state.unmet(self.atoms)
        if unmet:
            self.feedback_message = "not yet: " + " ".join(map(str, unmet))
            return Status.FAILURE
        self.feedback_message = "holds"
        return Status.SUCCESS


class _SkillBehaviour(py_trees.behaviour.Behaviour):
    """Starts a backend skill in initialise(), steps it once per tick in update()."""

    def __init__(self, name: str, action: GroundAction) -> None:
        super().__init__(name)
        self.action = action
        self.backend: Backend | None = None
        self.skill: Skill | None = None
        self.blackboard = _state_client(name, write=True)

    def setup(self, **kwargs: Any) -> None:
        backend = kwargs.get("backend")
        if backend is None:
            raise KeyError(f"{self.name}: setup() needs backend=<Backend>")
        self.backend = backend

    def start_skill(self) -> Skill:
        raise NotImplementedError

    starts = 0  # how many times the tree has started this behaviour (a retry starts it again)
    cannot: str | None = None  # why the last attempt failed in a way another would repeat (the skill's `cannot`)

    def initialise(self) -> None:
        self.starts += 1
        self.cannot = None
        self.skill = self.start_skill()
        self.feedback_message = "started"

    def update(self) -> Status:
        assert self.skill is not None, "initialise() starts the skill"
        status = self.skill.step()
        self.feedback_message = self.skill.feedback
        if status is SkillStatus.RUNNING:
            return Status.RUNNING
        if status is SkillStatus.FAILED:
            self.cannot = getattr(self.skill, "cannot", None)
        self.blackboard.set(STATE_KEY, self.backend.perceive_state())
        return self.judge(status)

    def judge(self, status: SkillStatus) -> Status:
        return Status.SUCCESS if status is SkillStatus.SUCCEEDED else Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if new_status is Status.INVALID and self.skill is not None and self.status is Status.RUNNING:
            self.skill.cancel()  # pre-empted: stop the robot where it is
        self.skill = None


class RunAction(_SkillBehaviour):
    """Carries out one plan step; succeeds only when the observed state shows its effects.

    `parameters` are the PDDL action's parameter names, when known, for exports that label the
    step's arguments (BehaviorTree.CPP's ports); they do not change how it runs.
    """

    def __init__(self, name: str, action: GroundAction, parameters: Sequence[str] = ()) -> None:
        super().__init__(name, action)
        self.parameters = tuple(parameters)

    def start_skill(self) -> Skill:
        return self.backend.start(self.action)

    def judge(self, status: SkillStatus) -> Status:
        if status is not SkillStatus.SUCCEEDED:
            return Status.FAILURE
        state: WorldState = self.blackboard.get(STATE_KEY)
        missing = state.unmet(self.action.effects)
        if missing:
            self.feedback_message = "reported done, but not observed: " + " ".join(map(str, missing))
            return Status.FAILURE
        return Status.SUCCESS


class Recover(_SkillBehaviour):
    """Brings the robot back to a safe pose after its action failed every retry."""

    def start_skill(self) -> Skill:
        return self.backend.recover(self.action)


class RetryWhileHopeful(py_trees.decorators.Retry):
    """py_trees' Retry, except that an action whose skill said trying again cannot help (the item
    is out of reach from every side) fails at once rather than repeating the same failure."""

    def update(self) -> Status:
        if self.decorated.status is Status.FAILURE and _cannot(self.decorated):
            self.failures = self.num_failures
            self.feedback_message = f"given up: {_cannot(self.decorated)}"
            return Status.FAILURE
        return super().update()


def _cannot(behaviour: py_trees.behaviour.Behaviour) -> str | None:
    """What the action under `behaviour` said cannot be done, if it did."""
    for node in behaviour.iterate():
        if isinstance(node, _SkillBehaviour) and node.cannot:
            return node.cannot
    return None


class TimeLimit(py_trees.decorators.Decorator):
    """Fails its child, cancelling it, once it has run `seconds` on the backend's clock.

    The clock is the backend's simulated time (`sim_time_s`) where it simulates, so the limit
    means the same on a loaded machine; a backend without one counts one second per tick.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, seconds: float) -> None:
        super().__init__(name=name, child=child)
        self.seconds = seconds
        self.timed_out = False
        self._backend: Any = None
        self._ticks = 0
        self._started = 0.0

    def setup(self, **kwargs: Any) -> None:
        self._backend = kwargs.get("backend")

    def _now(self) -> float:
        clock = getattr(self._backend, "sim_time_s", None)
        return float(clock) if clock is not None else float(self._ticks)

    def initialise(self) -> None:
        self.timed_out = False
        self._started = self._now()
        self.feedback_message = ""

    def update(self) -> Status:
        self._ticks += 1
        used = self._now() - self._started
        if self.decorated.status is Status.RUNNING and used > self.seconds:
            self.timed_out = True
            self.feedback_message = f"timed out after {used:.0f} s (limit {self.seconds:g} s)"
            self.decorated.stop(Status.INVALID)  # cancels the skill: the robot stops where it is
            return Status.FAILURE
        return self.decorated.status
