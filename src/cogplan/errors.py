"""The errors cogplan reports to its users, each with a `kind` the CLI maps to an exit status."""

from __future__ import annotations

from typing import Protocol, Sequence


class ReadSoFar(Protocol):
    """What the language layer had read of a command when an error stopped it (cogplan.language makes
    these): what each reader and pass gave up to the refusal, for `cogplan parse` to show."""

    @property
    def reader_note(self) -> str | None: ...  # why the language model's goals were not used, when it was asked

    def trace_json(self) -> dict: ...  # {"readers": [...], "passes": [...]}

    def describe_trace(self) -> str: ...  # the same, as text


class CogplanError(Exception):
    """Base of every error a user can cause or meet; `kind` names it in JSON output."""

    kind = "error"
    # What the language layer had read when this error stopped it, set on the way out; None from elsewhere.
    reading: ReadSoFar | None = None

    def __init__(self, message: str, candidates: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.message = message
        self.candidates = tuple(candidates)

    @property
    def reader_note(self) -> str | None:
        """Why a second reader (the language model) did not answer in the rules' place, for the CLI to show."""
        return self.reading.reader_note if self.reading is not None else None

    def to_json(self) -> dict:
        return {"kind": self.kind, "message": self.message, "candidates": list(self.candidates)}


class UsageError(CogplanError):
    """The command line or a file named on it is not usable as given."""

    kind = "usage"


class UnparseableCommand(CogplanError):
    """The command holds no robot action cogplan understands."""

    kind = "unparseable"


class UnknownObject(CogplanError):
    """A noun phrase names nothing in the scene; candidates are the closest known things."""

    kind = "unknown_object"


class AmbiguousReference(CogplanError):
    """A noun phrase fits more than one object; candidates are the objects it fits."""

    kind = "ambiguous_reference"


class InvalidGoal(CogplanError):
    """The goal cannot be expressed in the domain or is impossible by type."""

    kind = "invalid_goal"


class Unsolvable(CogplanError):
    """No plan reaches the goal from the current state."""

    kind = "unsolvable"


class PlanningTimeout(CogplanError):
    """The planner used up its time limit without a plan."""

    kind = "timeout"


class PlannerError(CogplanError):
    """The planning engine is missing, cannot take the problem, or failed."""

    kind = "planner_error"


class ExecutionFailed(CogplanError):
    """The robot could not reach the goal, even after replanning."""

    kind = "execution_failed"


class CannotBeDone(ExecutionFailed):
    """A step the plan needs said it cannot be done as things stand, and replanning chose it again."""


class BackendUnavailable(CogplanError):
    """An execution backend or renderer is not installed or cannot start here."""

    kind = "backend_unavailable"


class Interrupted(CogplanError):
    """The user stopped a command with Ctrl-C; the world is as the robot left it."""

    kind = "interrupted"


class Busy(CogplanError):
    """A session is running another command; it takes one at a time."""

    kind = "busy"


class NotFound(CogplanError):
    """What a request names is not there (a session closed, or never made)."""

    kind = "not_found"


class ModelReaderFailed(CogplanError):
    """The language model gave no usable goals (no endpoint, no reply in time); the rules answer instead."""

    kind = "llm_failed"


class ModelReplyRejected(ModelReaderFailed):
    """The language model's reply was not goals the domain and the room allow; the rules answer instead."""

    kind = "llm_rejected"


class MemoryUnusable(CogplanError):
    """The household memory's file cannot be opened, read or written (not a database, no permission, locked too long)."""

    kind = "memory_unusable"


class InternalError(CogplanError):
    """Something went wrong inside cogplan itself; a bug to report."""

    kind = "internal"


EXIT_STATUS = {
    "usage": 2,
    "unparseable": 3,
    "unknown_object": 4,
    "ambiguous_reference": 5,
    "invalid_goal": 6,
    "unsolvable": 7,
    "timeout": 8,
    "planner_error": 9,
    "execution_failed": 10,
    "backend_unavailable": 11,
    "memory_unusable": 12,
    "interrupted": 130,
}


def exit_status_for(error: CogplanError) -> int:
    """The process exit status for an error; 1 for kinds without their own."""
    return EXIT_STATUS.get(error.kind, 1)
