"""Runs with several robots on the symbolic backend: the work is shared, the robots act at once, one may be named."""

from cogplan.events import EventKind
from cogplan.session import RunConfig, run_once
from cogplan.world.robots import robot_of

ROBOTS = ("robot1", "robot2")


def _run(command, **settings):
    events = []
    config = RunConfig(backend="symbolic", keep_records=False, **settings)
    return run_once(command, config, on_event=events.append), events


def test_two_errands_run_at_once_by_two_robots():
    result, events = _run("put the red cup on the table and the blue book on the sofa", robots=2)
    assert result.success, result.error
    doers = {robot_of(step.split()[1:], ROBOTS) for step in [s.strip("()") for s in result.report.executed]}
    assert doers == set(ROBOTS)
    order = [(e.kind, e.data["action"]) for e in events if e.kind in (EventKind.ACTION_START, EventKind.ACTION_END)]
    first_end = next(i for i, (kind, _) in enumerate(order) if kind is EventKind.ACTION_END)
    started_before = {robot_of(action.strip("()").split()[1:], ROBOTS) for kind, action in order[:first_end]}
    assert started_before == set(ROBOTS), "both robots had begun before either's first step ended"
    state = {str(atom) for atom in result.report.final_state.facts}
    assert {"(on red_cup table)", "(on blue_book sofa)", "(hand-empty robot1)", "(hand-empty robot2)"} <= state


def test_a_command_addressed_to_robot_2_is_done_by_robot_2_alone():
    result, _ = _run("Robot 2, bring me the apple", robots=2)
    assert result.success, result.error
    assert all(" robot2 " in step for step in result.report.executed)
    assert result.to_json()["constraints"]["said"] == ["robot 2 does it"]


def test_one_robot_keeps_the_atoms_of_today():
    result, _ = _run("pick up the red cup")
    assert result.success and "(holding red_cup)" in result.to_json()["final_state"]
    assert all("robot1" not in step for step in result.report.executed)


def test_three_forklifts_ship_six_crates_in_the_hub():
    result, _ = _run("take the red crate, the blue crate and the green crate to dock 1 and the yellow crate, "
                     "the white crate and the black crate to dock 2", scene="hub")
    assert result.success, result.error
    lifts = [step for step in result.report.executed if step.startswith("(lift ")]
    assert len(lifts) == 6 and {step.split()[1] for step in lifts} == {"robot1", "robot2", "robot3"}
    shipped = [s for s in result.to_json()["final_state"] if s.startswith("(stored ") and "dock_" in s]
    assert len(shipped) == 6
