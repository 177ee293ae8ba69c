"""What a run may ask of its backend (failures to stage, faults to inject, a seed, a recording), checked
against the backend chosen; the CLI and the server both build a backend's options here."""

from __future__ import annotations

from typing import Sequence

from cogplan.errors import UsageError


def backend_options(
    backend: str,
    *,
    fail: Sequence[str] = (),
    inject: Sequence[str] = (),
    seed: int = 0,
    gui: bool = False,
    record: str | None = None,
) -> dict:
    """The keyword arguments of `create_backend(backend, scene, ...)`; a request the backend cannot
    honour is a UsageError saying which backend it needs."""
    if backend == "symbolic":
        if gui or record:
            raise UsageError("--gui and --record need the pybullet backend")
        if inject:
            raise UsageError("--inject stages faults in the physics: it needs the pybullet backend (use --fail here)")
        failures: dict[str, int] = {}
        for spec in fail:
            name, _, count = spec.partition("=")
            if not name or (count and not count.isdigit()):
                raise UsageError(f"--fail takes ACTION or ACTION=N, not {spec!r}")
            failures[name] = failures.get(name, 0) + int(count or 1)
        return {"failures": failures}
    if fail:
        raise UsageError("--fail injects failures into the symbolic backend only (add --backend symbolic)")
    options: dict = {"gui": gui, "seed": seed, "record": record}
    if inject:
        from cogplan.backends.pybullet.fault_kinds import parse_injections

        try:
            options["faults"] = parse_injections(list(inject))
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    return options
