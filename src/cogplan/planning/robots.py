"""The domain for several robots: the robot's own predicates and the actions using them take the robot.

A domain is written for one robot: `(robot-at ?l)`, `(hand-empty)`, `(holding ?o)`. With several,
each predicate the domain declares the robot's own ([predicates] robot) takes a first parameter of
type `robot`, and each action reading or changing one takes a first parameter `?robot` that its
robot atoms name, so `(pick ?o ?s)` becomes `(pick ?robot ?o ?s)` with `(robot-at ?robot ?s)`.
Actions using no robot predicate (an appliance's work) are kept as they are. The planner then
assigns the work: which robot does which step. The rewriting works on unified-planning's model of
the domain as its PDDLReader reads it, not on the PDDL text.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Iterable

from unified_planning.model import Fluent, InstantaneousAction, Parameter, Problem

ROBOT_TYPE = "robot"
ROBOT_PARAMETER = "robot"


def robot_domain(domain: Problem, robot_predicates: Iterable[str]) -> Problem:
    """`domain` (a problem with no objects but its constants) rewritten for several robots."""
    own = set(robot_predicates)
    missing = own - {fluent.name for fluent in domain.fluents}
    if missing:
        raise ValueError(f"the robot's predicates {sorted(missing)} are not predicates of domain {domain.name}")
    env = domain.environment
    root = domain.user_type("object") if domain.has_type("object") else None  # PDDL's own root type, when declared
    robot = env.type_manager.UserType(ROBOT_TYPE, root)
    rewritten = domain.clone()  # its types and constants; its fluents and actions are made anew
    rewritten.clear_actions()
    rewritten.clear_fluents()
    fluents = {}
    for fluent in domain.fluents:
        if fluent.name in own:
            signature = OrderedDict([(ROBOT_PARAMETER, robot), *((p.name, p.type) for p in fluent.signature)])
            fluents[fluent.name] = Fluent(fluent.name, fluent.type, signature, env)
        else:
            fluents[fluent.name] = fluent
        rewritten.add_fluent(fluents[fluent.name], default_initial_value=domain.fluents_defaults.get(fluent, False))
    for action in domain.actions:
        rewritten.add_action(_action_for_robots(action, own, fluents, robot))
    return rewritten


def _action_for_robots(action: InstantaneousAction, own: set[str], fluents: dict, robot) -> InstantaneousAction:
    if not any(mentions_any(expression, own) for expression in action_expressions(action)):
        return action
    env = action.environment
    parameters = OrderedDict([(ROBOT_PARAMETER, robot), *((p.name, p.type) for p in action.parameters)])
    if len(parameters) != len(action.parameters) + 1:
        raise ValueError(f"action {action.name} has a parameter ?{ROBOT_PARAMETER} already")
    robot_exp = env.expression_manager.ParameterExp(Parameter(ROBOT_PARAMETER, robot, env))
    rewritten = InstantaneousAction(action.name, parameters, env)

    def rewrite(node):
        if node.is_fluent_exp():
            args = [rewrite(arg) for arg in node.args]
            name = node.fluent().name
            return fluents[name](robot_exp, *args) if name in own else fluents[name](*args)
        if not node.args:
            return node
        if node.is_exists() or node.is_forall():
            return env.expression_manager.create_node(node.node_type, (rewrite(node.arg(0)),), node.variables())
        return env.expression_manager.create_node(node.node_type, tuple(rewrite(arg) for arg in node.args))

    for condition in action.preconditions:
        rewritten.add_precondition(rewrite(condition))
    for effect in action.effects:
        rewritten.add_effect(rewrite(effect.fluent), rewrite(effect.value), rewrite(effect.condition))
    return rewritten


def action_expressions(action: InstantaneousAction):
    """Every expression of `action`: its preconditions, its effects' fluents and their conditions."""
    yield from action.preconditions
    for effect in action.effects:
        yield effect.fluent
        yield effect.condition


def mentions_any(node, own: set[str]) -> bool:
    """Whether expression `node` reads any fluent named in `own`."""
    if node.is_fluent_exp() and node.fluent().name in own:
        return True
    return any(mentions_any(arg, own) for arg in node.args)
