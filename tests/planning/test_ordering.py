"""Partial orders of plans: every order that keeps the edges is a plan reaching the same state, the edges are
those unified-planning's deordering keeps, none is implied by others, and stages stay in turn."""

import itertools

import pytest
from unified_planning.plans import ActionInstance, PlanKind, SequentialPlan

from cogplan.planning import build_problem, plan_for_goals
from cogplan.planning.ordering import may_run_together, plan_order, staged_order
from cogplan.world import GroundAction, WorldState, parse_atom


def act(name, pre=(), add=(), delete=()):
    return GroundAction(name, (), tuple(map(parse_atom, pre)), tuple(map(parse_atom, add)),
                        tuple(map(parse_atom, delete)))


# Two arms in one room: each fetches its own item; the kettle boils on its own; one shared tray.
TWO_ARMS = (
    act("left-pick-cup", pre=["(free left)", "(on cup counter)"], add=["(holding left cup)"],
        delete=["(free left)", "(on cup counter)"]),
    act("right-pick-plate", pre=["(free right)", "(on plate shelf)"], add=["(holding right plate)"],
        delete=["(free right)", "(on plate shelf)"]),
    act("boil-kettle", pre=["(not (boiled kettle))"], add=["(boiled kettle)"]),
    act("left-place-cup", pre=["(holding left cup)", "(empty tray)"], add=["(on cup tray)", "(free left)"],
        delete=["(holding left cup)", "(empty tray)"]),
    act("right-place-plate", pre=["(holding right plate)"], add=["(on plate table)", "(free right)"],
        delete=["(holding right plate)"]),
)
TWO_ARMS_START = WorldState.of(["(free left)", "(free right)", "(on cup counter)", "(on plate shelf)", "(empty tray)"])


def run(actions, start):
    """The state `actions` reach from `start`, or None when one of them is not applicable."""
    state = start
    for action in actions:
        if not action.applicable(state):
            return None
        state = action.apply(state)
    return state


def linear_extensions(count, order):
    """Every order of the steps that keeps `order`'s edges, each once, built step by step."""
    before = {step: {i for i, j in order if j == step} for step in range(count)}

    def extend(done, placed):
        if len(done) == count:
            yield tuple(done)
        for step in range(count):
            if step not in placed and before[step] <= placed:
                yield from extend([*done, step], placed | {step})

    yield from extend([], frozenset())


def closure(count, edges):
    reach = {i: {j for a, j in edges if a == i} for i in range(count)}
    for k, i in itertools.product(range(count), repeat=2):
        if k in reach[i]:
            reach[i] |= reach[k]
    return {(i, j) for i in reach for j in reach[i]}


def test_independent_steps_are_unordered_and_dependent_ones_keep_their_order():
    order = set(plan_order(TWO_ARMS))
    assert order == {(0, 3), (1, 4)}  # each arm's pick before its place; the kettle waits for nothing
    assert may_run_together(len(TWO_ARMS), order) == [[0, 1, 2], [3, 4]]


def test_every_order_keeping_the_edges_is_a_plan_to_the_same_state():
    order = plan_order(TWO_ARMS)
    goal = run(TWO_ARMS, TWO_ARMS_START)
    sequences = list(linear_extensions(len(TWO_ARMS), order))
    assert len(sequences) == 30  # 5! / (2 * 2): two chains of two and a free step
    assert all(run([TWO_ARMS[i] for i in sequence], TWO_ARMS_START) == goal for sequence in sequences)


def test_a_step_deleting_what_an_earlier_one_needs_stays_after_it():
    """A threat: the tray is read empty by the first placing, then filled by the second."""
    first = act("look-at-tray", pre=["(empty tray)"], add=["(seen tray)"])
    second = act("fill-tray", pre=["(holding left cup)"], add=["(full tray)"], delete=["(empty tray)"])
    assert plan_order((first, second)) == ((0, 1),)
    assert plan_order((act("a", add=["(p)"]), act("b", pre=["(not (p))"]))) == ((0, 1),)  # a negative precondition


def test_no_edge_is_implied_by_the_others():
    chain = (act("a", add=["(p)"]), act("b", pre=["(p)"], add=["(q)"]), act("c", pre=["(p)", "(q)"]))
    assert plan_order(chain) == ((0, 1), (1, 2))  # a before c follows from a before b before c


def test_each_stage_comes_after_the_one_before_it_even_when_its_steps_are_free():
    stages = [TWO_ARMS[:2], TWO_ARMS[2:3], TWO_ARMS[3:]]
    order = set(staged_order(stages))
    assert {(0, 2), (1, 2), (2, 3), (2, 4)} <= order
    assert may_run_together(5, order) == [[0, 1], [2], [3, 4]]


COMMANDS = [
    ["(on red_cup table)"],
    ["(in apple bowl)", "(on bowl table)"],
    ["(on red_cup table)", "(switched-on lamp)"],
    ["(hot tomato)", "(on tomato table)"],
    ["(clean red_cup)", "(on red_cup counter)"],
]


@pytest.mark.parametrize("goals", COMMANDS, ids=lambda goals: " ".join(goals))
def test_a_household_plans_order_is_the_one_unified_planning_deorders_it_to(kitchen, goals):
    atoms = [parse_atom(goal) for goal in goals]
    try:
        plan = plan_for_goals(kitchen, kitchen.initial_state, atoms, planner="pyperplan")
    except Exception as exc:  # noqa: BLE001  (a goal this kitchen cannot reach is a bad test, not a pass)
        pytest.fail(f"cannot plan {goals}: {exc}")
    actions = plan.actions
    problem = build_problem(kitchen, kitchen.initial_state, atoms)
    instances = [ActionInstance(problem.action(a.name), [problem.object(arg) for arg in a.args]) for a in actions]
    deordered = SequentialPlan(instances).convert_to(PlanKind.PARTIAL_ORDER_PLAN, problem)
    index = {id(instance): number for number, instance in enumerate(instances)}
    theirs = {(index[id(a)], index[id(b)]) for a, after in deordered.get_adjacency_list.items() for b in after}
    ours = plan_order(actions)
    assert closure(len(actions), ours) == closure(len(actions), theirs)
    assert all(run([actions[i] for i in sequence], kitchen.initial_state) is not None
               for sequence in itertools.islice(linear_extensions(len(actions), ours), 50))
