"""The interface every execution backend offers: start a skill, step it, perceive the state."""

from __future__ import annotations

import enum
from typing import Protocol, runtime_checkable

from cogplan.world import GroundAction, WorldState


class SkillStatus(enum.Enum):
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


@runtime_checkable
class Skill(Protocol):
    """One action being carried out; `step()` advances it by one tick and never blocks for long."""

    feedback: str  # what it is doing now, for the tree display

    def step(self) -> SkillStatus: ...

    def cancel(self) -> None: ...


@runtime_checkable
class Backend(Protocol):
    """A world that runs ground actions and reports what it observes."""

    name: str

    def start(self, action: GroundAction) -> Skill:
        """Begin carrying out `action`; raises nothing for actions it cannot do (the skill fails)."""
        ...

    def perceive_state(self) -> "WorldState":
        """The symbolic state as observed now, never as the plan expects it."""
        ...

    def recover(self, action: GroundAction) -> Skill:
        """A skill that brings the robot back to a safe pose after `action` failed."""
        ...

    def close(self) -> None: ...


@runtime_checkable
class BackendMaker(Protocol):
    """Makes a session's backend that is not one of `BACKENDS` by name (the ROS 2 node's remote performers)."""

    name: str  # the backend's name in results and run records

    def __call__(self, scene) -> Backend: ...
