"""Temporal problems: durative actions of the domain's durations, solved by Tamer and LPG, their plans validated."""

from fractions import Fraction

import pytest

from cogplan.errors import PlannerError, UsageError
from cogplan.planning.temporal import (
    DRIVE_TIME,
    ROBOT_FREE,
    plan_temporally,
    temporal_engines,
    temporal_problem,
    validate_temporal_plan,
)
from cogplan.planning.scheduling import drive_duration
from cogplan.world import parse_atom

GOALS = ("(cold apple)", "(on red_cup table)")  # the fridge chills the apple while the robot moves the cup


@pytest.fixture(scope="module")
def problem(kitchen):
    return temporal_problem(kitchen, kitchen.initial_state, [parse_atom(g) for g in GOALS])


def _durative(problem, name):
    return next(action for action in problem.actions if action.name == name)


def test_each_action_lasts_its_declared_duration_and_a_drive_its_length(kitchen, problem):
    assert _durative(problem, "cool").duration.lower.constant_value() == 28
    assert _durative(problem, "pick").duration.lower.constant_value() == 5
    navigate = _durative(problem, "navigate")
    assert navigate.duration.lower.fluent().name == DRIVE_TIME
    drive = problem.fluent(DRIVE_TIME)(problem.object("kitchen"), problem.object("table"))
    expected = drive_duration(kitchen, "kitchen", "table")
    assert abs(float(problem.initial_value(drive).constant_value()) - expected) < 0.01
    assert expected > kitchen.domain.schedule["drive_overhead"], "the table stands some way off the kitchen's middle"


def test_the_robot_does_one_thing_at_a_time_and_the_fridge_works_alone(problem):
    pick = _durative(problem, "pick")
    token = problem.fluent(ROBOT_FREE)()
    starts = [c for interval, conditions in pick.conditions.items() for c in conditions
              if interval.lower == interval.upper and interval.lower.is_from_start()]
    assert token in starts
    by_timing = {"start" if t.is_from_start() else "end": {(str(e.fluent), e.value.bool_constant_value()) for e in effects}
                 for t, effects in pick.effects.items()}
    assert by_timing["start"] == {(str(token), False)}, "the robot is taken at the start"
    assert {(str(token), True), ("holding(o)", True), ("on(o, s)", False)} <= by_timing["end"], \
        "given back at the end, with the pick's own effects"
    cool = _durative(problem, "cool")
    assert all(token not in conditions for conditions in cool.conditions.values()), "the fridge needs no robot"
    held = [c for interval, conditions in cool.conditions.items()
            if interval.lower.is_from_start() and interval.upper.is_from_end() for c in conditions]
    assert any("in(o, c)" in str(c) for c in held), "the item stays in the fridge while it chills"


def test_flat_types_for_tamer_keep_each_parameters_type_as_a_condition(kitchen):
    flat = temporal_problem(kitchen, kitchen.initial_state, [parse_atom(g) for g in GOALS], flat=True)
    assert {t.name for t in flat.user_types} == {"thing"}
    apple = flat.object("apple")
    assert flat.initial_value(flat.fluent("type-item")(apple)).is_true()
    assert flat.initial_value(flat.fluent("type-location")(apple)).is_false()
    pick = _durative(flat, "pick")
    checked = {c.fluent().name for conditions in pick.conditions.values() for c in conditions if c.is_fluent_exp()}
    assert {"type-item", "type-surface"} <= checked
    assert flat.has_fluent("open-holds") and not flat.has_fluent("open"), "Tamer keeps actions and fluents in one scope"


def test_the_engines_are_installed():
    assert {"tamer", "lpg-temporal"} <= set(temporal_engines())


@pytest.mark.parametrize("engine", ["tamer", "lpg-temporal"])
def test_the_temporal_plan_validates_and_chills_while_the_robot_works(kitchen, problem, engine):
    plan = plan_temporally(kitchen, kitchen.initial_state, [parse_atom(g) for g in GOALS], engine, timeout=60)
    assert plan.validation == "VALID"
    cool = next(step for step in plan.steps if step.action == "cool")
    robot = [step for step in plan.steps if step.action != "cool"]
    assert robot and any(step.start_s < cool.end_s for step in robot), "the robot works while the fridge chills"
    for first, second in zip(robot, robot[1:]):
        assert second.start_s >= first.end_s - 1e-6, "one robot action at a time"
    assert plan.makespan_s < sum(step.duration_s for step in plan.steps)
    place = next(step for step in plan.steps if step.action == "place")
    assert place.args == ("red_cup", "table")


def test_the_validator_refuses_a_plan_whose_robot_does_two_things_at_once(kitchen, problem):
    plan = plan_temporally(kitchen, kitchen.initial_state, [parse_atom(g) for g in GOALS], "tamer", timeout=60)
    exact = [(Fraction(s.start_s).limit_denominator(1000), s.action, s.args, Fraction(s.duration_s).limit_denominator(100))
             for s in plan.steps]
    flat = temporal_problem(kitchen, kitchen.initial_state, [parse_atom(g) for g in GOALS], flat=True)
    squeezed = [(Fraction(0) if name != "cool" else start, name, args, duration) for start, name, args, duration in exact]
    with pytest.raises(PlannerError, match="does not validate"):
        validate_temporal_plan(flat, squeezed)


def test_an_unknown_engine_is_a_usage_error(kitchen):
    with pytest.raises(UsageError, match="no temporal engine 'nosuch'"):
        plan_temporally(kitchen, kitchen.initial_state, [parse_atom(GOALS[0])], "nosuch")
