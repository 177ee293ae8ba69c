"""Clearing a place: each thing on it moved, one after another, to its habit's place or the nearest free surface."""

import pytest

from cogplan.errors import InvalidGoal
from cogplan.language.readers.clearing import read_clearing
from cogplan.language.readers.habits import read_statements
from cogplan.session import RunConfig, run_once, understand
from cogplan.world import load_scene
from paths import PROJECT_ROOT


def goals(text, scene):
    return understand(text, scene).goals.as_strings()


def test_everything_off_a_place_goes_to_the_nearest_surface(kitchen):
    # nothing in the house stands free: the sofa is nearer the coffee table than the bookshelf
    assert goals("take everything off the coffee table", kitchen) == [["(on red_book sofa)", "(on pen sofa)"]]
    assert goals("remove all the things from the counter", kitchen) == [
        ["(on red_cup table)", "(on bowl table)", "(on tomato table)"]]
    assert goals("clear the coffee table", kitchen) == goals("take everything off the coffee table", kitchen)


def test_a_habit_says_where_a_thing_goes_first(kitchen):
    habits = read_statements("books go on the bookshelf", kitchen, kitchen.initial_state).stated
    cleared = read_clearing("take everything off the coffee table", kitchen, kitchen.initial_state, habits)
    assert [(i.obj, i.target) for i in cleared.intents] == [("red_book", "bookshelf"), ("pen", "sofa")]
    assert cleared.notes == ("the red book to the bookshelf, where books are kept", "the pen to the sofa, the nearest surface")
    assert cleared.rest == ""


def test_free_surfaces_equally_near_are_any_of_them():
    home = load_scene(PROJECT_ROOT / "tests" / "data" / "scenes" / "home-40-seed3.toml")
    assert goals("take everything off the cart", home) == [[
        "(or (on orange_carrot bedroom_workbench) (on orange_carrot bedroom_stool))",
        "(or (on brown_glove bedroom_workbench) (on brown_glove bedroom_stool))"]]


def test_what_follows_a_clearing_is_read_with_it_the_place(kitchen):
    assert goals("take everything off the coffee table and wipe it", kitchen) == [
        ["(on red_book sofa)", "(on pen sofa)"], ["(clean coffee_table)"]]


def test_one_thing_taken_off_or_things_grabbed_are_no_clearing(kitchen):
    assert read_clearing("take the cup off the table", kitchen, kitchen.initial_state) is None
    assert goals("take the cup off the table", kitchen) == [["(holding blue_cup)"]]
    with pytest.raises(InvalidGoal, match="one gripper"):
        understand("grab everything from the counter", kitchen)


def test_what_the_command_keeps_in_place_stays(kitchen):
    assert goals("take everything off the counter, but leave the bowl where it is", kitchen) == [
        ["(on red_cup table)", "(on tomato table)"]]


def test_the_account_says_where_each_thing_went(kitchen):
    result = run_once("books go on the bookshelf. take everything off the coffee table",
                      RunConfig(backend="symbolic", keep_records=False), kitchen)
    assert result.report.success
    assert {"(on red_book bookshelf)", "(on pen sofa)"} <= {str(a) for a in result.report.final_state}
    assert ("Where each thing goes: the red book to the bookshelf, where books are kept; the pen to the sofa, "
            "the nearest surface.") in result.account()


def test_things_taken_from_a_place_to_be_put_somewhere_are_no_clearing(kitchen):
    assert read_clearing("get two books from the coffee table and put them on the sofa", kitchen,
                         kitchen.initial_state) is None
    assert goals("get everything from the counter and put it in the sink", kitchen) == [
        ["(in red_cup sink)", "(in bowl sink)", "(in tomato sink)"]]
