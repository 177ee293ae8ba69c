"""The language layer imports only cogplan.world, cogplan.errors, cogplan.caching and itself: at the top of a module or inside a
function, by an import statement or by importlib (docs/language.md)."""

import ast
from pathlib import Path

import cogplan.language

LANGUAGE = Path(cogplan.language.__file__).parent
ALLOWED = ("cogplan.world", "cogplan.errors", "cogplan.caching", "cogplan.language")
FORBIDDEN = ("cogplan.goals", "cogplan.planning", "cogplan.trees", "cogplan.backends", "cogplan.server",
             "cogplan.cli", "cogplan.pipeline", "cogplan.shell")


def imported(source: str, package: str) -> list[tuple[int, str]]:
    """Every module a module of `package` imports, with its line: absolute, relative, lazy, or by importlib."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # from . import x, from ..words import y
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parts, *([base] if base else [])])
            found += [(node.lineno, f"{base}.{alias.name}") for alias in node.names]  # "from cogplan import goals"
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", "")) in (
                "import_module", "__import__") and node.args and isinstance(node.args[0], ast.Constant):
            found.append((node.lineno, str(node.args[0].value)))
    return found


def _package(path: Path) -> str:
    """The package a module file is in (a package's __init__.py is in the package itself)."""
    return ".".join(path.relative_to(LANGUAGE.parents[1]).with_suffix("").parts[:-1])


def test_the_language_layer_imports_only_world_errors_caching_and_itself():
    modules = sorted(LANGUAGE.rglob("*.py"))
    assert len(modules) > 30
    wrong = [f"{path.relative_to(LANGUAGE)}:{line}: {name}" for path in modules
             for line, name in imported(path.read_text(), _package(path))
             if name.startswith("cogplan") and not name.startswith(ALLOWED)]
    assert not wrong, "\n".join(wrong)


# Within the layer, what each package may import of it (its __init__.py says so too): words are the bottom.
WITHIN = {
    "words": ("words",),
    "records": ("words", "records", "intent"),
    "grounding": ("words", "records", "grounding"),
    "passes": ("words", "records", "grounding", "passes", "intent", "spacy_model"),
    "readers": ("words", "records", "grounding", "passes", "readers", "intent"),
}


def test_each_package_of_the_layer_imports_only_those_below_it():
    wrong = []
    for package, allowed in WITHIN.items():
        for path in sorted((LANGUAGE / package).rglob("*.py")):
            for line, name in imported(path.read_text(), _package(path)):
                if name.startswith("cogplan.language") and not name.startswith(
                        tuple(f"cogplan.language.{below}" for below in allowed)):
                    wrong.append(f"{path.relative_to(LANGUAGE)}:{line}: {name}")
    assert not wrong, "\n".join(wrong)


def test_a_lazy_or_dynamic_import_of_a_higher_layer_is_found():
    source = ("def settle():\n    from cogplan.goals import intent_to_atoms\n"
              "def plan():\n    import importlib\n    importlib.import_module('cogplan.planning')\n"
              "from cogplan import pipeline\n")
    names = {name for _, name in imported(source, "cogplan.language.passes")}
    assert {n for n in names if n.startswith(FORBIDDEN)} == {
        "cogplan.goals.intent_to_atoms", "cogplan.planning", "cogplan.pipeline"}
    relative = {name for _, name in imported("from ..words import senses\nfrom . import order\n", "cogplan.language.passes")}
    assert relative == {"cogplan.language.words.senses", "cogplan.language.passes.order"}
