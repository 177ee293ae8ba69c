"""The observed change that makes a goal unreachable, found by undoing each object's changes in turn."""

from cogplan.planning import Blocking, blocking_changes
from cogplan.world import parse_atom


def test_only_the_change_that_blocks_the_goal_is_blamed(kitchen):
    before = kitchen.initial_state
    now = before.with_changes(add=[parse_atom("(on red_cup lamp)"), parse_atom("(robot-at table)"),
                                   parse_atom("(on apple table)")],
                              delete=[parse_atom("(on red_cup counter)"), parse_atom("(robot-at kitchen)"),
                                      parse_atom("(in apple fridge)")])
    goals = [parse_atom("(on red_cup table)"), parse_atom("(on apple counter)")]
    assert blocking_changes(kitchen, before, now, goals) == [
        Blocking(parse_atom("(on red_cup table)"), (parse_atom("(on red_cup lamp)"),), (parse_atom("(on red_cup counter)"),))]


def test_a_goal_unreachable_from_the_start_is_blamed_on_no_change(kitchen):
    before = kitchen.initial_state.with_changes(add=[parse_atom("(on red_cup lamp)")],
                                                delete=[parse_atom("(on red_cup counter)")])
    now = before.with_changes(add=[parse_atom("(robot-at table)")], delete=[parse_atom("(robot-at kitchen)")])
    assert blocking_changes(kitchen, before, now, [parse_atom("(on red_cup table)")]) == []


def test_an_item_lost_from_sight_is_blamed_on_where_it_is_not_on_what_was_done_to_it(kitchen):
    """Sliced and washed, then seen nowhere (it stuck to the gripper as it was put down): its being
    nowhere blocks the goal; its being sliced or clean, also changed, does not."""
    before = kitchen.initial_state
    now = before.with_changes(add=[parse_atom("(sliced apple)"), parse_atom("(clean apple)")],
                              delete=[parse_atom("(in apple fridge)")])
    goal = parse_atom("(on apple table)")
    assert blocking_changes(kitchen, before, now, [goal]) == [Blocking(goal, (), (parse_atom("(in apple fridge)"),))]
