"""Commands addressed to one robot: the others are kept out; a robot the scene lacks is an unknown object."""

import pytest

from cogplan.errors import UnknownObject
from cogplan.language.readers.addressee import split_addressee
from cogplan.world.robots import with_robots


@pytest.fixture(scope="module")
def two(kitchen):
    return with_robots(kitchen, 2)


@pytest.mark.parametrize("command, rest, kept_out", [
    ("Robot 2, bring me the apple", "bring me the apple", ("robot1",)),
    ("robot two: put the cup on the table", "put the cup on the table", ("robot1",)),
    ("The first robot, go to the kitchen", "go to the kitchen", ("robot2",)),
    ("bring me the ball, robot 1.", "bring me the ball", ("robot2",)),
])
def test_the_address_is_split_off_and_the_other_robots_kept_out(two, command, rest, kept_out):
    text, constraints = split_addressee(command, two)
    assert text == rest and constraints.untouched == kept_out


def test_a_command_that_addresses_no_robot_is_left_as_it_is(two):
    assert split_addressee("put the red cup on the table", two) == ("put the red cup on the table", None)


def test_a_robot_the_scene_lacks_is_an_unknown_object(two, kitchen):
    with pytest.raises(UnknownObject, match="no robot 3 here; the robots are: robot 1, robot 2"):
        split_addressee("Robot 3, pick up the ball", two)
    with pytest.raises(UnknownObject, match="one robot"):
        split_addressee("Robot 2, pick up the ball", kitchen)
