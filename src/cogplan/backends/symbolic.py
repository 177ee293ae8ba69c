"""A backend without physics: actions apply their PDDL effects after a few ticks, or fail on request."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

from cogplan.backends.base import SkillStatus
from cogplan.world import GroundAction, Scene, WorldState


@dataclass
class SymbolicSkill:
    backend: "SymbolicBackend"
    action: GroundAction
    ticks_left: int
    fail: bool
    feedback: str = ""
    done: SkillStatus | None = None
    cannot: str | None = None  # why it cannot be done, as a skill whose way is blocked says

    def step(self) -> SkillStatus:
        if self.done is not None:
            return self.done
        if self.ticks_left > 0:
            self.ticks_left -= 1
            self.feedback = "applying its effects"
            return SkillStatus.RUNNING
        refusal = self.backend.refusals.get(self.action.name)
        if refusal is not None:
            self.cannot = refusal
            self.feedback = f"failed: {refusal}"
            self.done = SkillStatus.FAILED
        elif self.fail:
            self.feedback = f"{self.action.name} failed (injected)"
            self.done = SkillStatus.FAILED
        elif not self.action.applicable(self.backend.state):
            unmet = ", ".join(map(str, self.backend.state.unmet(self.action.preconditions)))
            self.feedback = f"{self.action.name} cannot run: {unmet} does not hold"
            self.done = SkillStatus.FAILED
        else:
            self.backend.state = self.action.apply(self.backend.state)
            self.feedback = f"{self.action.name} done"
            self.done = SkillStatus.SUCCEEDED
        return self.done

    def cancel(self) -> None:
        self.done = SkillStatus.FAILED


@dataclass
class SymbolicBackend:
    """Applies each action's effects to the state after `ticks_per_action` ticks.

    `failures` maps an action name to how many of its attempts fail before it works,
    so that retries, recovery and replanning can be exercised; `refusals` maps an action name
    to why it cannot be done at all (every attempt fails, saying so, as a blocked skill does).
    """

    scene: Scene
    ticks_per_action: int = 2
    failures: Mapping[str, int] = field(default_factory=dict)
    refusals: Mapping[str, str] = field(default_factory=dict)
    # Ticks by action name where they differ from `ticks_per_action`: an appliance's slow work beside the robot's.
    ticks_for: Mapping[str, int] = field(default_factory=dict)
    # Simulated seconds a tick of the tree stands for; with it each action takes its domain.toml duration and
    # the backend has a clock (`sim_time_s`), for makespans. None: no clock, `ticks_per_action` ticks each.
    seconds_per_tick: float | None = None
    name: str = "symbolic"
    state: WorldState = field(init=False)
    attempts: dict[str, int] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        self.state = self.scene.initial_state
        self._failures_left = dict(self.failures)
        self._ticks = 0
        if self.seconds_per_tick is not None:
            self.ticks_for = {**self._timed_ticks(), **self.ticks_for}

    def _timed_ticks(self) -> dict[str, int]:
        """Each action's ticks from its declared duration (a drive's, the domain's unknown-drive time)."""
        domain = self.scene.domain
        ticks = {}
        for name, spec in domain.actions.items():
            seconds = spec.duration if isinstance(spec.duration, float) else domain.schedule.get("unknown_drive", 6.0)
            ticks[name] = max(1, round(seconds / self.seconds_per_tick))
        return ticks

    def begin_tick(self) -> None:
        self._ticks += 1

    @property
    def sim_time_s(self) -> float | None:
        return None if self.seconds_per_tick is None else self._ticks * self.seconds_per_tick

    def start(self, action: GroundAction) -> SymbolicSkill:
        self.attempts[action.name] = self.attempts.get(action.name, 0) + 1
        fail = self._failures_left.get(action.name, 0) > 0
        if fail:
            self._failures_left[action.name] -= 1
        return SymbolicSkill(self, action, self.ticks_for.get(action.name, self.ticks_per_action), fail)

    def recover(self, action: GroundAction) -> SymbolicSkill:
        # Nothing to undo in a world without physics: recovery is one tick of waiting.
        return SymbolicSkill(self, GroundAction("recover", action.args), 1, False)

    def perceive_state(self) -> WorldState:
        return self.state

    def close(self) -> None:
        pass
