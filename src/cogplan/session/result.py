"""`RunResult`: one command's run as every front end reports it; `to_json()` is what `cogplan run --json` prints."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping

from cogplan.errors import CogplanError, Interrupted

if TYPE_CHECKING:
    from cogplan.session.understanding import Understanding
    from cogplan.trees import ExecutionReport


@dataclass(frozen=True)
class RunResult:
    """What came of a command: how it was understood, what the executor reported, and where it is kept.

    `report` is always there: for a command that was not understood it has no steps, its `error` is
    why, and its final state is the one observed when a backend was running (else none).
    """

    command: str
    backend: str
    report: ExecutionReport
    understanding: Understanding | None = None  # None: the command was not understood
    wall_time_s: float = 0.0
    figures: Mapping[str, float] = field(default_factory=dict)  # sim_time_s, physics_wall_time_s of this command
    session: str | None = None  # the session's id
    trace: str | None = None  # the trace file's path, where one was written
    record: str | None = None  # the run record's path, where one was written
    recording: str | None = None  # the GIF or frames folder, once the backend closed

    @property
    def success(self) -> bool:
        return bool(self.report.success)

    @property
    def error(self) -> CogplanError | None:
        return self.report.error

    @property
    def understood(self) -> bool:
        return self.understanding is not None

    @property
    def interrupted(self) -> bool:
        return isinstance(self.report.error, Interrupted)

    def to_json(self) -> dict:
        from cogplan.session.presentation import run_payload

        return run_payload(self)

    def account(self) -> str:
        """The plain-words account of the run (for a command not understood: why)."""
        from cogplan.session.presentation import describe_run

        return describe_run(self)


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped a run: still a KeyboardInterrupt, so a batch stops as Ctrl-C stops it, carrying the
    run's result up to the stop (its error an Interrupted; its steps ending with the one stopped)."""

    def __init__(self, result: RunResult) -> None:
        super().__init__(result.error.message if result.error is not None else "interrupted")
        self.result = result
