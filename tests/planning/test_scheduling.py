"""Schedules: the robot does one step at a time, appliances work beside it, every order edge is kept."""

import itertools

import pytest

from cogplan.planning import plan_for_goals
from cogplan.planning.ordering import plan_order
from cogplan.planning.scheduling import (
    overlapped_order,
    place_positions,
    schedule_plan,
    sequential_schedule,
    step_durations,
)
from cogplan.world import parse_atom


def _stage_plans(kitchen, *stage_goals):
    """Each stage planned from the state the one before leaves, as `cogplan plan` does."""
    state, plans = kitchen.initial_state, []
    for goals in stage_goals:
        actions = plan_for_goals(kitchen, state, [parse_atom(g) for g in goals]).actions
        for action in actions:
            state = action.apply(state)
        plans.append(actions)
    return plans, state


@pytest.fixture(scope="module")
def heat_and_cup(kitchen):
    return _stage_plans(kitchen, ["(hot tomato)"], ["(in red_cup sink)"])


def test_the_robot_does_one_step_at_a_time_and_every_edge_is_kept(kitchen, heat_and_cup):
    plans, _ = heat_and_cup
    actions = [a for stage in plans for a in stage]
    robot = [kitchen.domain.needs_robot(a) for a in actions]
    order = overlapped_order(plans, robot)
    schedule = schedule_plan(step_durations(actions, kitchen), order, robot)
    for i, j in order:
        assert schedule.ends[i] <= schedule.starts[j] + 1e-9, (actions[i], actions[j])
    robot_slots = sorted((schedule.starts[i], schedule.ends[i]) for i in range(len(actions)) if robot[i])
    assert all(a_end <= b_start + 1e-9 for (_, a_end), (b_start, _) in zip(robot_slots, robot_slots[1:]))
    heat = next(i for i, a in enumerate(actions) if a.name == "heat")
    assert not robot[heat], "the microwave heats alone"
    overlapping = [i for i in range(len(actions)) if robot[i] and schedule.starts[i] < schedule.ends[heat]
                   and schedule.ends[i] > schedule.starts[heat]]
    assert [str(actions[i]) for i in overlapping], "the robot works on while the microwave heats"
    sequential = sequential_schedule(step_durations(actions, kitchen))
    assert schedule.makespan_s < sequential.makespan_s
    assert sequential.makespan_s == pytest.approx(sum(step_durations(actions, kitchen)))


def test_every_order_the_overlapped_order_allows_reaches_the_goals(kitchen, heat_and_cup):
    """The deordering is valid: steps run in any order its edges allow, from the start, each applicable,
    reach the same goals (tried on every such order the edges allow, up to a few hundred)."""
    plans, _ = heat_and_cup
    actions = [a for stage in plans for a in stage]
    order = overlapped_order(plans, [kitchen.domain.needs_robot(a) for a in actions])
    before = {j: {i for i, k in order if k == j} for j in range(len(actions))}
    goals = [parse_atom("(hot tomato)"), parse_atom("(in red_cup sink)")]
    tried = 0
    for permutation in _linear_extensions(len(actions), before, limit=300):
        state = kitchen.initial_state
        for step in permutation:
            assert actions[step].applicable(state), f"{actions[step]} in the order {permutation}"
            state = actions[step].apply(state)
        assert state.holds_all(goals)
        tried += 1
    assert tried > 1, "the order lets some steps change places"


def _linear_extensions(count, before, limit):
    found = []

    def extend(prefix, placed):
        if len(found) >= limit:
            return
        if len(prefix) == count:
            found.append(tuple(prefix))
            return
        for step in range(count):
            if step not in placed and before[step] <= placed:
                extend(prefix + [step], placed | {step})

    extend([], frozenset())
    return found


def test_plan_order_alone_keeps_every_pair_of_steps_that_interfere(kitchen, heat_and_cup):
    plans, _ = heat_and_cup
    actions = plans[0]
    order = set(plan_order(actions))
    closure = set(order)
    for _ in actions:
        closure |= {(i, k) for i, j in closure for j2, k in closure if j == j2}
    for i, j in itertools.combinations(range(len(actions)), 2):
        writes_i = set(actions[i].add_effects) | set(actions[i].delete_effects)
        reads_j = {atom.positive for atom in actions[j].preconditions}
        if writes_i & reads_j:
            assert (i, j) in closure, (actions[i], actions[j])


def test_a_drive_lasts_by_its_length_on_the_laid_out_floor(kitchen):
    where = place_positions(kitchen)
    near = plan_for_goals(kitchen, kitchen.initial_state, [parse_atom("(robot-at sink)")]).actions
    far = plan_for_goals(kitchen, kitchen.initial_state, [parse_atom("(robot-at bookshelf)")]).actions
    assert where["bookshelf"] != where["sink"]
    (near_s,), (far_s,) = step_durations(near, kitchen), step_durations(far, kitchen)
    assert far_s > near_s > kitchen.domain.schedule["drive_overhead"]


def test_a_scene_freed_takes_its_laid_out_positions_with_it():
    """Positions are kept while their scene lives: a freed scene's are dropped, and a new scene, which may
    take the freed one's id, is laid out afresh rather than handed the old positions."""
    import gc
    import weakref

    from cogplan.world import load_scene

    scene = load_scene("kitchen")
    first = place_positions(scene)
    assert place_positions(scene) is first  # kept while the scene lives
    freed = weakref.ref(scene)
    del scene
    gc.collect()
    assert freed() is None  # nothing in the cache holds the scene
    again = load_scene("kitchen")
    positions = place_positions(again)
    assert positions is not first and positions == first
