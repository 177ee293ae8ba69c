"""The typed `RunCommand` action (`/cogplan/run_command`), served where the `cogplan_interfaces` package is built.

A goal `{command, id}` is taken as a command from the topic is: the same queue, the same result
and feedback on the topics. Its client also gets each feedback message as `event_json` and the
result as `result_json`. The goal ends SUCCEEDED when the command succeeded, CANCELED when its
client cancelled it, ABORTED otherwise (not understood, failed, refused). See `build.py` for how
the package is built into this environment.
"""

from __future__ import annotations

import importlib
from typing import Any

from cogplan.ros2.contract import RUN_COMMAND, Refused, encode, read_command
from cogplan.ros2.runner import CommandRunner

PACKAGE = "cogplan_interfaces"


def run_command_type() -> Any | None:
    """The RunCommand action type, or None when cogplan_interfaces is not built here."""
    try:
        return importlib.import_module(f"{PACKAGE}.action").RunCommand
    except (ImportError, AttributeError):
        return None


def serve_run_command(node: Any, runner: CommandRunner, group: Any) -> Any | None:
    """Serve the action on `node`; None (and nothing served) when the package is not built."""
    run_command = run_command_type()
    if run_command is None:
        return None
    from rclpy.action import ActionServer, CancelResponse, GoalResponse

    def execute(goal: Any) -> Any:
        read = read_command(goal.request.command, id=goal.request.id or None)
        if isinstance(read, Refused):
            goal.abort()
            return run_command.Result(result_json=encode(runner.refuse(read)))
        job = runner.submit(read, watcher=lambda fb: goal.publish_feedback(run_command.Feedback(event_json=encode(fb))))
        asked_to_cancel = False
        while not job.done.wait(0.05):
            if goal.is_cancel_requested and not asked_to_cancel:
                asked_to_cancel = True
                runner.cancel_job(job)
        if job.success:
            goal.succeed()
        elif goal.is_cancel_requested:
            goal.canceled()
        else:
            goal.abort()
        return run_command.Result(result_json=encode(job.result or {}))

    return ActionServer(node, run_command, RUN_COMMAND, execute_callback=execute,
                        goal_callback=lambda request: GoalResponse.ACCEPT,
                        cancel_callback=lambda goal: CancelResponse.ACCEPT, callback_group=group)
