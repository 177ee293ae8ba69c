"""The three ways a search is stopped at its time limit: an alarm signal, an exception raised in a thread, a forked child killed."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import tempfile
import threading
from typing import Callable, TypeVar

from cogplan.errors import PlannerError, PlanningTimeout

T = TypeVar("T")


class _OutOfTime(BaseException):
    """Raised by the alarm inside an engine running in this process; a BaseException, so the
    engine's own `except Exception` cannot swallow it."""


@contextlib.contextmanager
def deadline(seconds: float):
    """Raise PlanningTimeout in the block once `seconds` pass: by an alarm signal in the main thread,
    by an exception a timer thread raises in any other (Python code only, as pure-Python engines are)."""
    if threading.current_thread() is threading.main_thread():
        with _alarm_deadline(seconds):
            yield
    else:
        with _thread_deadline(seconds):
            yield


@contextlib.contextmanager
def _thread_deadline(seconds: float):
    """PlanningTimeout in this (not the main) thread after `seconds`: the timer thread raises _OutOfTime in
    it, and again every 50 ms, since one raised in a finaliser is swallowed there."""
    import ctypes

    target = ctypes.c_ulong(threading.get_ident())
    guard = threading.Lock()
    armed = True
    stop = threading.Event()

    def fire() -> None:
        if not stop.wait(max(seconds, 0.001)):
            while True:
                with guard:
                    if not armed:
                        return
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(target, ctypes.py_object(_OutOfTime))
                if stop.wait(0.05):
                    return

    timer = threading.Thread(target=fire, name="cogplan-deadline", daemon=True)
    timer.start()
    try:
        yield
    except _OutOfTime:
        raise PlanningTimeout(f"no plan within {seconds:g} s") from None
    finally:
        while True:
            try:
                with guard:
                    armed = False
                    ctypes.pythonapi.PyThreadState_SetAsyncExc(target, None)  # one raised but not yet delivered
                break
            except _OutOfTime:  # delivered just as the block ended: it ended in time
                continue
        stop.set()


@contextlib.contextmanager
def _alarm_deadline(seconds: float):
    """PlanningTimeout in the block once `seconds` pass, by an alarm signal (the main thread only).

    The alarm repeats every 50 ms after the limit: an exception raised while Python runs a
    finaliser or a weakref callback is swallowed there (quietly), and the next one lands in
    the search.
    """
    armed = True  # off as soon as the block is left: a late alarm must not escape past here

    def out_of_time(signum, frame) -> None:
        if armed:
            raise _OutOfTime

    def unraisable(report) -> None:
        if not isinstance(report.exc_value, _OutOfTime):
            outer_hook(report)

    previous, outer_hook = signal.signal(signal.SIGALRM, out_of_time), sys.unraisablehook
    sys.unraisablehook = unraisable
    signal.setitimer(signal.ITIMER_REAL, max(seconds, 0.001), 0.05)
    try:
        yield
    except _OutOfTime:
        armed = False
        raise PlanningTimeout(f"no plan within {seconds:g} s") from None
    finally:
        armed = False
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        sys.unraisablehook = outer_hook


def in_child(work: Callable[[], T], timeout: float, what: str) -> T:
    """`work()` run in a forked process group, so that a time limit holds even for engines that
    ignore it: PlanningTimeout once `timeout` seconds pass, the group killed either way.

    The child works in a scratch folder of its own with its stdout discarded; `what` names the
    work in the PlannerError raised when the child stops without an answer.
    """
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    scratch = tempfile.TemporaryDirectory(prefix="cogplan-plan-")
    child = context.Process(target=_child, args=(work, scratch.name, sender), daemon=True)
    child.start()
    sender.close()
    try:
        if receiver.poll(timeout + 0.25):
            try:
                return receiver.recv()
            except EOFError:
                pass
            child.join(2)
            raise PlannerError(f"{what} stopped without an answer (exit status {child.exitcode})")
        raise PlanningTimeout(f"no plan within {timeout:g} s")
    finally:
        _kill_group(child)
        receiver.close()
        scratch.cleanup()


def _child(work: Callable[[], T], scratch: str, sender) -> None:
    os.setpgid(0, 0)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)  # engines print progress; the parent's stdout may be JSON
    # Engines write scratch files (Fast Downward's output.sas) into the working directory:
    # a folder of its own keeps two runs from overwriting each other's.
    os.chdir(scratch)
    try:
        sender.send(work())
    finally:
        sender.close()


def _kill_group(child) -> None:
    if child.pid is None:
        return
    try:
        os.killpg(child.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    child.join(5)


@contextlib.contextmanager
def scratch_directory():
    """Work in a fresh temporary folder for the block, so two runs never share scratch files."""
    previous = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="cogplan-plan-") as scratch:
        os.chdir(scratch)
        try:
            yield
        finally:
            os.chdir(previous)
