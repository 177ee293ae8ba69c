"""Commands run end to end on the simulated robot: language, planning, tree, physics.

Each is judged on the state perceived at the end, with seed 1, and must leave no door or
drawer open that it opened on the way.
"""

from __future__ import annotations

import pytest

from cogplan.world import Atom

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]


@pytest.fixture
def run_command():
    """Run a command on a new PyBullet world of the kitchen (seed 1), after `prepare(backend)` if given."""
    from cogplan.backends.pybullet import PyBulletBackend
    from cogplan.session import RunConfig, Session

    def run_command(command, kitchen, prepare=None):
        backend = PyBulletBackend(kitchen, seed=1)
        if prepare is not None:
            prepare(backend)
        config = RunConfig(backend="pybullet", planner="pyperplan", timeout=60, retries=2, max_replans=2, seed=1)
        with Session(config, kitchen, backend=backend) as session:
            return session.run(command)

    return run_command


def run(run_command, kitchen, command, prepare=None):
    outcome = run_command(command, kitchen, prepare)
    report = outcome.report
    assert report.success, report.error
    state = report.final_state
    left_open = [a.args[0] for a in state if a.predicate == "openable" and Atom("open", a.args) in state]
    assert not left_open, left_open
    return outcome, state.sorted_strings()


@pytest.mark.parametrize("command, atoms", [
    ("put the apple in the bowl and put the bowl on the table", ["(in apple bowl)", "(on bowl table)"]),
    ("bring me the apple and the ball", ["(delivered apple)", "(delivered ball)", "(hand-empty)"]),
    ("go to the sofa", ["(robot-at sofa)"]),
])
def test_commands_end_with_their_atoms_in_the_perceived_state(kitchen, run_command, command, atoms):
    _, perceived = run(run_command, kitchen, command)
    for atom in atoms:
        assert atom in perceived, (atom, perceived)


def test_a_cup_put_on_the_floor_by_hand_is_picked_up(kitchen, run_command):
    def drop_cup(backend):
        backend.set_object_position("red_cup", (1.2, 2.6, 0.051))

    outcome, perceived = run(run_command, kitchen, "pick up the red cup", prepare=drop_cup)
    assert "(holding red_cup)" in perceived
    assert "(pick red_cup kitchen_floor)" in outcome.report.executed
    assert outcome.figures["sim_time_s"] > 5.0


def test_a_cup_moved_by_hand_is_still_fetched(kitchen, run_command):
    def move_cup(backend):
        backend.set_object_position("red_cup", (3.85, 3.72, 0.952))  # further along the counter

    _, perceived = run(run_command, kitchen, "Pick up the red cup and place it on the table", prepare=move_cup)
    assert "(on red_cup table)" in perceived
