"""The core run that every front end shares: a `RunConfig`, a `Session` whose `run(command)` understands,
plans, executes, traces and records, and the `RunResult` it returns.

The CLI, the shell, the server, the ROS 2 node, the ALFRED evaluation and the benchmarks are thin
adapters over this package. It may import every layer below it (world, language, goals, planning,
trees, backends) and the run's records and traces; nothing below imports it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from cogplan.session.config import RunConfig
    from cogplan.session.live import LiveSession
    from cogplan.session.plans import CommandPlan, plan_command
    from cogplan.session.result import RunInterrupted, RunResult
    from cogplan.session.session import Session, execute_understanding, run_once
    from cogplan.session.understanding import Understanding, understand

# Each name is imported from its module on first use: `cogplan parse` needs the reading, not the executor.
_HOMES = {
    "RunConfig": "config", "LiveSession": "live", "CommandPlan": "plans", "plan_command": "plans",
    "RunInterrupted": "result", "RunResult": "result", "Session": "session", "execute_understanding": "session",
    "run_once": "session", "Understanding": "understanding", "understand": "understanding",
}
__all__ = ["CommandPlan", "LiveSession", "RunConfig", "RunInterrupted", "RunResult", "Session", "Understanding",
           "execute_understanding", "plan_command", "run_once", "understand"]


def __getattr__(name: str) -> Any:
    if name in _HOMES:
        return getattr(importlib.import_module(f"cogplan.session.{_HOMES[name]}"), name)
    raise AttributeError(f"module 'cogplan.session' has no attribute {name!r}")
