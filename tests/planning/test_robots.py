"""Planning for several robots: the domain's robot atoms and actions take the robot, and the work is shared."""

from unified_planning.io import PDDLWriter

from cogplan.planning.allocation import goal_parts, plan_for_robots
from cogplan.planning.problem import domain_problem
from cogplan.planning.robots import robot_domain
from cogplan.world import load_scene, parse_atom
from cogplan.world.robots import robot_of, with_robots


def test_robot_atoms_and_the_actions_using_them_take_the_robot(kitchen):
    domain = robot_domain(domain_problem(kitchen.domain_path), kitchen.domain.robot)
    pick = domain.action("pick")
    assert [p.name for p in pick.parameters][0] == "robot"
    assert pick.parameters[0].type.name == "robot"
    heat = domain.action("heat")
    assert "robot" not in [p.name for p in heat.parameters], "the microwave's own work takes no robot"
    text = PDDLWriter(domain).get_domain()
    assert "(robot-at ?robot - robot ?l - location)" in text and "(holding ?robot - robot ?o - item)" in text


def _applied(scene, actions, goals):
    state = scene.initial_state
    for action in actions:
        assert action.applicable(state), action
        state = action.apply(state)
    assert state.holds_all(goals)


def test_two_errands_go_to_two_robots_and_the_plan_is_valid_step_by_step(kitchen):
    two = with_robots(kitchen, 2)
    goals = [parse_atom("(on red_cup table)"), parse_atom("(on blue_book sofa)")]
    assert len(goal_parts(goals, two)) == 2
    plan = plan_for_robots(two, two.initial_state, goals, "auto", 60)
    assert {robot_of(action.args, two.robots) for action in plan.actions} == {"robot1", "robot2"}
    _applied(two, plan.actions, goals)


def test_goals_about_one_item_are_one_part_planned_with_every_robot(kitchen):
    """Heating the tomato and putting it on the table is one part: planned jointly, both robots may take a share."""
    two = with_robots(kitchen, 2)
    goals = [parse_atom("(hot tomato)"), parse_atom("(on tomato table)")]
    assert goal_parts(goals, two) == [goals]
    plan = plan_for_robots(two, two.initial_state, goals, "auto", 60)
    assert {robot_of(action.args, two.robots) for action in plan.actions} - {None} <= set(two.robots)
    _applied(two, plan.actions, goals)


def test_three_forklifts_share_six_crates():
    hub = load_scene("hub")
    three = with_robots(hub, 3)
    goals = [parse_atom(f"(stored {colour}_crate dock_{1 if i < 3 else 2})")
             for i, colour in enumerate(("red", "blue", "green", "yellow", "white", "black"))]
    plan = plan_for_robots(three, three.initial_state, goals, "auto", 60)
    lifts = [action for action in plan.actions if action.name == "lift"]
    assert len(lifts) == 6 and {robot_of(a.args, three.robots) for a in lifts} == {"robot1", "robot2", "robot3"}
    _applied(three, plan.actions, goals)
