"""`cogplan tree --format btcpp`: BehaviorTree.CPP v4 XML on standard output or in a file."""

import xml.etree.ElementTree as ET

from cogplan.cli import main
from cogplan.trees.btcpp import read_btcpp_xml

SEED = "Pick up the red cup and place it on the table"


def test_tree_format_btcpp_prints_the_xml(capfd, tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path))
    assert main(["tree", SEED, "--format", "btcpp"]) == 0
    out = capfd.readouterr().out  # the CLI writes results to fd 1 itself
    assert ET.fromstring(out).get("BTCPP_format") == "4"
    document = read_btcpp_xml(out)
    steps = document.tree.children
    assert [step.name for step in steps] == ["1. (navigate kitchen counter)", "2. (pick red_cup counter)",
                                             "3. (navigate counter table)", "4. (place red_cup table)"]
    assert {"Navigate", "Pick", "Place", "Recover", "AtomsHold"} == set(document.models)

    target = tmp_path / "plan.xml"
    assert main(["tree", SEED, "--format", "btcpp", "-o", str(target)]) == 0
    assert read_btcpp_xml(target.read_text()) == document
