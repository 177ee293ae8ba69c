"""Snapshots of a running tree in py_trees_js's format, as the live page draws them."""

from __future__ import annotations

from py_trees.common import Status

from cogplan.trees import compile_plan_to_tree
from cogplan.trees.snapshot import snapshot_signature, tree_snapshot


def test_every_node_is_in_the_snapshot_with_its_children_in_order(plan_in):
    root = compile_plan_to_tree(plan_in("(holding red_cup)"), retries=2)
    snapshot = tree_snapshot(root, timestamp=12.5)
    behaviours = snapshot["behaviours"]
    assert snapshot["timestamp"] == 12.5 and len(behaviours) == len(list(root.iterate()))
    top = behaviours["1"]
    assert top["name"] == root.name and top["colour"] == "#FFA500" and top["details"] == "with memory"
    assert [behaviours[child]["name"] for child in top["children"]] == [child.name for child in root.children]
    leaf = next(node for node in behaviours.values() if node["name"] == "(pick red_cup counter)")
    assert "children" not in leaf and leaf["data"]["Type"].endswith("RunAction") and leaf["status"] == "INVALID"
    assert snapshot["visited_path"] == []  # nothing ticked yet


def test_a_tick_shows_in_statuses_feedback_and_the_visited_path(plan_in, at_counter, ticking):
    root = compile_plan_to_tree(plan_in("(holding red_cup)", state=at_counter), retries=2)
    tree, backend, tick = ticking(root, state=at_counter)
    before = tree_snapshot(root)
    tick()
    after = tree_snapshot(root)
    assert snapshot_signature(after) != snapshot_signature(before)
    statuses = {node["name"]: node["status"] for node in after["behaviours"].values()}
    assert statuses[root.name] in (Status.RUNNING.value, Status.SUCCESS.value)
    assert "1" in after["visited_path"]
    assert all(after["behaviours"][node]["status"] != "INVALID" for node in after["visited_path"])
    # the signature leaves out the time: the same tree at another moment is the same picture
    assert snapshot_signature(tree_snapshot(root, 1.0)) == snapshot_signature(tree_snapshot(root, 2.0))
