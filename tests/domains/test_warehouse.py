"""A second domain added as a folder (domains/warehouse): understood, planned and run with no code of its own."""

import pytest

from cogplan.errors import AmbiguousReference
from cogplan.session import plan_command, understand
from cogplan.world import load_scene


@pytest.fixture(scope="module")
def warehouse():
    return load_scene("warehouse")


def test_the_warehouse_declares_its_own_types_and_backend(warehouse):
    assert warehouse.domain.name == "warehouse" and warehouse.domain.default_backend == "symbolic"
    assert warehouse.is_a("dock_1", "zone") and warehouse.is_a("red_crate", "crate")
    assert "(wraps wrapper)" in warehouse.initial_state.sorted_strings()


@pytest.mark.parametrize("command, goals", [
    ("move the red crate to dock 1", [["(stored red_crate dock_1)"]]),
    ("please scan the green crate", [["(scanned green_crate)"]]),
    ("lift the blue box", [["(carrying blue_crate)"]]),
    ("drive to the wrapping station", [["(robot-in wrapper)"]]),
    ("wrap the red crate, then take it to dock 2", [["(wrapped red_crate)"], ["(stored red_crate dock_2)"]]),
])
def test_warehouse_commands_become_its_goals(warehouse, command, goals):
    assert understand(command, warehouse).goals.as_strings() == goals


def test_a_crate_on_its_own_is_ambiguous_and_a_crate_is_any(warehouse):
    with pytest.raises(AmbiguousReference) as caught:
        understand("scan the crate", warehouse)
    assert set(caught.value.candidates) == {"red_crate", "blue_crate", "green_crate"}
    plan = plan_command("put a crate on dock 2", warehouse, "pyperplan", 60)
    moved = [a for a in plan.actions if a.name == "lower"]
    assert len(moved) == 1 and moved[0].args[1] == "dock_2"


def test_warehouse_runs_end_to_end_through_the_cli(cogplan):
    status, out, _ = cogplan("run", "wrap the blue crate and bring it to dock 1", "--scene", "warehouse", "--json")
    assert status == 0, out
    assert out["success"] and out["backend"] == "symbolic"
    assert {"(wrapped blue_crate)", "(stored blue_crate dock_1)"} <= set(out["final_state"])
    assert out["plan"][0] == "(lift blue_crate rack_a)"
