"""Commands run end to end on the simulated robot: language, planning, tree, physics."""

from __future__ import annotations

import pytest

from cogplan.world import Atom

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]


@pytest.fixture
def run_command():
    from cogplan.pipeline import run_command

    return run_command


def test_cup_to_table_through_the_pipeline(kitchen, run_command):
    outcome = run_command(
        "Pick up the red cup and place it on the table", kitchen, "pybullet", "pyperplan", 60, 2, 2,
        backend_options={"seed": 0},
    )
    report = outcome.report
    assert report.success, report.error
    assert Atom("on", ("red_cup", "table")) in report.final_state
    assert outcome.extras["sim_time_s"] > 5.0


def test_a_cup_moved_by_hand_is_still_fetched(kitchen, run_command):
    def move_cup(backend):
        backend.set_object_position("red_cup", (3.85, 3.72, 0.952))

    outcome = run_command(
        "Pick up the red cup and place it on the table", kitchen, "pybullet", "pyperplan", 60, 2, 2,
        backend_options={"seed": 0}, prepare_backend=move_cup,
    )
    assert outcome.report.success, outcome.report.error
    assert Atom("on", ("red_cup", "table")) in outcome.report.final_state


@pytest.mark.parametrize("command, atoms", [
    ("Clean the kitchen counter", ["(clean counter)"]),
    ("Go to the living room and find the blue book", ["(found blue_book)", "(robot-at living_room)"]),
    ("grab the apple", ["(holding apple)", "(open fridge)"]),
    ("put the spoon in the sink", ["(in spoon sink)"]),
    ("bring me the red book", ["(holding red_book)", "(robot-at user)"]),
])
def test_commands_end_with_their_atoms_in_the_perceived_state(kitchen, run_command, command, atoms):
    outcome = run_command(command, kitchen, "pybullet", "pyperplan", 60, 3, 3, backend_options={"seed": 0})
    assert outcome.report.success, outcome.report.error
    perceived = outcome.report.final_state.sorted_strings()
    for atom in atoms:
        assert atom in perceived, (atom, perceived)
