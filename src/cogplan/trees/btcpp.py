"""Exports cogplan's trees as BehaviorTree.CPP v4 XML (for Groot2, Nav2 and robot stacks) and reads such XML back."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Mapping

import py_trees
from py_trees.composites import Selector, Sequence
from py_trees.decorators import Retry

from cogplan.trees.behaviours import AtomsHold, Recover, RunAction, TimeLimit
from cogplan.trees.parallel import ParallelSteps, WaitFor

FORMAT = "4"
# The node types BT.CPP v4's factory registers itself (bt_factory.cpp), which an action's type may not take.
BUILTIN_TYPES = frozenset({
    "Fallback", "AsyncFallback", "Sequence", "AsyncSequence", "SequenceWithMemory", "Parallel", "ParallelAll",
    "ReactiveSequence", "ReactiveFallback", "IfThenElse", "WhileDoElse", "TryCatch", "Inverter",
    "RetryUntilSuccessful", "KeepRunningUntilFailure", "Repeat", "Timeout", "Delay", "RunOnce", "ForceSuccess",
    "ForceFailure", "AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition", "SetBlackboard", "Sleep",
    "UnsetBlackboard", "SubTree", "Precondition", "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "LoopInt",
    "LoopBool", "LoopDouble", "LoopString", "WasEntryUpdated", "SkipUnlessUpdated", "WaitValueUpdate",
})
ATOMS_HOLD, RECOVER, WAIT_FOR = "AtomsHold", "Recover", "WaitForSteps"
PORT_DESCRIPTIONS = {
    ATOMS_HOLD: {"atoms": "PDDL literals that must all hold in the observed state"},
    RECOVER: {"action": "the plan step that failed every attempt, in PDDL"},
    WAIT_FOR: {"steps": "the plan steps that must have succeeded first, ';' between them; RUNNING until then"},
}
# BT.CPP's reserved attributes (basic_types.cpp: IsReservedAttribute) and the characters a port name may not hold.
_RESERVED_PORTS = frozenset({"name", "ID", "_autoremap", "_failureIf", "_successIf", "_skipIf", "_while",
                             "_onHalted", "_onFailure", "_onSuccess", "_post"})
_PORT_NAME = re.compile(r"[A-Za-z][^\s<>&\"'/\\:*?|.]*")


@dataclass(frozen=True)
class BTNode:
    """One node as BT.CPP sees it: its type (``Sequence``, ``Pick``…), name, other attributes and children."""

    kind: str
    name: str
    attributes: Mapping[str, str] = field(default_factory=dict)
    children: tuple[BTNode, ...] = ()


@dataclass(frozen=True)
class NodeModel:
    """A custom node type as the TreeNodesModel declares it: ``Action`` or ``Condition``, input port → description."""

    category: str
    ports: Mapping[str, str]


@dataclass(frozen=True)
class BTDocument:
    """A BT.CPP XML file: the tree to execute, its ID, and the declared node types."""

    tree_id: str
    tree: BTNode
    models: Mapping[str, NodeModel]


def node_type(action_name: str) -> str:
    """The BT.CPP node type of a PDDL action: ``switch-on`` → ``SwitchOn``."""
    kind = "".join(part[:1].upper() + part[1:] for part in re.split(r"[^A-Za-z0-9]+", action_name))
    if not kind[:1].isalpha():
        raise ValueError(f"action {action_name!r} has no name BehaviorTree.CPP can take as a node type")
    return kind


def action_ports(behaviour: RunAction) -> dict[str, str]:
    """Port → argument of a step: the PDDL parameter names where they are known and allowed, else arg1..argN."""
    args, names = behaviour.action.args, behaviour.parameters
    usable = (len(names) == len(args) and len(set(names)) == len(names)
              and all(_PORT_NAME.fullmatch(n) and n not in _RESERVED_PORTS for n in names))
    if not usable:
        names = tuple(f"arg{k}" for k in range(1, len(args) + 1))
    return dict(zip(names, args))


def describe_tree(root: py_trees.behaviour.Behaviour) -> BTNode:
    """`root` in BT.CPP's terms, the shape `read_btcpp_xml` gives back."""
    return _convert(root, {})


