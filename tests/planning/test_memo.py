"""Plans remembered within plans_remembered(), and forgotten after it."""

from cogplan.planning import plan_for_goals
from cogplan.world import parse_atom


def goals(*texts):
    return [parse_atom(t) for t in texts]


def test_within_plans_remembered_the_same_problem_is_planned_once(kitchen):
    from cogplan.planning import plans_remembered

    wanted = goals("(on red_cup table)")
    with plans_remembered():
        first = plan_for_goals(kitchen, kitchen.initial_state, wanted)
        assert plan_for_goals(kitchen, kitchen.initial_state, wanted) is first
        moved = kitchen.initial_state
        for action in first.actions[:2]:
            moved = action.apply(moved)
        assert plan_for_goals(kitchen, moved, wanted) is not first  # another state is another problem
    assert plan_for_goals(kitchen, kitchen.initial_state, wanted) is not first  # forgotten after the block


def test_a_scene_freed_within_the_block_does_not_hand_its_plans_to_one_that_takes_its_id():
    import gc
    import weakref

    import pytest

    from cogplan.planning import plans_remembered
    from cogplan.planning.memo import remembered

    class Scene:
        pass

    with plans_remembered():
        first = Scene()
        assert remembered(first, "key", lambda: "first's") == "first's"
        assert remembered(first, "key", lambda: "planned again") == "first's"
        freed, held = id(first), weakref.ref(first)
        del first
        gc.collect()
        assert held() is None  # the memo does not keep a scene alive
        others = [Scene() for _ in range(100_000)]  # kept alive, so that each takes new memory
        later = next((other for other in others if id(other) == freed), None)
        if later is None:
            pytest.skip("no new object took the freed scene's id")
        assert remembered(later, "key", lambda: "later's") == "later's"
