"""The kinds of fault the physics can stage, and `--inject` read into chances, without importing the physics."""

from __future__ import annotations

FAULT_KINDS = ("grasp-slip", "grasp-miss", "object-moved", "knocked-to-floor", "door-closed", "nav-blocked",
               "perception-miss")


def parse_injections(specs: list[str]) -> dict[str, float]:
    """`["grasp-slip=0.3", "door-closed"]` → {"grasp-slip": 0.3, "door-closed": 1.0}; ValueError with a message."""
    chances: dict[str, float] = {}
    for spec in specs:
        name, _, value = spec.partition("=")
        if name not in FAULT_KINDS:
            raise ValueError(f"unknown fault {name!r}; choose from {', '.join(FAULT_KINDS)}")
        try:
            chance = float(value) if value else 1.0
        except ValueError:
            raise ValueError(f"--inject {spec!r}: the probability must be a number from 0 to 1") from None
        if not 0.0 <= chance <= 1.0:  # also refuses nan
            raise ValueError(f"--inject {spec!r}: the probability must be a number from 0 to 1")
        chances[name] = chance
    return chances
