"""The backend's tables: skills and perception tests found by name, places perceived, layers kept apart."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cogplan.backends.base import SkillStatus
from cogplan.backends.pybullet import registry
from cogplan.world import Atom, GroundAction

pytestmark = pytest.mark.pybullet

PACKAGE = Path(registry.__file__).parent


def test_a_skill_registered_by_a_decorator_runs_for_its_action(backend, monkeypatch):
    monkeypatch.setitem(registry.SKILLS, "juggle", None)  # taken out again after the test
    seen = []

    @registry.skill("juggle")
    def juggle(ctx, item):
        seen.append(item)
        yield "juggling"
        return True

    skill = backend.start(GroundAction("juggle", ("ball",)))
    assert skill.step() is SkillStatus.RUNNING and skill.feedback == "juggling"
    assert skill.step() is SkillStatus.SUCCEEDED
    assert seen == ["ball"]


def test_an_action_runs_the_skill_its_domain_names(backend, kitchen):
    assert kitchen.domain.skill_for("find-inside") == "find"
    skill = backend.start(GroundAction("find-inside", ("spoon", "drawer")))
    for _ in range(400):
        if skill.step() is not SkillStatus.RUNNING:
            break
    assert "camera" in skill.feedback  # the find skill ran, and saw nothing in the shut drawer


def test_a_perception_test_registered_elsewhere_adds_its_atoms(backend, monkeypatch):
    monkeypatch.setitem(registry.PERCEPTION_TESTS, "seen", list(registry.PERCEPTION_TESTS["seen"]))

    @registry.perception_test("seen")
    def told(ctx, predicate):
        return [("ball",)]

    state = backend.perceive_state()
    assert Atom("found", ("ball",)) in state
    assert Atom("on", ("red_cup", "counter")) in state  # the other tests still run


def test_static_facts_come_from_the_domain_list(backend, kitchen):
    state = backend.perceive_state()
    for atom in kitchen.initial_state:
        if atom.predicate in kitchen.domain.static:
            assert atom in state, atom


def test_robot_at_is_the_furniture_it_drove_to_then_the_room(backend, succeed, kitchen):
    succeed(backend, "navigate", "kitchen", "sofa")
    pose = backend.robot.base_pose()
    approach = kitchen.objects["sofa"].properties["approach"]
    assert np.hypot(pose.x - approach[0], pose.y - approach[1]) < 0.1
    state = backend.perceive_state()
    assert Atom("robot-at", ("sofa",)) in state
    assert Atom("robot-at", ("living_room",)) not in state
    succeed(backend, "navigate", "sofa", "living_room")
    assert Atom("robot-at", ("living_room",)) in backend.perceive_state()
    succeed(backend, "navigate", "living_room", "user")
    state = backend.perceive_state()
    assert Atom("robot-at", ("user",)) in state
    assert [a for a in state if a.predicate == "robot-at"] == [Atom("robot-at", ("user",))]


def test_robot_at_follows_the_furniture_a_skill_worked_at(backend, succeed):
    succeed(backend, "pick", "red_cup", "counter")
    assert Atom("robot-at", ("counter",)) in backend.perceive_state()
    succeed(backend, "place", "red_cup", "table")
    assert Atom("robot-at", ("table",)) in backend.perceive_state()


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


def test_skills_motion_and_context_never_import_the_backend():
    backend = "cogplan.backends.pybullet.backend"
    lower = ["context.py", "motion.py", "grasp.py", "manipulation.py", "perception.py", "errors.py", "registry.py"]
    for path in [PACKAGE / name for name in lower] + sorted((PACKAGE / "skills").glob("*.py")):
        assert backend not in _imports(path), path.name
    for name in ("context.py", "errors.py", "registry.py"):
        imported = _imports(PACKAGE / name)
        assert not any(m.startswith(f"cogplan.backends.pybullet.{up}") for up in ("skills", "motion", "grasp", "manipulation") for m in imported), name


def test_importing_the_package_loads_no_simulator():
    code = "import sys, cogplan.backends.pybullet as b; print('pybullet' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
