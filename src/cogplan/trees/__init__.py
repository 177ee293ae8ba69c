"""Behaviour trees: plans compiled into py_trees trees, rendered, and executed with replanning.

Only this package imports py_trees. It may import the world, the errors, the event protocol and the
backends' interface (`backends.base`): the planner it replans with is handed in, never imported.
"""

from cogplan.trees.compiler import compile_plan_to_tree
from cogplan.trees.executor import ExecutionInterrupted, ExecutionReport, execute_stages
from cogplan.trees.render import FORMATS, render_tree

__all__ = ["FORMATS", "ExecutionInterrupted", "ExecutionReport", "compile_plan_to_tree", "execute_stages", "render_tree"]
