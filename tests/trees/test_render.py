import shutil

import pytest

from cogplan.errors import BackendUnavailable, UsageError
from cogplan.trees import compile_plan_to_tree, render_tree


def test_text_formats_show_every_step(plan_in):
    root = compile_plan_to_tree(plan_in("(on red_cup table)"))
    for fmt in ("ascii", "unicode"):
        text = render_tree(root, fmt)
        assert "(pick red_cup counter kitchen)" in text and "(place red_cup table kitchen)" in text
    dot = render_tree(root, "dot")
    assert dot.startswith("digraph") and '"1. (pick red_cup counter kitchen)"' in dot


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
