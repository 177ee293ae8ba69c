"""Scenes with several robots: each robot's atoms name it, robot2 starts where the scene says, one robot changes nothing."""

import pytest

from cogplan.errors import UsageError
from cogplan.world import load_scene, parse_atom
from cogplan.world.robots import robots_in, with_robots
from cogplan.world.slots import goal_slots


def test_one_robot_is_the_scene_as_it_is(kitchen):
    assert with_robots(kitchen, 1) is kitchen and kitchen.robots == ()
    assert parse_atom("(robot-at kitchen)") in kitchen.initial_state


def test_each_robot_atom_names_its_robot_and_the_others_start_where_robot1_does(kitchen):
    two = with_robots(kitchen, 3)
    assert two.robots == ("robot1", "robot2", "robot3")
    facts = {str(atom) for atom in two.initial_state.facts}
    assert {"(robot-at robot1 kitchen)", "(robot-at robot2 kitchen)", "(hand-empty robot3)"} <= facts
    assert "(robot-at kitchen)" not in facts and "(hand-empty)" not in facts
    assert two.object("robot2").type == "robot" and "second robot" in two.object("robot2").names
    assert two.domain.is_a("robot", "object") and two.domain.phrase("robot") == "a robot"


def test_slots_keep_one_place_per_robot_and_one_hand_each(kitchen):
    two = with_robots(kitchen, 2)
    at = lambda text: goal_slots(parse_atom(text), two)  # noqa: E731
    assert at("(robot-at robot1 table)") & at("(robot-at robot1 sofa)")
    assert not at("(robot-at robot1 table)") & at("(robot-at robot2 sofa)")
    assert at("(holding robot1 apple)") & at("(holding robot2 apple)"), "the apple is in one hand"
    assert not at("(holding robot1 apple)") & at("(holding robot2 ball)"), "two hands, two things"


def test_the_hub_places_its_forklifts_by_its_robots_tables():
    hub = load_scene("hub")
    assert robots_in(hub) == 3
    three = with_robots(hub, robots_in(hub))
    facts = {str(atom) for atom in three.initial_state.facts}
    assert {"(robot-in robot1 rack_a)", "(robot-in robot2 rack_b)", "(robot-in robot3 rack_c)"} <= facts


def test_a_domain_without_robot_predicates_cannot_have_several(kitchen):
    from dataclasses import replace

    bare = replace(kitchen, domain=replace(kitchen.domain, robot=()))
    with pytest.raises(UsageError, match="declares no robot predicates"):
        with_robots(bare, 2)
    with pytest.raises(UsageError, match="1 to 9 robots"):
        with_robots(kitchen, 12)
