import pytest
import py_trees

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.planning import plan_for_goals
from cogplan.trees.behaviours import STATE_KEY
from cogplan.world import parse_atom


@pytest.fixture
def plan_in(kitchen):
    """A validated plan for goal texts, from the kitchen's initial state."""
    def make(*goal_texts, state=None):
        return plan_for_goals(kitchen, state or kitchen.initial_state, [parse_atom(t) for t in goal_texts]).actions
    return make


@pytest.fixture
def at_counter(kitchen):
    """The kitchen's start with the robot already at the counter: picking the red cup is one step."""
    return kitchen.initial_state.with_changes(add=[parse_atom("(robot-at counter)")], delete=[parse_atom("(robot-at kitchen)")])


@pytest.fixture
def ticking(kitchen):
    """Set a tree up on a symbolic backend and tick it; returns (tree, backend, tick)."""
    def make(root, state=None, **backend_options):
        backend = SymbolicBackend(kitchen, **backend_options)
        if state is not None:
            backend.state = state
        tree = py_trees.trees.BehaviourTree(root)
        tree.setup(backend=backend)
        board = py_trees.blackboard.Client(name="test")
        board.register_key(key=STATE_KEY, access=py_trees.common.Access.WRITE)
        board.set(STATE_KEY, backend.perceive_state())

        def tick(times=1):
            """Tick up to `times` times, stopping once the tree has finished."""
            for _ in range(times):
                tree.tick()
                if root.status is not py_trees.common.Status.RUNNING:
                    break
            return root.status

        return tree, backend, tick
    return make
