"""World queries: where a thing is, what the robot holds, which room, relations and descriptions."""

from cogplan.world import WorldState
from cogplan.world.queries import describe_object, held, holders, related, robot_place, room_of


def test_holders_and_rooms_follow_the_state(kitchen):
    state = kitchen.initial_state
    assert holders("apple", kitchen, state) == ("fridge",)
    assert room_of("apple", kitchen, state) == "kitchen"
    assert room_of("sofa", kitchen, state) == "living_room"
    assert room_of("kitchen", kitchen, state) == "kitchen"
    inside = WorldState.of(["(in spoon red_cup)", "(on red_cup coffee_table)"])
    assert room_of("spoon", kitchen, inside) == "living_room"  # in a cup on the coffee table


def test_a_held_thing_is_where_the_robot_is(kitchen):
    state = WorldState.of(["(holding ball)", "(robot-at sofa)"])
    assert held(kitchen, state) == ("ball",)
    assert robot_place(kitchen, state) == "sofa"
    assert room_of("ball", kitchen, state) == "living_room"
    assert describe_object("ball", kitchen, state) == "ball in the robot's hand"


def test_related_names_the_fact(kitchen):
    state = kitchen.initial_state
    assert related("red_cup", "on", "counter", kitchen, state) == "(on red_cup counter)"
    assert related("red_cup", "in", "kitchen", kitchen, state) == "(red_cup in room kitchen)"
    assert related("red_cup", "near", "bowl", kitchen, state) == "(red_cup beside bowl on counter)"
    assert related("red_cup", "on", "table", kitchen, state) is None


def test_descriptions(kitchen):
    state = kitchen.initial_state
    assert describe_object("red_cup", kitchen, state) == "red_cup on the counter"
    assert describe_object("sink", kitchen, state) == "sink in the kitchen"
    assert describe_object("kitchen", kitchen, state) == "kitchen (a room)"
