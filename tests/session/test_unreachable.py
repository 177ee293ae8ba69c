"""A replan that finds no plan says which goal became unreachable and the observed fact that makes it so."""

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.events import EventKind
from cogplan.session import RunConfig, execute_understanding, understand
from cogplan.session.result import RunResult
from cogplan.world import parse_atom


def _cup_moved_when_the_pick_is_refused(backend, to: str):
    """The pick is refused (the cup is knocked out of reach as the hand closes): the cup now lies `to`."""
    def moved(event):
        if event.kind == EventKind.ACTION_END and event.data.get("action") == "(pick red_cup counter)":
            backend.state = backend.state.with_changes(add=[parse_atom(to)], delete=[parse_atom("(on red_cup counter)")])
    return moved


def test_an_item_knocked_where_no_action_reaches_is_named_in_the_account(kitchen):
    backend = SymbolicBackend(kitchen, ticks_per_action=0, refusals={"pick": "the cup was knocked as the hand closed"})
    understanding = understand("put the red cup on the table", kitchen)
    report = execute_understanding(understanding, kitchen, backend, RunConfig(backend="symbolic"),
                                   kitchen.initial_state, on_event=_cup_moved_when_the_pick_is_refused(backend, "(on red_cup lamp)"))
    assert not report.success and report.error.kind == "unsolvable"
    assert report.error.candidates == ("(on red_cup table)",)
    message = report.error.message
    assert message.startswith("no plan reaches (on red_cup table) from the current state")
    assert message.endswith("the red cup on the table cannot be reached, because the red cup is on the lamp, where no action reaches it")
    account = RunResult("put the red cup on the table", "symbolic", report, understanding).account()
    assert "the red cup is on the lamp" in account and account.startswith("Not done")


def test_a_goal_reachable_still_after_a_change_is_not_blamed_on_it(kitchen):
    """The cup knocked to the floor is picked up from there: no unsolvable error, nothing to explain."""
    backend = SymbolicBackend(kitchen, ticks_per_action=0, failures={"pick": 3})
    understanding = understand("put the red cup on the table", kitchen)
    report = execute_understanding(understanding, kitchen, backend, RunConfig(backend="symbolic"), kitchen.initial_state,
                                   on_event=_cup_moved_when_the_pick_is_refused(backend, "(on red_cup kitchen_floor)"))
    assert report.success, report.error
    assert "(pick red_cup kitchen_floor)" in report.executed


def test_an_item_lost_from_sight_is_said_to_be_nowhere(kitchen):
    """The cup, its pick refused, is seen on nothing and in nothing afterwards (it stuck to the gripper,
    say): the account says it is no longer on the counter and is in no place an action takes it from."""
    backend = SymbolicBackend(kitchen, ticks_per_action=0, refusals={"pick": "the cup stuck to the gripper"})
    understanding = understand("put the red cup on the table", kitchen)

    def lost(event):
        if event.kind == EventKind.ACTION_END and event.data.get("action") == "(pick red_cup counter)":
            backend.state = backend.state.with_changes(delete=[parse_atom("(on red_cup counter)")])

    report = execute_understanding(understanding, kitchen, backend, RunConfig(backend="symbolic"),
                                   kitchen.initial_state, on_event=lost)
    assert not report.success and report.error.kind == "unsolvable"
    assert report.error.message.endswith(
        "the red cup on the table cannot be reached, because the red cup is no longer on the counter, and it is now "
        "on or in nothing an action takes it from, nor in the robot's hand")
