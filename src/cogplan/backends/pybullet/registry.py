"""Name → function tables the backend looks things up in: skills, perception tests, setup hooks.

A skill is a generator function `program(ctx, *action_args)` registered under the skill name the
domain's [actions] table gives (`@skill("pick")`). A perception test is `test(ctx, predicate)`
yielding the argument tuples for which `predicate` holds, registered under the test name the
domain's [perception] table gives (`@perception_test("rests-on")`); several functions may share a
name and their atoms are joined. A setup hook `hook(ctx)` runs once when a backend has built its
world, to add bodies, state in `ctx.extras` or a ticker (`ctx.tickers`).

Every module of the `skills` package is imported by `load_extensions()` before a backend is built,
so a new skill, test or hook is one new module there with its decorators.
"""

from __future__ import annotations

import importlib
import pkgutil
from typing import Any, Callable, Iterable, TypeVar

SkillProgram = Callable[..., Any]  # (ctx, *args) -> Program
PerceptionTest = Callable[[Any, str], Iterable[tuple[str, ...]]]
SetupHook = Callable[[Any], None]

SKILLS: dict[str, SkillProgram] = {}
PERCEPTION_TESTS: dict[str, list[PerceptionTest]] = {}
SETUP_HOOKS: list[SetupHook] = []

F = TypeVar("F", bound=Callable[..., Any])


def skill(*names: str) -> Callable[[F], F]:
    """Register a skill program under each of `names` (a later module may replace one)."""

    def register(program: F) -> F:
        for name in names:
            SKILLS[name] = program
        return program

    return register


def perception_test(name: str) -> Callable[[F], F]:
    """Add a perception test to those behind `name`."""

    def register(test: F) -> F:
        tests = PERCEPTION_TESTS.setdefault(name, [])
        if test not in tests:
            tests.append(test)
        return test

    return register


def setup_hook(hook: F) -> F:
    """Run `hook(ctx)` when a backend's world is built."""
    if hook not in SETUP_HOOKS:
        SETUP_HOOKS.append(hook)
    return hook


_loaded = False


def load_extensions() -> None:
    """Import every module of the skills package once, so that their decorators register them."""
    global _loaded
    if _loaded:
        return
    package = importlib.import_module("cogplan.backends.pybullet.skills")
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
        importlib.import_module(f"{package.__name__}.{info.name}")
    _loaded = True
