from cogplan.backends import create_backend
from cogplan.backends.base import Backend, SkillStatus
from cogplan.planning import plan_for_goals
from cogplan.world import parse_atom

import pytest
from cogplan.errors import UsageError


def pick_ready(kitchen):
    return kitchen.initial_state.with_changes(add=[parse_atom("(robot-at counter)")], delete=[parse_atom("(robot-at kitchen)")])


def _step(kitchen, goal, name):
    """The plan step called `name` of a plan for `goal` from the start."""
    actions = plan_for_goals(kitchen, kitchen.initial_state, [parse_atom(goal)]).actions
    return next(a for a in actions if a.name == name)


def _finish(skill, limit=50):
    for _ in range(limit):
        status = skill.step()
        if status is not SkillStatus.RUNNING:
            return status
    raise AssertionError("skill never finished")


def test_symbolic_backend_applies_effects_after_its_ticks(kitchen):
    backend = create_backend("symbolic", kitchen, ticks_per_action=3)
    assert isinstance(backend, Backend)
    pick = _step(kitchen, "(holding red_cup)", "pick")
    backend.state = pick_ready(kitchen)
    skill = backend.start(pick)
    assert [skill.step() for _ in range(3)] == [SkillStatus.RUNNING] * 3
    assert parse_atom("(holding red_cup)") not in backend.perceive_state()
    assert skill.step() is SkillStatus.SUCCEEDED
    assert parse_atom("(holding red_cup)") in backend.perceive_state()


def test_injected_failures_fail_that_many_attempts(kitchen):
    backend = create_backend("symbolic", kitchen, ticks_per_action=0, failures={"pick": 2})
    backend.state = pick_ready(kitchen)
    pick = _step(kitchen, "(holding red_cup)", "pick")
    assert [_finish(backend.start(pick)) for _ in range(3)] == [SkillStatus.FAILED, SkillStatus.FAILED, SkillStatus.SUCCEEDED]


def test_inapplicable_action_fails_and_leaves_the_state(kitchen):
    backend = create_backend("symbolic", kitchen, ticks_per_action=0)
    place = _step(kitchen, "(on red_cup table)", "place")
    assert _finish(backend.start(place)) is SkillStatus.FAILED
    assert backend.perceive_state() == kitchen.initial_state


def test_unknown_backend_is_a_usage_error(kitchen):
    with pytest.raises(UsageError, match="symbolic"):
        create_backend("gazebo", kitchen)
