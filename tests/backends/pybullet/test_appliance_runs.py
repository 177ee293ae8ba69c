"""Appliance goals planned and run on the simulated robot, judged by the perceived final state.

Each run plans the goals with the real planner, executes the stages as behaviour trees on the
PyBullet backend (seed 1) and leaves things as found, as `cogplan run` does after the language layer.
"""

from __future__ import annotations

import pytest

from cogplan.goals import tidy_goals
from cogplan.planning import plan_for_goals
from cogplan.trees import execute_stages
from cogplan.world import goal_objects, parse_atom

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]

OPENABLE = ("fridge", "drawer", "microwave")


@pytest.mark.parametrize("stages", [
    [["(hot tomato)"], ["(hot tomato)", "(on tomato table)"]],
    [["(clean red_cup)"], ["(clean red_cup)", "(on red_cup counter)"]],
    [["(cold tomato)"], ["(cold tomato)", "(in tomato bowl)"]],
    [["(sliced tomato)"]],
    [["(switched-on lamp)"]],
], ids=["heat", "wash", "chill", "slice", "lamp"])
def test_appliance_goals_hold_in_the_perceived_final_state(kitchen, make_backend, stages):
    backend = make_backend(seed=1)
    goals = [[parse_atom(text) for text in stage] for stage in stages]

    def plan(state, stage_goals):
        return plan_for_goals(kitchen, state, stage_goals, timeout=60)

    named = goal_objects(atom for stage in goals for atom in stage)

    def tidy(state, stage_goals):
        return tidy_goals(kitchen, kitchen.initial_state, state, stage_goals, named)

    report = execute_stages(goals, backend, plan, recoverable=kitchen.domain.recovers, tidy=tidy)
    assert report.success, report.error
    perceived = report.final_state
    for atom in goals[-1]:
        assert atom in perceived, (atom, perceived.sorted_strings())
    assert not [name for name in OPENABLE if parse_atom(f"(open {name})") in perceived]
    appliances = ("microwave", "faucet") + (() if "(switched-on lamp)" in stages[-1] else ("lamp",))
    assert not [name for name in appliances if parse_atom(f"(switched-on {name})") in perceived]
