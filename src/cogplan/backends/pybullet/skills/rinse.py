"""rinse: an item lying in a sink is washed clean under its faucet's running water.

If the item does not lie under the stream, the hand first moves it there, inside the sink. Then
the faucet's switch is pressed, the robot waits while the water washes the dirt off (appliances.py
counts it down while the item's centre is in the stream's footprint) and presses it again.
"""

from __future__ import annotations

import math

from cogplan.backends.pybullet import perception
from cogplan.backends.pybullet.context import SimContext
from cogplan.backends.pybullet.errors import SkillFailed
from cogplan.backends.pybullet.manipulation import (
    centre_of,
    furniture_named,
    item_named,
    pick_up,
    release_at,
    require_empty_hand,
)
from cogplan.backends.pybullet.motion import tick
from cogplan.backends.pybullet.program import Program
from cogplan.backends.pybullet.registry import skill
from cogplan.backends.pybullet.skills.switch import appliance_named, switch_to
from cogplan.backends.pybullet.world import interior_box_world, local_to_world

WAIT_LIMIT_S = 10.0


@skill("rinse")
def rinse(ctx: SimContext, name: str, sink_name: str, faucet_name: str) -> Program:
    state, faucet = appliance_named(ctx, faucet_name)
    item = item_named(ctx, name)
    sink = furniture_named(ctx, sink_name)
    label = name.replace("_", " ")
    require_empty_hand(ctx)
    if faucet.runs_into != sink_name or state.stream_footprint(faucet_name) is None:
        raise SkillFailed(f"the {faucet_name} does not run into the {sink_name}")
    if not perception.lies_in(ctx.world, item, sink):
        raise SkillFailed(f"the {label} is not in the {sink_name}")
    sx, sy, reach = state.stream_footprint(faucet_name)
    x, y, _ = centre_of(ctx, item.body)
    if math.hypot(x - sx, y - sy) > reach * 0.6:
        pos, orn, box = interior_box_world(ctx.client, sink)
        floor = local_to_world(pos, orn, box.lo)[2]
        yield from pick_up(ctx, item, sink, label)
        yield from release_at(ctx, item, (sx, sy, floor), label)
        if not perception.lies_in(ctx.world, item, sink):
            raise SkillFailed(f"the {label} fell out of the {sink_name}")
    yield from switch_to(ctx, faucet_name, True)
    for _ in range(int(WAIT_LIMIT_S / (ctx.sim.steps_per_tick * ctx.sim.time_step))):
        if state.is_clean(name):
            break
        yield from tick(ctx, f"rinsing the {label}")
    yield from switch_to(ctx, faucet_name, False)
    ctx.note_place(sink_name)
    if not state.is_clean(name):
        raise SkillFailed(f"the {label} is not under the water: it is still dirty")
    return True

