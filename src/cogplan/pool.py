"""Worker processes that call one top-level function on each spec of a list, one spec at a time each.

A spec and its result are plain data (dicts of JSON values), so the same function can run in
this process, in these workers or on a cluster. A worker that dies (killed, out of memory, a
crash in native code) is replaced and its spec tried once more; a spec whose second worker
dies too gets `lost(spec, message)` as its result. Ctrl-C reaches the parent only: workers
ignore SIGINT, and are ended when the caller stops reading the results.

Each worker leads a process group of its own, so that ending it ends the processes it started (a
planner runs in a child process of its own) rather than leaving them to run out their time limits:
the pool ends a worker's whole group, and a worker whose parent is gone, even killed outright, ends
its own group.
"""

from __future__ import annotations

import multiprocessing
import os
import queue
import signal
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable, Iterator, Sequence

from cogplan.errors import InternalError

Spec = dict
Result = dict


def run_specs(
    function: Callable[[Spec], Result],
    specs: Sequence[Spec],
    workers: int,
    lost: Callable[[Spec, str], Result],
) -> Iterator[tuple[int, Result]]:
    """(index of the spec, its result) for each spec, as they come; in this process when `workers` is 1."""
    if workers <= 1 or len(specs) <= 1:
        for index, spec in enumerate(specs):
            yield index, function(spec)
        return
    pool = _Pool(function, specs, lost)
    try:
        yield from pool.results(workers)
    finally:
        pool.dismiss()


ORPHAN_CHECK_S = 1.0  # how often a worker looks whether its parent is still there


def _serve(function: Callable[[Spec], Result], todo, done, parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides when to stop
    os.setpgid(0, 0)
    threading.Thread(target=_end_when_orphaned, args=(parent,), name="orphan-check", daemon=True).start()
    for index, spec in iter(todo.get, None):
        if os.getppid() != parent:  # the parent was killed: nobody reads the results
            return
        done.put((os.getpid(), index, function(spec)))


def _end_when_orphaned(parent: int) -> None:
    """End this worker's process group, itself and its planners, once its parent is gone."""
    while os.getppid() == parent:
        time.sleep(ORPHAN_CHECK_S)
    os.killpg(0, signal.SIGKILL)


def _end_group(pid: int, how: signal.Signals) -> None:
    """Send `how` to the process group worker `pid` leads: the worker and what it started."""
    try:
        os.killpg(pid, how)
    except (ProcessLookupError, PermissionError):  # the group is gone already
        pass


@dataclass
class _Worker:
    process: Any
    todo: Any  # this worker's own queue: one spec at a time
    index: int | None = None  # the spec it is running


class _Pool:
    def __init__(self, function: Callable[[Spec], Result], specs: Sequence[Spec], lost: Callable[[Spec, str], Result]):
        self.context = multiprocessing.get_context("fork")
        self.done = self.context.Queue()
        self.function, self.specs, self.lost = function, specs, lost
        self.waiting = list(reversed(range(len(specs))))  # the next spec is popped from the end
        self.outstanding = len(specs)
        self.tries: dict[int, int] = {}
        self.workers: dict[int, _Worker] = {}

    def results(self, size: int) -> Iterator[tuple[int, Result]]:
        for _ in range(min(size, len(self.waiting))):
            self._give_next(self._hire())
        while self.outstanding:
            try:
                pid, index, result = self.done.get(timeout=1.0)
            except queue.Empty:
                yield from self._replace_the_dead()
                continue
            worker = self.workers.get(pid)
            if worker is None or worker.index != index:
                continue  # a dead worker's last words, after its spec was given to another
            self.outstanding -= 1
            self._give_next(worker)
            yield index, result

    def _hire(self) -> _Worker:
        todo = self.context.Queue()
        # Not a daemon: the planner may run in a child process of its own.
        process = self.context.Process(target=_serve, args=(self.function, todo, self.done, os.getpid()))
        process.start()
        try:  # the worker makes its group too; whichever comes first, the group is there before it is ended
            os.setpgid(process.pid, process.pid)
        except (PermissionError, ProcessLookupError):  # it did already, or it has already gone
            pass
        self.workers[process.pid] = worker = _Worker(process, todo)
        return worker

    def _give_next(self, worker: _Worker) -> None:
        worker.index = self.waiting.pop() if self.waiting else None
        if worker.index is not None:
            self.tries[worker.index] = self.tries.get(worker.index, 0) + 1
        worker.todo.put(None if worker.index is None else (worker.index, self.specs[worker.index]))

    def _replace_the_dead(self) -> Iterator[tuple[int, Result]]:
        for pid, worker in list(self.workers.items()):
            if worker.process.is_alive():
                continue
            del self.workers[pid]
            _end_group(pid, signal.SIGKILL)  # what it left running
            index = worker.index
            if index is None:
                continue
            if self.tries[index] < 2:
                self.waiting.append(index)  # tried again next, by the worker that replaces this one
            else:
                self.outstanding -= 1
                yield index, self.lost(self.specs[index], f"the worker stopped twice (last exit status "
                                       f"{worker.process.exitcode}) while running this")
            if self.waiting:
                self._give_next(self._hire())
        if not self.workers and self.outstanding:
            raise InternalError("every worker stopped before the work was done")

    def dismiss(self) -> None:
        running = [pid for pid, worker in self.workers.items() if worker.process.is_alive()]
        for pid in running:
            _end_group(pid, signal.SIGTERM)
        for pid in running:
            self.workers[pid].process.join(timeout=5)
            _end_group(pid, signal.SIGKILL)  # a planner slow to end
