"""Snapshots of a running tree in the JSON format py_trees' JavaScript viewer (py_trees_js) draws."""

from __future__ import annotations

import time

import py_trees
from py_trees.common import Status

# py_trees_js's own colours for the kinds of node (its demo tree's).
_COLOURS = {"Sequence": "#FFA500", "Selector": "#00FFFF", "Parallel": "#FFFF00", "Decorator": "#DDDDDD"}
_LEAF_COLOUR = "#555555"


def _kind(node: py_trees.behaviour.Behaviour) -> str:
    if isinstance(node, py_trees.composites.Sequence):
        return "Sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "Selector"
    if isinstance(node, py_trees.composites.Parallel):
        return "Parallel"
    if isinstance(node, py_trees.decorators.Decorator):
        return "Decorator"
    return "Behaviour"


def _preorder(node: py_trees.behaviour.Behaviour):
    yield node
    for child in node.children:
        yield from _preorder(child)


def tree_snapshot(root: py_trees.behaviour.Behaviour, timestamp: float | None = None) -> dict:
    """The tree as py_trees_js wants it: behaviours by id, each with status, name, colour,
    children and its feedback message; `visited_path` holds the nodes ticked (not INVALID)."""
    nodes = list(_preorder(root))  # the root first, each parent before its children
    ids = {node.id: str(number) for number, node in enumerate(nodes, start=1)}
    behaviours: dict[str, dict] = {}
    visited = []
    for node in nodes:
        node_id = ids[node.id]
        kind = _kind(node)
        entry = {
            "id": node_id,
            "status": node.status.value,
            "name": node.name,
            "colour": _COLOURS.get(kind, _LEAF_COLOUR),
            "data": {"Type": f"{type(node).__module__}.{type(node).__name__}",
                     "Feedback": node.feedback_message or ""},
        }
        if node.children:
            entry["children"] = [ids[child.id] for child in node.children]
        if getattr(node, "memory", False):
            entry["details"] = "with memory"
        behaviours[node_id] = entry
        if node.status is not Status.INVALID:
            visited.append(node_id)
    return {"timestamp": time.time() if timestamp is None else timestamp, "visited_path": visited,
            "behaviours": behaviours}


def snapshot_signature(snapshot: dict) -> tuple:
    """What a viewer would show differently: each node's status and feedback, not the time."""
    return tuple((key, node["status"], node["data"]["Feedback"]) for key, node in snapshot["behaviours"].items())
