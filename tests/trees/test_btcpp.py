"""BehaviorTree.CPP v4 export: the dumps in trees/ mirror the py_trees trees node by node, and Groot2 gets its models."""

import xml.etree.ElementTree as ET

import py_trees
import pytest
from py_trees.composites import Selector, Sequence
from py_trees.decorators import Retry

from cogplan.examples import dump_name, example_trees
from cogplan.planning import action_parameters
from cogplan.trees import compile_plan_to_tree, render_tree
from cogplan.trees.behaviours import AtomsHold, Recover, RunAction, TimeLimit
from cogplan.trees.btcpp import describe_tree, read_btcpp_xml, to_btcpp_xml
from cogplan.trees.compiler import compile_step
from cogplan.trees.parallel import ParallelSteps, WaitFor
from cogplan.world import GroundAction

from paths import PROJECT_ROOT

# What each py_trees kind must become in BT.CPP v4, written out here rather than taken from the exporter.
CAMEL_CASE = {"navigate": "Navigate", "pick": "Pick", "place": "Place", "take-out": "TakeOut", "put-in": "PutIn",
              "put-in-vessel": "PutInVessel", "take-from-vessel": "TakeFromVessel", "open": "Open", "close": "Close",
              "clean": "Clean", "rinse": "Rinse", "heat": "Heat", "cool": "Cool", "slice": "Slice",
              "switch-on": "SwitchOn", "switch-off": "SwitchOff", "find": "Find", "find-inside": "FindInside",
              "hand-over": "HandOver"}


def assert_mirrors(node, behaviour, seen):
    """`node` (read from XML) is `behaviour`: kind, name, attempts, time limit, ports, children in order."""
    where = f"at {behaviour.name!r}"
    assert node.name == behaviour.name, where
    seen.add(node.kind)
    if isinstance(behaviour, ParallelSteps):  # every branch must succeed, one failing fails it
        assert (node.kind, node.attributes) == ("Parallel", {"success_count": str(len(behaviour.children)),
                                                             "failure_count": "1"}), where
    elif isinstance(behaviour, WaitFor):
        assert (node.kind, node.attributes) == ("WaitForSteps", {"steps": ";".join(str(s.action) for s in behaviour.steps)})
    elif isinstance(behaviour, Sequence):
        assert node.kind == ("Sequence" if behaviour.memory else "ReactiveSequence"), where
    elif isinstance(behaviour, Selector):
        assert node.kind == ("Fallback" if behaviour.memory else "ReactiveFallback"), where
    elif isinstance(behaviour, Retry):
        assert (node.kind, node.attributes) == ("RetryUntilSuccessful", {"num_attempts": str(behaviour.num_failures)})
    elif isinstance(behaviour, TimeLimit):
        assert node.kind == "Timeout" and int(node.attributes["msec"]) == behaviour.seconds * 1000, where
    elif isinstance(behaviour, AtomsHold):
        assert (node.kind, node.attributes) == ("AtomsHold", {"atoms": " ".join(map(str, behaviour.atoms))}), where
    elif isinstance(behaviour, Recover):
        assert (node.kind, node.attributes) == ("Recover", {"action": str(behaviour.action)}), where
    elif isinstance(behaviour, RunAction):
        assert node.kind == CAMEL_CASE[behaviour.action.name], where
        assert tuple(node.attributes.values()) == behaviour.action.args, where
        assert tuple(node.attributes) == behaviour.parameters, "ports are the PDDL parameter names " + where
    else:
        assert isinstance(behaviour, py_trees.behaviours.Success) and node.kind == "AlwaysSuccess", where
    assert len(node.children) == len(behaviour.children), where
    for child_node, child in zip(node.children, behaviour.children):
        assert_mirrors(child_node, child, seen)


def test_every_xml_dump_mirrors_the_tree_of_its_command():
    trees = example_trees()
    dumps = {path.stem: path for path in (PROJECT_ROOT / "trees").glob("*.xml")}
    assert set(dumps) == {dump_name(command) for command in trees}
    seen = set()
    for command, tree in trees.items():
        document = read_btcpp_xml(dumps[dump_name(command)].read_text())
        assert document.tree_id == "plan"
        assert_mirrors(document.tree, tree, seen)
        assert document.tree == describe_tree(tree)
    assert {"Sequence", "Fallback", "Parallel", "WaitForSteps", "RetryUntilSuccessful", "Timeout", "AtomsHold",
            "Recover", "Navigate", "Pick", "Place"} <= seen


def test_the_model_declares_every_leaf_type_with_its_ports(kitchen, plan_in):
    actions = plan_in("(on red_cup table)")
    root = compile_plan_to_tree(actions, recoverable=kitchen.domain.recovers, parameters=action_parameters(kitchen))
    document = read_btcpp_xml(to_btcpp_xml(root))
    leaves = {}

    def collect(node):
        if not node.children:
            leaves.setdefault(node.kind, set(node.attributes))
        for child in node.children:
            collect(child)

    collect(document.tree)
    assert set(leaves) == {"AtomsHold", "Navigate", "Pick", "Place", "Recover"} == set(document.models)
    for kind, ports in leaves.items():
        assert set(document.models[kind].ports) == ports, kind
        assert all(document.models[kind].ports.values()), f"{kind}'s ports are described for Groot2"
    assert document.models["AtomsHold"].category == "Condition"
    assert {document.models[k].category for k in ("Navigate", "Pick", "Place", "Recover")} == {"Action"}
    assert document.models["Navigate"].ports.keys() == {"from", "to"}


