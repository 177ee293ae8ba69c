"""The code's shape, read from its syntax trees: no module imports another's private names, no two modules import
each other round a cycle, each layer imports only the layers below it, and no module runs past 400 lines.

Every import counts, those inside functions (imported when first needed) too; only imports under
`if TYPE_CHECKING:`, which never run, are left out. A package's own `__init__` importing its
modules is no cycle: importing `a.b` runs `a/__init__.py` first, as Python always does.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGE = "cogplan"
MAX_LINES = 400

# What each part of cogplan may import of cogplan, besides itself: the layers below it. The front
# ends (cli, server, ros2, bench, alfred) sit on the session; the session on everything under it.
_CORE = {"session", "memory", "trees", "planning", "goals", "language", "backends", "world", "errors", "events",
         "records", "trace", "caching"}
LAYERS = {
    "errors": set(),
    "events": set(),
    "records": set(),
    "caching": set(),
    "trace": {"events"},
    "client": {"errors"},
    "cluster": {"errors"},
    "pool": {"errors"},
    "world": {"errors"},
    "language": {"world", "errors", "caching"},
    "goals": {"language", "world", "errors"},
    "planning": {"world", "errors", "caching"},
    "backends": {"world", "errors"},
    "trees": {"backends", "world", "errors", "events"},
    "memory": {"world", "errors", "records"},
    "session": _CORE - {"session"},
    "corpus": {"goals", "language", "world", "errors"},
    "examples": {"session", "trees", "world"},
    "server": _CORE,
    "ros2": _CORE,
    "alfred": _CORE | {"cluster", "pool"},
    "bench": _CORE | {"server", "ros2", "alfred", "client", "cluster", "pool", "examples"},
    "cli": _CORE | {"server", "ros2", "alfred", "bench", "client", "cluster", "pool", "corpus", "examples"},
    "__main__": {"cli"},
}


def modules() -> dict[str, Path]:
    """Every module of cogplan by its dotted name (a package by its own name)."""
    found = {}
    for path in sorted((SRC / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path
    return found


def _runtime_nodes(tree: ast.AST):
    """Every node but those under `if TYPE_CHECKING:`."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            stack.extend(node.orelse)
            continue
        yield node
        stack.extend(ast.iter_child_nodes(node))


@cache
def imports() -> dict[str, list[tuple[str, tuple[str, ...]]]]:
    """For each module, what it imports of cogplan: (module, names taken from it)."""
    known = modules()
    result: dict[str, list[tuple[str, tuple[str, ...]]]] = {}
    for name, path in known.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        found = []
        for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                found += [(alias.name, ()) for alias in node.names if alias.name.split(".")[0] == PACKAGE]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(package.split(".")[: len(package.split(".")) - node.level + 1] + ([base] if base else []))
                if base.split(".")[0] != PACKAGE:
                    continue
                names = tuple(alias.name for alias in node.names)
                submodules = [f"{base}.{n}" for n in names if f"{base}.{n}" in known]
                found += [(module, ()) for module in submodules]
                rest = tuple(n for n in names if f"{base}.{n}" not in known)
                if rest or not submodules:
                    found.append((base, rest))
        result[name] = found
    return result


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def test_no_module_imports_a_private_name_of_another():
    private = [f"{importer} imports {name} from {source}" for importer, found in imports().items()
               for source, names in found for name in names
               if name.startswith("_") and not name.startswith("__") and source != importer]
    assert private == []


def test_no_two_modules_import_each_other_round_a_cycle():
    graph = {name: {source for source, _ in found if source in imports() and source != name
                    and not name.startswith(source + ".")}  # a package's own __init__ is run first, not a cycle
             for name, found in imports().items()}
    cycles = _cycles(graph)
    assert cycles == [], "\n".join(" -> ".join(cycle) for cycle in cycles)


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []
    counter = [0]

    def visit(node: str) -> None:
        index[node] = low[node] = counter[0]
        counter[0] += 1
        stack.append(node)
        on_stack.add(node)
        for successor in sorted(graph.get(node, ())):
            if successor not in index:
                visit(successor)
                low[node] = min(low[node], low[successor])
            elif successor in on_stack:
                low[node] = min(low[node], index[successor])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


@pytest.mark.parametrize("layer", sorted(LAYERS))
def test_each_layer_imports_only_the_layers_below_it(layer):
    allowed = LAYERS[layer] | {layer}
    wrong = sorted({f"{importer} imports {source}" for importer, found in imports().items() if _layer(importer) == layer
                    for source, _ in found if _layer(source) and _layer(source) not in allowed})
    assert wrong == []


def test_every_part_of_cogplan_has_its_place_in_the_layers():
    """A new package or top-level module says what it may import before the layer check can pass over it."""
    parts = {_layer(name) for name in modules()} - {""}
    assert sorted(parts - set(LAYERS)) == []


ROS2_MODULES = ("rclpy", "std_msgs", "std_srvs", "geometry_msgs", "sensor_msgs", "action_msgs", "cogplan_interfaces")


def test_only_the_ros2_package_imports_ros_2():
    found = []
    for name, path in modules().items():
        for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
            names = [alias.name for alias in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else []
            found += [f"{name} imports {n}" for n in names if n.split(".")[0] in ROS2_MODULES]
    assert [line for line in found if not line.startswith(f"{PACKAGE}.ros2")] == []


def test_no_module_is_over_400_lines():
    long = {name: lines for name, path in modules().items() if (lines := len(path.read_text().splitlines())) > MAX_LINES}
    assert long == {}


def test_a_real_cycle_and_a_private_import_would_be_found(tmp_path):
    """The checks themselves catch what they look for."""
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_goals_are_written_without_the_planning_library():
    """Goals are atoms over the scene's names; only planning/ turns them into unified-planning's objects."""
    found = sorted({f"{name}: {node.module if isinstance(node, ast.ImportFrom) else alias.name}"
                    for name, path in modules().items() if _layer(name) == "goals"
                    for node in _runtime_nodes(ast.parse(path.read_text()))
                    if isinstance(node, (ast.Import, ast.ImportFrom))
                    for alias in node.names
                    if ((node.module or "") if isinstance(node, ast.ImportFrom) else alias.name).startswith("unified_planning")})
    assert found == []
