"""A session on the symbolic backend: the household's commands reach their goals and leave things as found."""

import pytest

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.session import RunConfig, Session, plan_command
from cogplan.world import parse_atom

# Command -> atoms that must hold in the final state.
HOUSEHOLD = [
    ("heat the tomato in the microwave and put it on the table", ["(hot tomato)", "(on tomato table)"]),
    ("wash the red cup and put it on the counter", ["(clean red_cup)", "(on red_cup counter)"]),
    ("chill the tomato and put it in the bowl", ["(cold tomato)", "(in tomato bowl)"]),
    ("slice the tomato", ["(sliced tomato)", "(in knife drawer)"]),
    ("turn on the lamp", ["(switched-on lamp)"]),
    ("put the apple in the bowl and put the bowl on the table", ["(in apple bowl)", "(on bowl table)"]),
    ("bring me the apple and the ball", ["(delivered apple)", "(delivered ball)"]),
    ("go to the sofa", ["(robot-at sofa)"]),
    ("Wipe the table then bring me the ball", ["(clean table)", "(delivered ball)", "(in sponge sink)"]),
]


def _run(kitchen, command, prepare=None):
    backend = SymbolicBackend(kitchen, ticks_per_action=0)
    if prepare is not None:
        prepare(backend)
    config = RunConfig(backend="symbolic", planner="pyperplan", timeout=60, retries=3, max_replans=2)
    with Session(config, kitchen, backend=backend) as session:
        return session.run(command)


@pytest.mark.parametrize("command, atoms", HOUSEHOLD)
def test_household_commands_reach_their_goals_with_nothing_left_open(kitchen, command, atoms):
    outcome = _run(kitchen, command)
    report = outcome.report
    assert report.success, report.error
    final = report.final_state
    assert final.holds_all([parse_atom(a) for a in atoms]), (atoms, final.sorted_strings())
    assert not final.matching("open", "fridge") and not final.matching("open", "drawer")
    assert not final.matching("open", "microwave") and not final.matching("switched-on", "microwave")
    assert not final.matching("switched-on", "faucet")


def test_a_cup_means_any_cup_and_the_nearest_is_taken(kitchen):
    outcome = _run(kitchen, "put a cup in the sink")
    assert outcome.report.success
    final = outcome.report.final_state
    in_sink = {a.args[0] for a in final.matching("in") if a.args[1] == "sink"} & {"red_cup", "blue_cup"}
    assert len(in_sink) == 1
    goals = outcome.understanding.goals.as_strings()
    assert goals == [["(or (in red_cup sink) (in blue_cup sink))"]]


def test_an_item_on_the_floor_can_be_picked_up_again(kitchen):
    def knock_over(backend):
        backend.state = backend.state.with_changes(
            delete=[parse_atom("(on red_cup counter)")], add=[parse_atom("(on red_cup kitchen_floor)")])

    outcome = _run(kitchen, "pick up the red cup", prepare=knock_over)
    assert outcome.report.success
    assert "(pick red_cup kitchen_floor)" in outcome.report.executed


def test_the_plan_shows_the_tidy_stage_it_will_run(kitchen):
    plan = plan_command("put the apple on the table", kitchen, "pyperplan", 60)
    assert [str(a) for a in plan.tidy] == ["(not (open fridge))"]
    assert str(plan.actions[-1]) == "(close fridge)"
    kept_open = plan_command("open the fridge and put the apple on the table", kitchen, "pyperplan", 60)
    assert kept_open.tidy == () and parse_atom("(open fridge)") in kept_open.final_state


def test_a_place_an_earlier_stage_put_things_in_is_shut_at_the_end(kitchen):
    plan = plan_command("put the apple in the fridge, then put it on the table", kitchen, "pyperplan", 60)
    assert parse_atom("(on apple table)") in plan.final_state
    assert parse_atom("(open fridge)") not in plan.final_state and str(plan.actions[-1]) == "(close fridge)"
