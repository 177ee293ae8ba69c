"""The tick every skill is made of: one slice of the shared world's physics, then control back to the tree."""

from __future__ import annotations

from typing import Generator

from cogplan.backends.pybullet.context import SimContext

Ticks = Generator[str, None, None]


def tick(ctx: SimContext, feedback: str) -> Ticks:
    """One slice of the world, then control back to the tree. Skills running side by side share the
    tree's tick: only the first of them to reach here steps the physics (`SimContext.tick_once`)."""
    ctx.tick_once()
    yield feedback


def wait(ctx: SimContext, seconds: float, feedback: str) -> Ticks:
    for _ in range(max(1, round(seconds / (ctx.sim.steps_per_tick * ctx.sim.time_step)))):
        yield from tick(ctx, feedback)


def ticks_for(ctx: SimContext, seconds: float) -> int:
    return max(1, int(seconds / (ctx.sim.steps_per_tick * ctx.sim.time_step)))
