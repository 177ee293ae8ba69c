"""A cup knocked on top of the microwave, where no action reaches: the replan finds no plan, and says why."""

from __future__ import annotations

import pybullet as p
import pytest
from checks import body_of, resting_on

from cogplan.backends.pybullet import PyBulletBackend
from cogplan.events import EventKind
from cogplan.session import RunConfig, execute_understanding, understand
from cogplan.session.result import RunResult

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]


def test_a_cup_knocked_where_no_action_reaches_is_named_in_the_account(kitchen):
    backend = PyBulletBackend(kitchen, seed=0)
    try:
        lo, hi = p.getAABB(backend.world.furniture["microwave"].body, physicsClientId=backend.client)
        on_top = ((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, hi[2] + 0.06)

        def knocked_on_top_of_the_microwave(event):
            if event.kind == EventKind.ACTION_START and event.data.get("action") == "(pick red_cup counter)" \
                    and event.data.get("attempt") == 1:
                backend.set_object_position("red_cup", on_top)

        understanding = understand("put the red cup on the table", kitchen)
        report = execute_understanding(understanding, kitchen, backend, RunConfig(timeout=20), kitchen.initial_state,
                                       on_event=knocked_on_top_of_the_microwave)
        assert not report.success and report.error.kind == "unsolvable"
        cup_lo, _ = p.getAABB(body_of(backend, "red_cup"), physicsClientId=backend.client)
        assert abs(cup_lo[2] - hi[2]) < 0.02  # read from the bodies: it lies on the microwave's top
        assert not resting_on(backend, "red_cup", "table") and not resting_on(backend, "red_cup", "counter")
        assert report.error.candidates == ("(on red_cup table)",)
        account = RunResult("put the red cup on the table", "pybullet", report, understanding).account()
        assert ("the red cup on the table cannot be reached, because the red cup is no longer on the counter, "
                "and it is now on or in nothing an action takes it from, nor in the robot's hand") in account, account
    finally:
        backend.close()
