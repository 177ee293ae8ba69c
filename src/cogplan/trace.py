"""Run traces: one JSON object a line, written and flushed (and fsync'ed) as each event happens.

Every line has `kind`, `wall` (seconds since the run began) and, where the backend simulates,
`t` (simulated seconds); the rest are the event's fields: `message`, `stage`, `action`, `status`,
`fault`, `added`/`removed`. Kinds (cogplan.events.EventKind): run_start, then those in
`events.TRACED`, then interrupted and run_end. A run killed midway leaves every line whole up to
its last event, so `read_trace` skips at most a torn last line.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any, Iterable

from cogplan.events import TRACED, Event, EventKind, StepStatus



class TraceWriter:
    """Appends events to a JSON Lines file; each write reaches the disk before the next event."""

    def __init__(self, path: str | Path, durable: bool = True) -> None:
        """With `durable`, each line is fsync'ed, so it survives the machine losing power; without, it is
        flushed to the system only, which a killed process cannot lose (a server's many runs)."""
        self.path = Path(path)
        self.durable = durable
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = self.path.open("w", encoding="utf-8")
        self._started = time.monotonic()

    @property
    def closed(self) -> bool:
        return self._file.closed

    def write(self, kind: str, **fields: Any) -> None:
        if self._file.closed:
            return
        line = {"kind": kind, "wall": round(time.monotonic() - self._started, 3), **fields}
        self._file.write(json.dumps(line, default=str) + "\n")
        self._file.flush()
        if not self.durable:
            return
        try:
            os.fsync(self._file.fileno())
        except OSError:  # a pipe or a special file: flushed is as far as it goes
            pass

    def event(self, event: Event) -> None:
        """Write an executor event if a trace keeps its kind."""
        if event.kind in TRACED:
            fields = {k: v for k, v in event.data.items() if k not in ("kind", "stage", "message", "wall")}
            self.write(event.kind, stage=event.stage, message=event.message, **fields)

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()


def read_trace(path: str | Path) -> list[dict]:
    """The events of a trace file; a last line cut short by a kill is left out."""
    events = []
    for line in Path(path).read_text(encoding="utf-8", errors="replace").splitlines():
        try:
            event = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(event, dict) and "kind" in event:  # anything else is not one of cogplan's events
            events.append(event)
    return events


def describe_trace(events: Iterable[dict]) -> str:
    """A timeline: simulated (or wall) time, the kind of event, what happened."""
    marks = {EventKind.FAULT: "!!", EventKind.REPLAN: "~>", EventKind.RETRY: "<>", EventKind.RECOVERY: "+ ",
             EventKind.TIMEOUT: "!!", EventKind.INTERRUPTED: "^C"}
    lines = []
    for event in events:
        t = event.get("t")
        when = f"{t:7.2f} s" if isinstance(t, (int, float)) else f"{event.get('wall', 0):7.2f} w"
        kind = event.get("kind", "?")
        text = event.get("message") or event.get("command") or ""
        if kind == EventKind.RUN_END:
            text = ("succeeded" if event.get("success") else "failed") + (f": {text}" if text else "")
        lines.append(f"{when}  {marks.get(kind, '  ')} {kind:<12} {text}")
    return "\n".join(lines)


def plot_trace(events: list[dict], path: str | Path) -> Path:
    """Steps against simulated time as bars (green done, red failed, grey cancelled), faults and
    replans marked; written as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def when(event: dict) -> float:
        return float(event.get("t", event.get("wall", 0.0)))

    rows: list[str] = []
    bars: list[tuple[str, float, float, str]] = []
    open_at: dict[str, float] = {}
    for event in events:
        if event.get("kind") == EventKind.ACTION_START:
            key = ("recovering from " + event["action"]) if event.get("recover") else event["action"]
            open_at[key] = when(event)
            if key not in rows:
                rows.append(key)
        elif event.get("kind") == EventKind.ACTION_END:
            key = ("recovering from " + event["action"]) if event.get("recover") else event["action"]
            start = open_at.pop(key, when(event))
            bars.append((key, start, max(when(event) - start, 0.15), event.get("status", "")))
    colours = {StepStatus.SUCCEEDED: "#3a9a4a", StepStatus.FAILED: "#d0402b", StepStatus.CANCELLED: "#888888"}
    end = max((when(e) for e in events), default=1.0)
    fig, ax = plt.subplots(figsize=(11, 1.4 + 0.42 * max(len(rows), 1)))
    index = {name: i for i, name in enumerate(rows)}
    for name, start, width, status in bars:
        ax.barh(index[name], width, left=start, height=0.6, color=colours.get(status, "#5577aa"), edgecolor="black",
                linewidth=0.4)
    for name, start in open_at.items():  # still running when the trace ends (a kill, Ctrl-C)
        ax.barh(index[name], end - start, left=start, height=0.6, color="#f2c14e", edgecolor="black", linewidth=0.4)
    shown: set[str] = set()
    for event in events:
        kind = event.get("kind")
        if kind == EventKind.REPLAN:
            ax.axvline(when(event), color="#7a3db8", linestyle="--", linewidth=1.2,
                       label=None if "replan" in shown else "replan")
            shown.add("replan")
        elif kind in (EventKind.FAULT, EventKind.TIMEOUT, EventKind.INTERRUPTED):
            ax.axvline(when(event), color="#d0402b", linestyle=":", linewidth=1.5,
                       label=None if kind in shown else kind.replace("_", " "))
            ax.text(when(event), -0.55, " " + (event.get("fault") or kind), color="#d0402b", fontsize=8, va="top")
            shown.add(kind)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(rows, fontsize=8)
    ax.invert_yaxis()
    ax.set_ylim(len(rows) - 0.3, -0.7)
    ax.set_xlim(0, end * 1.02 + 0.5)
    timed = any("t" in e for e in events)
    ax.set_xlabel("simulated time (s)" if timed else "wall time (s)")
    first = next((e for e in events if e.get("kind") == EventKind.RUN_START), {})
    ax.set_title(first.get("command", "run"), fontsize=10)
    from matplotlib.patches import Patch

    handles = [Patch(color=c, label=s) for s, c in colours.items() if any(b[3] == s for b in bars)]
    existing, _ = ax.get_legend_handles_labels()
    ax.legend(handles=handles + existing, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