def to_btcpp_xml(root: py_trees.behaviour.Behaviour, tree_id: str = "plan") -> str:
    """BehaviorTree.CPP v4 XML of `root`: one BehaviorTree and the TreeNodesModel of its custom nodes."""
    models: dict[str, tuple[NodeModel, str]] = {}
    tree = _convert(root, models)
    document = ET.Element("root", {"BTCPP_format": FORMAT, "main_tree_to_execute": tree_id})
    ET.SubElement(document, "BehaviorTree", {"ID": tree_id}).append(_element(tree))
    declared = ET.SubElement(document, "TreeNodesModel")
    for kind, (model, _) in sorted(models.items()):
        entry = ET.SubElement(declared, model.category, {"ID": kind})
        for port, description in model.ports.items():
            ET.SubElement(entry, "input_port", {"name": port, "type": "std::string"}).text = description
    ET.indent(document, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(document, encoding="unicode")


def read_btcpp_xml(text: str) -> BTDocument:
    """The main tree and node models of BehaviorTree.CPP v4 XML in the compact form `to_btcpp_xml` writes."""
    document = ET.fromstring(text)
    if document.tag != "root" or document.get("BTCPP_format") != FORMAT:
        raise ValueError(f'not BehaviorTree.CPP v4 XML: the root element is not <root BTCPP_format="{FORMAT}">')
    trees = {element.get("ID"): element for element in document.findall("BehaviorTree")}
    tree_id = document.get("main_tree_to_execute") or (next(iter(trees)) if len(trees) == 1 else None)
    if tree_id not in trees:
        raise ValueError(f"no BehaviorTree with ID {tree_id!r} (the file has {sorted(map(str, trees))})")
    if len(trees[tree_id]) != 1:
        raise ValueError(f"BehaviorTree {tree_id!r} must hold exactly one node, not {len(trees[tree_id])}")
    models = {
        entry.get("ID", ""): NodeModel(entry.tag, {port.get("name", ""): (port.text or "").strip()
                                                   for port in entry if port.tag == "input_port"})
        for declared in document.findall("TreeNodesModel") for entry in declared
    }
    return BTDocument(tree_id, _node(trees[tree_id][0]), models)


def _convert(behaviour: py_trees.behaviour.Behaviour, models: dict[str, tuple[NodeModel, str]]) -> BTNode:
    """`behaviour` as a BTNode, declaring each custom leaf type it uses in `models` (type → model, first user)."""
    children = tuple(_convert(child, models) for child in behaviour.children)
    if isinstance(behaviour, (Sequence, Selector)) and not children:
        raise ValueError(f"{behaviour.name!r} has no children, and a BehaviorTree.CPP control node needs one")
    # BT.CPP v4's Sequence and Fallback resume at the running child, as py_trees' memory does, and
    # start over after a child fails; their Reactive forms tick every child from the first.
    if isinstance(behaviour, Sequence):
        return BTNode("Sequence" if behaviour.memory else "ReactiveSequence", behaviour.name, {}, children)
    if isinstance(behaviour, Selector):
        return BTNode("Fallback" if behaviour.memory else "ReactiveFallback", behaviour.name, {}, children)
    if isinstance(behaviour, ParallelSteps):  # every branch must succeed; the first to fail fails it
        return BTNode("Parallel", behaviour.name, {"success_count": str(len(children)), "failure_count": "1"}, children)
    if isinstance(behaviour, Retry):  # both give num_failures attempts in all
        return BTNode("RetryUntilSuccessful", behaviour.name, {"num_attempts": str(behaviour.num_failures)}, children)
    if isinstance(behaviour, TimeLimit):
        return BTNode("Timeout", behaviour.name, {"msec": str(round(behaviour.seconds * 1000))}, children)
    if isinstance(behaviour, py_trees.behaviours.Success):
        return BTNode("AlwaysSuccess", behaviour.name)
    if isinstance(behaviour, AtomsHold):
        ports = {"atoms": " ".join(map(str, behaviour.atoms))}
        return _leaf(ATOMS_HOLD, "Condition", PORT_DESCRIPTIONS[ATOMS_HOLD], behaviour, ports, models)
    if isinstance(behaviour, WaitFor):
        ports = {"steps": ";".join(str(step.action) for step in behaviour.steps)}
        return _leaf(WAIT_FOR, "Action", PORT_DESCRIPTIONS[WAIT_FOR], behaviour, ports, models)
    if isinstance(behaviour, Recover):
        ports = {"action": str(behaviour.action)}
        return _leaf(RECOVER, "Action", PORT_DESCRIPTIONS[RECOVER], behaviour, ports, models)
    if isinstance(behaviour, RunAction):
        kind = node_type(behaviour.action.name)
        if kind in BUILTIN_TYPES or kind in PORT_DESCRIPTIONS:
            raise ValueError(f"action {behaviour.action.name!r} would be BehaviorTree.CPP node type {kind!r}, "
                             "which BT.CPP or cogplan's export already has: rename the action in the domain")
        ports = action_ports(behaviour)
        described = {port: f"argument {k} of the PDDL action {behaviour.action.name}"
                     for k, port in enumerate(ports, start=1)}
        return _leaf(kind, "Action", described, behaviour, ports, models)
    raise TypeError(
        f"{behaviour.name!r} is a {type(behaviour).__name__}, which has no BehaviorTree.CPP counterpart here: "
        "the export knows Sequence, Selector, Parallel, Retry, TimeLimit, Success, AtomsHold, WaitFor, RunAction "
        "and Recover"
    )


def _leaf(kind: str, category: str, described: Mapping[str, str], behaviour: py_trees.behaviour.Behaviour,
          ports: dict[str, str], models: dict[str, tuple[NodeModel, str]]) -> BTNode:
    model = NodeModel(category, dict(described))
    known, first = models.setdefault(kind, (model, behaviour.name))
    if known != model:
        raise ValueError(f"{first!r} and {behaviour.name!r} would both be BehaviorTree.CPP node type {kind!r}, "
                         f"declared differently: {dict(known.ports)} and {dict(model.ports)}")
    return BTNode(kind, behaviour.name, ports)


def _element(node: BTNode) -> ET.Element:
    element = ET.Element(node.kind, {"name": node.name, **node.attributes})
    element.extend(_element(child) for child in node.children)
    return element


def _node(element: ET.Element) -> BTNode:
    attributes = {key: value for key, value in element.attrib.items() if key != "name"}
    return BTNode(element.tag, element.get("name", ""), attributes, tuple(_node(child) for child in element))
