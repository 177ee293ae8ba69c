"""`GeneratorSkill`: a skill whose work is a generator advanced one tick per `step()`."""

from __future__ import annotations

from typing import Callable, Generator

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet.errors import SkillFailed, Unreachable

Program = Generator[str, None, bool]  # a skill's whole work: says what it does, returns success


class GeneratorSkill:
    """Runs a program to its next yield on each `step()`; `feedback` is what it last said it does.

    `on_cancel` stops the robot where it is, so that a pre-empted drive does not carry on
    moving during whatever runs next. `cannot` says why, when the skill failed in a way that
    trying again as things stand would repeat (`Unreachable`).
    """

    def __init__(self, label: str, program: Program, on_cancel: Callable[[], None] | None = None):
        self.label = label
        self.feedback = "starting"
        self._program = program
        self._on_cancel = on_cancel
        self._status = SkillStatus.RUNNING
        self.cannot: str | None = None

    @property
    def status(self) -> SkillStatus:
        return self._status

    def step(self) -> SkillStatus:
        if self._status is not SkillStatus.RUNNING:
            return self._status
        try:
            self.feedback = next(self._program)
        except StopIteration as done:
            self._status = SkillStatus.SUCCEEDED if done.value else SkillStatus.FAILED
            if done.value:
                self.feedback = "done"
            elif "failed" not in self.feedback:
                self.feedback = "failed"
        except SkillFailed as exc:
            self._status = SkillStatus.FAILED
            self.feedback = f"failed: {exc}"
            if isinstance(exc, Unreachable):
                self.cannot = str(exc)
        return self._status

    def cancel(self) -> None:
        if self._status is SkillStatus.RUNNING:
            self._program.close()
            if self._on_cancel is not None:
                self._on_cancel()
            self._status = SkillStatus.FAILED
            self.feedback = "cancelled"


def failed(reason: str) -> Program:
    """A program that fails at its first step with `reason`."""
    raise SkillFailed(reason)
    yield  # pragma: no cover - makes this a generator
