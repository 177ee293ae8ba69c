"""The goal and planning layers import only what lies below them, lazy imports inside functions included."""

import ast
from pathlib import Path

import pytest

from paths import PROJECT_ROOT

SRC = PROJECT_ROOT / "src"


def imports_of(path: Path) -> list[tuple[str, tuple[str, ...]]]:
    """Every import in a module, at any depth, as (module imported, names taken from it)."""
    package = ".".join(path.relative_to(SRC).with_suffix("").parts[:-1]) if SRC in path.parents else ""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found.extend((alias.name, ()) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            module = ".".join(part for part in (base, node.module or "") if part)
            found.append((module, tuple(alias.name for alias in node.names)))
    return found


def modules(package: str) -> dict[str, Path]:
    return {".".join(path.relative_to(SRC).with_suffix("").parts).removesuffix(".__init__"): path
            for path in sorted((SRC / package.replace(".", "/")).rglob("*.py"))}


def cogplan_imports(package: str) -> set[str]:
    return {module for path in modules(package).values() for module, _ in imports_of(path)
            if module.startswith("cogplan.") and not module.startswith(package)}


def within(module: str, allowed: tuple[str, ...]) -> bool:
    return any(module == name or module.startswith(name + ".") for name in allowed)


def test_planning_imports_only_the_world_and_the_errors_of_cogplan():
    found = cogplan_imports("cogplan.planning")
    assert found and all(within(module, ("cogplan.world", "cogplan.errors")) for module in found), found
    forbidden = ("cogplan.goals", "cogplan.language", "cogplan.trees", "cogplan.backends", "cogplan.server",
                 "cogplan.cli", "cogplan.pipeline", "cogplan.shell")
    assert not [module for module in found if within(module, forbidden)]


def test_goals_import_only_the_world_the_errors_and_the_intent_of_cogplan():
    found = cogplan_imports("cogplan.goals")
    assert found == {module for module in found if within(module, ("cogplan.world", "cogplan.errors",
                                                                    "cogplan.language.intent"))}, found
    assert not any(module.startswith("unified_planning") for path in modules("cogplan.goals").values()
                   for module, _ in imports_of(path))


@pytest.mark.parametrize("package", ["cogplan.planning", "cogplan.goals"])
def test_the_modules_of_a_package_import_each_other_without_a_cycle(package):
    inside = modules(package)
    edges = {name: {target for module, names in imports_of(path) for target in (module, *(f"{module}.{n}" for n in names))
                    if target in inside and target != name}
             for name, path in inside.items()}
    done: set[str] = set()

    def visit(name: str, trail: tuple[str, ...]) -> None:
        assert name not in trail, " -> ".join((*trail, name))
        if name in done:
            return
        for target in sorted(edges.get(name, ())):
            visit(target, (*trail, name))
        done.add(name)

    for name in sorted(edges):
        visit(name, ())


def test_no_module_imports_a_private_name_of_the_planning_or_goal_layer():
    private = []
    for path in sorted(SRC.rglob("*.py")) + sorted((PROJECT_ROOT / "tests").rglob("*.py")):
        for module, names in imports_of(path):
            if within(module, ("cogplan.planning", "cogplan.goals")):
                private += [f"{path.name}: {module}.{name}" for name in names if name.startswith("_")]
    assert private == []
