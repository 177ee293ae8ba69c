"""Renders trees as text (py_trees' ascii and unicode displays) or pictures (DOT, SVG, PNG via Graphviz)."""

from __future__ import annotations

import shutil

import py_trees

from cogplan.errors import BackendUnavailable, UsageError

FORMATS = ("ascii", "unicode", "dot", "svg", "png")


def render_tree(root: py_trees.behaviour.Behaviour, fmt: str = "unicode", show_status: bool = False) -> str | bytes:
    """Text for ascii, unicode and dot; bytes for svg and png (which need Graphviz's `dot`)."""
    if fmt == "ascii":
        return py_trees.display.ascii_tree(root, show_status=show_status)
    if fmt == "unicode":
        return py_trees.display.unicode_tree(root, show_status=show_status)
    if fmt not in FORMATS:
        raise UsageError(f"unknown tree format {fmt!r}; choose one of {', '.join(FORMATS)}", FORMATS)
    graph = py_trees.display.dot_tree(root)
    if fmt == "dot":
        return graph.to_string()
    if shutil.which("dot") is None:
        raise BackendUnavailable(
            f"rendering {fmt} needs Graphviz, which is not installed (e.g. apt-get install graphviz); "
            "--format dot writes the graph as text"
        )
    return graph.create(format=fmt)