def test_a_step_with_recovery_is_a_fallback_to_the_recover_action(plan_in):
    (pick,) = [a for a in plan_in("(holding red_cup)") if a.name == "pick"]
    step = read_btcpp_xml(to_btcpp_xml(compile_step(pick, 2, recover=True))).tree
    assert (step.kind, step.name) == ("Fallback", "2. (pick red_cup counter)")  # the skip is decided as it begins
    act = step.children[1].children[1]
    assert (act.kind, act.name) == ("Fallback", "act or recover")
    attempt, recovery = act.children
    assert attempt.kind == "RetryUntilSuccessful" and attempt.children[0].children[0].kind == "Pick"
    assert [(n.kind, n.name) for n in recovery.children] == [("Recover", "back to a safe pose"),
                                                             ("AtomsHold", "done after all?")]
    assert recovery.kind == "Sequence" and recovery.children[0].attributes == {"action": "(pick red_cup counter)"}

    plain = read_btcpp_xml(to_btcpp_xml(compile_step(pick, 2, recover=False)))
    assert "Fallback" not in {n.kind for n in plain.tree.children[1].children} and "Recover" not in plain.models


def test_the_xml_is_btcpp_v4_with_one_tree(plan_in):
    root = compile_plan_to_tree(plan_in("(holding ball)"))
    text = render_tree(root, "btcpp")
    assert text == to_btcpp_xml(root) and text.startswith('<?xml version="1.0" encoding="UTF-8"?>\n')
    document = ET.fromstring(text)
    assert document.tag == "root" and document.get("BTCPP_format") == "4"
    assert document.get("main_tree_to_execute") == "plan"
    (tree,) = document.findall("BehaviorTree")
    assert tree.get("ID") == "plan" and len(tree) == 1 and tree[0].tag == "Sequence"
    assert read_btcpp_xml(to_btcpp_xml(root, tree_id="fetch")).tree_id == "fetch"


def test_ports_are_numbered_when_parameter_names_are_unknown(plan_in):
    root = compile_plan_to_tree(plan_in("(holding ball)"))
    document = read_btcpp_xml(to_btcpp_xml(root))
    (pick,) = [n for n in _walk(document.tree) if n.kind == "Pick"]
    assert pick.attributes == {"arg1": "ball", "arg2": "sofa"}
    assert document.models["Pick"].ports.keys() == {"arg1", "arg2"}


def test_names_are_escaped_and_come_back_unchanged():
    name = 'a <b> & "c" \'d\''
    root = Sequence(name=name, memory=False, children=[py_trees.behaviours.Success(name="</Sequence>")])
    text = to_btcpp_xml(root)
    assert 'name="a &lt;b&gt; &amp; &quot;c&quot; \'d\'"' in text and 'name="&lt;/Sequence&gt;"' in text
    assert read_btcpp_xml(text).tree == describe_tree(root)
    assert read_btcpp_xml(text).tree.kind == "ReactiveSequence" and read_btcpp_xml(text).tree.name == name


def test_a_behaviour_without_a_btcpp_counterpart_is_an_error():
    root = Sequence(name="plan", memory=True, children=[py_trees.behaviours.Failure(name="give up")])
    with pytest.raises(TypeError, match="'give up' is a Failure"):
        to_btcpp_xml(root)
    with pytest.raises(ValueError, match="needs one"):
        to_btcpp_xml(Selector(name="empty", memory=False))


def test_one_node_type_with_two_sets_of_ports_is_an_error(plan_in):
    (pick,) = [a for a in plan_in("(holding red_cup)") if a.name == "pick"]
    named = compile_step(pick, 1, parameters=("o", "s"))
    numbered = compile_step(pick, 2)
    with pytest.raises(ValueError, match="node type 'Pick', declared differently"):
        to_btcpp_xml(Sequence(name="plan", memory=True, children=[named, numbered]))


def test_an_action_named_like_a_builtin_node_is_an_error():
    for name in ("sleep", "recover", "atoms-hold"):
        step = compile_step(GroundAction(name, ("robot",)), 1)
        with pytest.raises(ValueError, match=f"action '{name}' would be BehaviorTree.CPP node type"):
            to_btcpp_xml(step)


def test_reading_other_xml_is_refused():
    with pytest.raises(ValueError, match="BehaviorTree.CPP v4"):
        read_btcpp_xml('<root BTCPP_format="3"><BehaviorTree ID="a"><AlwaysSuccess/></BehaviorTree></root>')
    with pytest.raises(ValueError, match="no BehaviorTree with ID 'b'"):
        read_btcpp_xml('<root BTCPP_format="4" main_tree_to_execute="b"><BehaviorTree ID="a"/></root>')


def _walk(node):
    yield node
    for child in node.children:
        yield from _walk(child)
