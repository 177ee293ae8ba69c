"""Behaviour trees: plans compiled into py_trees trees, rendered, and executed with replanning."""

from cogplan.trees.compiler import compile_plan_to_tree
from cogplan.trees.executor import ExecutionInterrupted, ExecutionReport, execute_stages
from cogplan.trees.render import FORMATS, render_tree

__all__ = ["FORMATS", "ExecutionInterrupted", "ExecutionReport", "compile_plan_to_tree", "execute_stages", "render_tree"]
