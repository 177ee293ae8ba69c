"""Faults that ramp: `cogplan bench faults --sweep`, the episodes at several overall fault rates, with recovery
and without, side by side, and a plot of success against the rate."""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Mapping, Sequence

DEFAULT_RATES = (0.1, 0.2, 0.3, 0.4)


def parse_rates(text: str) -> tuple[float, ...]:
    """`"0.1,0.2,0.4"` → (0.1, 0.2, 0.4); ValueError with a message unless each is a number from 0 to 1."""
    rates = []
    for part in text.split(","):
        try:
            rate = float(part)
        except ValueError:
            rate = float("nan")
        if not 0.0 <= rate <= 1.0:  # also refuses nan
            raise ValueError(f"--sweep {text!r}: each rate must be a number from 0 to 1, separated by commas")
        rates.append(rate)
    if len(set(rates)) != len(rates):
        raise ValueError(f"--sweep {text!r}: a rate is given twice")
    return tuple(sorted(rates))


def sweep_faults(run: Callable[[Mapping[str, float], bool], dict], chances_at: Callable[[float], Mapping[str, float]],
                 rates: Sequence[float] = DEFAULT_RATES,
                 progress: Callable[[str], None] = lambda message: None) -> dict:
    """`run(chances, recovery)` (a `bench_faults` summary) at each rate, with recovery then without; the points
    and both summaries of each. `chances_at(rate)` arms the faults at that rate."""
    points = []
    for rate in rates:
        chances = dict(chances_at(rate))
        by_mode = {}
        for recovery in (True, False):
            progress(f"sweep: rate {rate:g}, {'with' if recovery else 'without'} recovery")
            by_mode[recovery] = run(chances, recovery)
        points.append({"rate": rate, "inject": chances,
                       "success_recovery": by_mode[True]["success_rate"],
                       "success_no_recovery": by_mode[False]["success_rate"],
                       "episodes": by_mode[True]["episodes"],
                       "mean_retries": by_mode[True]["mean_retries"], "mean_replans": by_mode[True]["mean_replans"],
                       "failures_recovery": by_mode[True]["failures"], "failures_no_recovery": by_mode[False]["failures"],
                       "interrupted": by_mode[True]["interrupted"] or by_mode[False]["interrupted"]})
        if points[-1]["interrupted"]:
            break
    return {"sweep": points, "rates": list(rates), "interrupted": any(p["interrupted"] for p in points)}


def describe_sweep(result: dict) -> str:
    lines = ["overall fault rate   success with recovery   without   retries   replans"]
    for point in result["sweep"]:
        lines.append(f"  {point['rate']:<18g} {point['success_recovery']:<23.2f} {point['success_no_recovery']:<9.2f} "
                     f"{point['mean_retries']:<9.2f} {point['mean_replans']:.2f}")
    return "\n".join(lines)


def plot_sweep(result: dict, path: str | Path, title: str = "") -> Path:
    """A PNG of the share of episodes that succeeded against the overall fault rate, with and without recovery."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    points = result["sweep"]
    rates = [p["rate"] for p in points]
    figure, axes = plt.subplots(figsize=(7.0, 4.5), dpi=120)
    axes.plot(rates, [p["success_recovery"] for p in points], "o-", color="#1f77b4", linewidth=2,
              label="with recovery (retries, recovery branches, replanning)")
    axes.plot(rates, [p["success_no_recovery"] for p in points], "s--", color="#d62728", linewidth=2,
              label="without (one attempt per step)")
    for point in points:
        axes.annotate(f"{point['success_recovery']:.2f}", (point["rate"], point["success_recovery"]),
                      textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
        axes.annotate(f"{point['success_no_recovery']:.2f}", (point["rate"], point["success_no_recovery"]),
                      textcoords="offset points", xytext=(0, -14), ha="center", fontsize=8)
    axes.set_xticks(rates)
    axes.set_ylim(0.0, 1.05)
    axes.set_xlabel("chance of each fault kind where it can happen")
    axes.set_ylabel("episodes that succeeded")
    episodes = points[0]["episodes"] if points else 0
    axes.set_title(title or f"Every fault kind at once, {episodes} episodes a point")
    axes.grid(True, alpha=0.3)
    axes.legend(loc="lower left", fontsize=8)
    figure.tight_layout()
    target = Path(path)
    figure.savefig(target)
    plt.close(figure)
    return target
