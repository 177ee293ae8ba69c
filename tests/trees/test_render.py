import shutil

import pytest

from cogplan.errors import BackendUnavailable, UsageError
from cogplan.trees import compile_plan_to_tree, render_tree


def test_text_formats_show_every_step(plan_in):
    root = compile_plan_to_tree(plan_in("(on red_cup table)"))
    for fmt in ("ascii", "unicode"):
        text = render_tree(root, fmt)
        assert "(pick red_cup counter)" in text and "(place red_cup table)" in text
    dot = render_tree(root, "dot")
    assert dot.startswith("digraph") and '"2. (pick red_cup counter)"' in dot


def test_dot_labels_are_plain_names_and_memory_is_a_double_border(kitchen, plan_in):
    import pydot

    root = compile_plan_to_tree(plan_in("(on red_cup table)"), recoverable=kitchen.domain.recovers)
    dot = render_tree(root, "dot")
    assert "Ⓜ" not in dot and "\u24c2" not in dot.lower()
    (graph,) = pydot.graph_from_dot_data(dot)
    labels = [node.get_label().strip('"') for node in graph.get_nodes() if node.get_label()]
    assert not [label for label in labels if label.endswith("*")]
    assert labels.count("do") == 4 and labels.count("retry ×3") == 4
    doubled = {node.get_label().strip('"') for node in graph.get_nodes() if str(node.get("peripheries")) == "2"}
    steps = {f"{number}. {action}" for number, action in enumerate(plan_in("(on red_cup table)"), start=1)}
    assert doubled == {"plan", "do", "act or recover", "recover"} | steps
    ids = [node.get_name() for node in graph.get_nodes() if node.get_name() not in ("node", "edge", "graph")]
    assert len(ids) == len(set(ids))


def test_pictures_need_graphviz(plan_in):
    root = compile_plan_to_tree(plan_in("(holding ball)"))
    if shutil.which("dot"):
        assert render_tree(root, "svg").lstrip().startswith(b"<?xml")
        assert render_tree(root, "png").startswith(b"\x89PNG")
    else:
        with pytest.raises(BackendUnavailable, match="Graphviz"):
            render_tree(root, "svg")


def test_unknown_format_is_a_usage_error(plan_in):
    with pytest.raises(UsageError):
        render_tree(compile_plan_to_tree(()), "jpeg")
