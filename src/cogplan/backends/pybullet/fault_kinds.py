"""The kinds of fault the physics can stage, and `--inject` read into chances, without importing the physics."""

from __future__ import annotations

FAULT_KINDS = ("grasp-slip", "grasp-miss", "object-moved", "knocked-to-floor", "door-closed", "nav-blocked",
               "perception-miss")
ALL = "all"
# The chance of each kind that `--inject all` arms: the rates `cogplan bench faults` is measured at.
DEFAULT_RATES = {"grasp-slip": 0.3, "grasp-miss": 0.2, "object-moved": 0.2, "knocked-to-floor": 0.1,
                 "door-closed": 0.3, "nav-blocked": 0.2, "perception-miss": 0.3}


def default_rates_text() -> str:
    """The rates `--inject all` arms, for help texts: "grasp-slip=0.3, grasp-miss=0.2, …"."""
    return ", ".join(f"{name}={DEFAULT_RATES[name]:g}" for name in FAULT_KINDS)


def parse_injections(specs: list[str]) -> dict[str, float]:
    """`["grasp-slip=0.3", "door-closed"]` → {"grasp-slip": 0.3, "door-closed": 1.0}; ValueError with a message.

    `all` arms every kind at its default rate (DEFAULT_RATES), `all=P` every kind at P; a later
    spec overrides an earlier one (`all`, then `grasp-slip=0.5`).
    """
    chances: dict[str, float] = {}
    for spec in specs:
        name, equals, value = spec.partition("=")
        if name != ALL and name not in FAULT_KINDS:
            raise ValueError(f"unknown fault {name!r}; choose from {', '.join(FAULT_KINDS)}, or {ALL}")
        if name == ALL and not equals:
            chances.update(DEFAULT_RATES)
            continue
        try:
            chance = float(value) if value else (float("nan") if name == ALL else 1.0)
        except ValueError:
            chance = float("nan")
        if not 0.0 <= chance <= 1.0:  # also refuses nan
            raise ValueError(f"--inject {spec!r}: the probability must be a number from 0 to 1")
        chances.update(dict.fromkeys(FAULT_KINDS if name == ALL else (name,), chance))
    return chances
