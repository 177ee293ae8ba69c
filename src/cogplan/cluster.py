"""Running one function over many payloads as Ray tasks, on this machine or a Ray cluster, results as they finish."""

from __future__ import annotations

import contextlib
import logging
import os
from typing import Any, Callable, Iterator, Sequence

from cogplan.errors import CogplanError, InternalError, UsageError

CLUSTER_ENV = "COGPLAN_CLUSTER"
LOCAL = "local"  # a Ray started for the run on this machine, on loopback, and stopped after it
INSTALL_HINT = "pip install 'cogplan[cluster]'"
MAX_RETRIES = 3  # further runs of a task whose worker process or node died
_WAIT_S = 1.0  # how long one ray.wait blocks, so that Ctrl-C is seen at once


def cluster_address(given: str | None) -> str | None:
    """The cluster asked for: `given` (--cluster), else $COGPLAN_CLUSTER, else None (no cluster)."""
    return given or os.environ.get(CLUSTER_ENV) or None


def import_ray():
    """The ray module; a UsageError saying how to install it when it is missing."""
    try:
        import ray
    except ImportError:
        raise UsageError(f"--cluster needs Ray, which is not installed here: {INSTALL_HINT}") from None
    return ray


@contextlib.contextmanager
def ray_session(address: str = LOCAL, num_cpus: int | None = None) -> Iterator[Any]:
    """Ray for the block: the session this process already has; else one started here (`local`, with
    `num_cpus` CPUs, the cores by default) or joined at `address` (``auto``, ``ray://HOST:10001``),
    ended with the block."""
    if address == LOCAL:
        # Read by Ray when it is imported: the node then takes 127.0.0.1 as its address, and Ray's
        # servers listen on loopback only, not on every interface.
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    ray = import_ray()
    if ray.is_initialized():
        yield ray
        return
    quiet = {"logging_level": logging.ERROR, "log_to_driver": False}
    try:
        if address == LOCAL:
            ray.init(num_cpus=num_cpus or os.cpu_count(), include_dashboard=False, _node_ip_address="127.0.0.1",
                     **quiet)
        else:
            ray.init(address=address, **quiet)
    except (ConnectionError, ValueError, RuntimeError, TimeoutError) as exc:
        raise UsageError(f"cannot reach the Ray cluster at {address!r}: {exc} (give --cluster local, auto, "
                         "ray://HOST:10001, or the address `ray start --head` printed)") from None
    try:
        yield ray
    finally:
        ray.shutdown()


def run_on_cluster(
    function: Callable[[Any], Any],
    payloads: Sequence[Any],
    address: str = LOCAL,
    num_cpus: int | None = None,
    lost: Callable[[Any, str], Any] | None = None,
    max_retries: int = MAX_RETRIES,
) -> Iterator[tuple[int, Any]]:
    """``(index, function(payloads[index]))`` for each payload, one Ray task each, in the order they finish.

    `function` runs on the workers, so it must be importable there (a module-level function of
    cogplan, installed on every node); its payload carries everything else. A task whose worker
    dies is run again elsewhere, up to `max_retries` times; when it cannot be run (no retries left,
    or `function` raised something other than a CogplanError) its result is
    ``lost(payload, reason)``, or without `lost` the run ends with an InternalError. A
    CogplanError the function raises ends the run with that error. Each index is yielded once.
    Tasks still outstanding when the caller stops reading (Ctrl-C included) are cancelled.
    """
    with ray_session(address, num_cpus) as ray:
        remote = ray.remote(function).options(num_cpus=1, max_retries=max_retries)
        # A few tasks queued per CPU, not all of them: a worker never waits for work, and what is
        # outstanding at any time stays small enough to cancel.
        window = 2 * max(1, int(ray.cluster_resources().get("CPU", 1)))
        upcoming = iter(enumerate(payloads))
        pending: dict[Any, int] = {}
        seen: set[int] = set()

        def submit() -> None:
            while len(pending) < window:
                entry = next(upcoming, None)
                if entry is None:
                    return
                pending[remote.remote(entry[1])] = entry[0]

        try:
            submit()
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1, timeout=_WAIT_S)
                for ref in ready:
                    index = pending.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayError as exc:
                        cause = getattr(exc, "cause", None)
                        if isinstance(cause, CogplanError):
                            raise cause from None
                        reason = _reason(exc, max_retries)
                        if lost is None:
                            raise InternalError(f"task {index} could not be run on the cluster: {reason}") from None
                        result = lost(payloads[index], reason)
                    submit()
                    if index not in seen:
                        seen.add(index)
                        yield index, result
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)


def _reason(exc: Exception, max_retries: int) -> str:
    """One line on why a task gave no result, for its error message."""
    ray = import_ray()
    if isinstance(exc, ray.exceptions.RayTaskError):
        cause = getattr(exc, "cause", None)
        return f"internal error: {type(cause).__name__}: {cause}" if cause is not None else str(exc).splitlines()[-1]
    if isinstance(exc, (ray.exceptions.WorkerCrashedError, ray.exceptions.NodeDiedError)):
        return f"the Ray worker running it stopped, {max_retries + 1} time(s)"
    return f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}".rstrip(": ")
