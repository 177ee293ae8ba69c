"""Renders trees as text (py_trees' ascii and unicode displays, BehaviorTree.CPP XML) or pictures (DOT, SVG, PNG).

In pictures a composite with memory has a double border: py_trees marks it with a circled M
that Graphviz's default font lacks, and it tells apart nodes of the same name by appending
``*`` to the label; the labels here are the behaviours' own names (the DOT node ids stay unique).
"""

from __future__ import annotations

import shutil

import py_trees

from cogplan.errors import BackendUnavailable, UsageError
from cogplan.trees.btcpp import to_btcpp_xml

FORMATS = ("ascii", "unicode", "dot", "svg", "png", "btcpp")


def render_tree(root: py_trees.behaviour.Behaviour, fmt: str = "unicode", show_status: bool = False) -> str | bytes:
    """Text for ascii, unicode, dot and btcpp (BehaviorTree.CPP v4 XML); bytes for svg and png (which need Graphviz)."""
    if fmt == "btcpp":
        return to_btcpp_xml(root)
    if fmt == "ascii":
        return py_trees.display.ascii_tree(root, show_status=show_status)
    if fmt == "unicode":
        return py_trees.display.unicode_tree(root, show_status=show_status)
    if fmt not in FORMATS:
        raise UsageError(f"unknown tree format {fmt!r}; choose one of {', '.join(FORMATS)}", FORMATS)
    graph = dot_graph(root)
    if fmt == "dot":
        return graph.to_string()
    if shutil.which("dot") is None:
        raise BackendUnavailable(
            f"rendering {fmt} needs Graphviz, which is not installed (e.g. apt-get install graphviz); "
            "--format dot writes the graph as text"
        )
    return graph.create(format=fmt)


def dot_graph(root: py_trees.behaviour.Behaviour):
    """py_trees' DOT graph of `root`, labelled with plain names and memory shown as a double border."""
    graph = py_trees.display.dot_tree(root)
    nodes = {node.get_name().strip('"'): node for node in graph.get_nodes()}
    for dot_name, behaviour in _dot_names(root).items():
        node = nodes.get(dot_name)
        if node is None:
            continue
        node.set_label(behaviour.name)
        if getattr(behaviour, "memory", False):
            node.set("peripheries", 2)
    return graph


def _dot_names(root: py_trees.behaviour.Behaviour) -> dict[str, py_trees.behaviour.Behaviour]:
    """The node id py_trees' dot_tree gives each behaviour: depth first, ``*`` added until unique."""
    names = {root.name: root}

    def visit(parent: py_trees.behaviour.Behaviour) -> None:
        for child in parent.children:
            name = child.name
            while name in names:
                name += "*"
            names[name] = child
            if child.children:
                visit(child)

    visit(root)
    return names
