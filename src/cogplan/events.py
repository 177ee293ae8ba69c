"""The run's event protocol: the kinds of event, the statuses of a step, and the live feed's messages, defined once.

The executor emits `Event`s; the run trace keeps the kinds in `TRACED`, the live feed (the
server's page, the ROS 2 node's feedback topic) shows those in `SHOWN`, and a front end that is
not Python (the page's JavaScript) is sent `protocol()` rather than repeating the strings. Each
kind and status is a `str` enum, so it compares equal to its word and serialises as it.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any


class EventKind(enum.StrEnum):
    """What happened: the kinds of `Event`, and of the lines of a run trace."""

    RUN_START = "run_start"  # a command began (trace, feed)
    PLAN = "plan"  # a stage was planned (data: steps)
    ACTION_START = "action_start"  # a step's action, or a recovery, began (data: action, attempt, recover)
    ACTION_END = "action_end"  # it ended (data: action, status, feedback, recover)
    FEEDBACK = "feedback"  # what the running action is doing now
    STEP = "step"  # a step of the plan ended (tree_text: the tree with its statuses)
    RETRY = "retry"  # a step is tried again (data: action, attempt)
    RECOVERY = "recovery"  # a recovery branch, or a skill's own way round a failure
    TIMEOUT = "timeout"  # an action ran past its time limit and was stopped
    FAULT = "fault"  # the world changed under the run (an injected fault)
    STATE = "state"  # what perception saw change (data: added, removed)
    REPLAN = "replan"  # replanning from the observed state (data: replan, unmet)
    STAGE_DONE = "stage_done"  # a stage's goals hold
    TICK = "tick"  # after every tick of the tree (data: root, the tree itself); for live views only
    INTERRUPTED = "interrupted"  # Ctrl-C or a cancel stopped the run
    WAITING = "waiting"  # a front end waits for what a command needs before it runs (a remote performer)
    RUN_END = "run_end"  # the command ended (data: success, replans, retries)


class StepStatus(enum.StrEnum):
    """What became of a step, or of an action: one word each, everywhere."""

    SUCCEEDED = "succeeded"  # done
    FAILED = "failed"  # failed past its retries (and recovery)
    CANCELLED = "cancelled"  # stopped while it ran (Ctrl-C, a cancel, a time limit)
    SKIPPED = "skipped"  # not needed: its effects held already


class MessageType(enum.StrEnum):
    """The live feed's messages to a viewer (the page's WebSocket, the ROS 2 node's topics)."""

    HELLO = "hello"  # first, to a viewer that joins: the session and what its last run showed
    RUN_START = "run_start"
    EVENT = "event"  # an Event of a kind in SHOWN
    TREE = "tree"  # the tree as py_trees_js draws it, when a status (or, rate-limited, a feedback) changed
    PLAN = "plan"  # the plans so far and the step running
    FRAME = "frame"  # a camera frame (base64 JPEG)
    RUN_END = "run_end"  # the result and the account


# The kinds a run trace keeps (besides run_start, interrupted and run_end, which the session writes).
TRACED = frozenset({
    EventKind.PLAN, EventKind.ACTION_START, EventKind.ACTION_END, EventKind.RETRY, EventKind.RECOVERY,
    EventKind.TIMEOUT, EventKind.REPLAN, EventKind.FAULT, EventKind.STATE, EventKind.STAGE_DONE,
})
# The kinds a live feed shows: the traced ones, and what the running action is doing.
SHOWN = TRACED | {EventKind.FEEDBACK, EventKind.STEP}


@dataclass(frozen=True)
class Event:
    """Something a person may want to see, or a trace keep: a new plan, a finished step, a replan.

    `data` holds the figures: the backend's simulated time `t` where it has one, the action, the
    status, the atoms added and removed.
    """

    kind: EventKind
    stage: int
    message: str
    tree_text: str = ""
    data: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict:
        """The event as the live feed and the ROS 2 feedback topic send it (without the tree object)."""
        return {"kind": self.kind.value, "stage": self.stage, "message": self.message,
                "data": {key: value for key, value in self.data.items() if key != "root"}}


def protocol() -> dict:
    """The words of the protocol, for a front end in another language (the page gets them in `hello`)."""
    return {"kinds": {kind.name.lower(): kind.value for kind in EventKind},
            "statuses": {status.name.lower(): status.value for status in StepStatus},
            "messages": {message.name.lower(): message.value for message in MessageType},
            "shown": sorted(kind.value for kind in SHOWN)}
