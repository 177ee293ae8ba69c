"""Unified-planning's environment as cogplan uses it: set up once, cogplan's engines registered, one planning call at a time.

Importing this module first defers ConfigSpace (see `defer_package`), so that it must come
before any import of ``unified_planning``: `cogplan.planning` imports it before anything else.
"""

from __future__ import annotations

import functools
import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import logging
import os
import sys
import threading
import types
import warnings
from pathlib import PurePath


class _DeferredPackage(types.ModuleType):
    """Stands in for a package not imported yet: any use of one of its names imports it (see defer_package)."""

    def __init__(self, name: str, names: tuple[str, ...]):
        super().__init__(name)
        self.__path__ = []  # a package, whose submodules _RealFirst finds
        self.__spec__ = importlib.machinery.ModuleSpec(name, None, is_package=True)
        for attribute in names:
            setattr(self, attribute, _DeferredName(self, attribute))

    def __getattr__(self, name: str):
        if name.startswith("__") and name != "__all__":
            raise AttributeError(name)  # tools probe modules for these: no reason to import
        return getattr(self.real(), name)

    def real(self) -> types.ModuleType:
        """The real package, imported in place of this stand-in the first time it is asked for."""
        with _IMPORTING:
            if sys.modules.get(self.__name__) is self:
                del sys.modules[self.__name__]
            real = importlib.import_module(self.__name__)
            for name, value in list(vars(self).items()):
                if isinstance(value, _DeferredName):
                    setattr(self, name, getattr(real, name))  # from now on the stand-in's names are the real ones
            return real


class _DeferredName:
    """A name of a deferred package, bound before the package is imported: calling it, subclassing it,
    an isinstance check or any attribute is the real one's."""

    def __init__(self, package: _DeferredPackage, name: str):
        self._package, self._name = package, name

    def real(self):
        return getattr(self._package.real(), self._name)

    def __call__(self, *args, **kwargs):
        return self.real()(*args, **kwargs)

    def __getattr__(self, name: str):
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(self.real(), name)

    def __instancecheck__(self, instance) -> bool:
        return isinstance(instance, self.real())

    def __subclasscheck__(self, cls) -> bool:
        return issubclass(cls, self.real())

    def __mro_entries__(self, bases):
        return (self.real(),)

    def __repr__(self) -> str:
        return f"<deferred {self._package.__name__}.{self._name}>"


class _RealFirst(importlib.abc.MetaPathFinder):
    """Finds a submodule of a deferred package (``ConfigSpace.api``) by importing the real package first."""

    def find_spec(self, fullname: str, path, target=None):
        package, dot, _ = fullname.partition(".")
        stand_in = sys.modules.get(package)
        if not dot or not isinstance(stand_in, _DeferredPackage):
            return None
        stand_in.real()
        loaded = sys.modules.get(fullname)
        if loaded is None:
            return importlib.util.find_spec(fullname)
        # The real package imported the submodule itself. The import system takes the spec of a
        # module found in sys.modules meanwhile and would run it again: that spec hands it over.
        spec = importlib.machinery.ModuleSpec(fullname, _HandOver(loaded))
        loaded.__spec__ = spec
        return spec


class _HandOver(importlib.abc.Loader):
    """Loads a module already loaded: the module itself, its own spec given back."""

    def __init__(self, module: types.ModuleType):
        self.module, self.spec = module, module.__spec__

    def create_module(self, spec):
        return self.module

    def exec_module(self, module) -> None:
        module.__spec__ = self.spec


_IMPORTING = threading.RLock()


def defer_package(name: str, names: tuple[str, ...]) -> None:
    """Put a stand-in for package `name` in sys.modules, unless it is imported already or not installed.

    Unified-planning's engine module and pyperplan's import ConfigSpace only to annotate and
    build `get_configuration_space()`, which only tools that tune an engine's settings call;
    ConfigSpace imports scipy.stats, about 1.5 s of a one-shot ``cogplan run``. The stand-in
    binds `names` (``ConfigurationSpace``) to deferred names, and imports the real package the
    first time any of its names is used, removing itself from sys.modules first, so that from
    then on every ``import ConfigSpace`` gets the real one. A submodule imported meanwhile is
    found by importing the real package first.
    """
    if name in sys.modules or importlib.util.find_spec(name) is None:
        return
    if not any(isinstance(finder, _RealFirst) for finder in sys.meta_path):
        sys.meta_path.insert(0, _RealFirst())
    sys.modules[name] = _DeferredPackage(name, names)


defer_package("ConfigSpace", ("ConfigurationSpace",))
# Unified-planning's problem and plan modules import networkx (0.15 s) for causal graphs and
# partial-order plans, which cogplan never asks for; annotations name nx.DiGraph when they load.
defer_package("networkx", ("DiGraph",))

import unified_planning as up  # noqa: E402  (after the stand-in, which must come first)
import unified_planning.engines.factory as _factory  # noqa: E402

# The planner that chooses the engines itself (cogplan.planning.portfolio); any other name is an engine's.
AUTO = "auto"

# unified-planning's environment (its expression manager and caches) is not safe for threads: one planning
# call at a time, which costs a server nothing, as planning holds the interpreter anyway.
PLANNING_LOCK = threading.RLock()


def _config_locations() -> list[str]:
    """UP's `get_possible_config_locations`, the same list of up.ini files, found without inspect.stack.

    UP looks for its configuration beside the program that runs and in the home directory; it
    finds the program as the outermost frame's file with inspect.stack(), which reads the source
    of every frame on the stack, about 0.2 s of a one-shot command. The outermost frame is
    the same without reading any source.
    """
    frame = sys._getframe()
    while frame.f_back is not None:
        frame = frame.f_back
    files = []
    for folder in PurePath(os.path.abspath(frame.f_code.co_filename)).parents:
        files += [os.path.join(folder, "up.ini"), os.path.join(folder, ".up.ini")]
    home = os.path.expanduser("~")
    return files + [os.path.join(home, name) for name in ("up.ini", ".up.ini", ".uprc")]


_factory.get_possible_config_locations = _config_locations  # before any environment makes its factory

# Engines for temporal problems only (planning/temporal.py adds them when asked for them): UP's factory
# imports every engine it lists when made, and Tamer's and LPG's packages cost every process 0.3 s.
TEMPORAL_ONLY = {name: _factory.DEFAULT_ENGINES.pop(name) for name in ("tamer", "lpg", "lpg-anytime", "lpg-repairer")
                 if name in _factory.DEFAULT_ENGINES}


def planning_environment() -> up.environment.Environment:
    """The UP environment, set up once: quiet, and allowing an action and a predicate one name."""
    env = up.environment.get_environment()
    if not getattr(env, "_cogplan_ready", False):
        env.credits_stream = None
        # PDDL keeps actions and predicates apart: `open` and `clean` are both.
        env.error_used_name = False
        warnings.filterwarnings("ignore", message="Name .* already defined", category=UserWarning)
        _register_engines(env)
        env._cogplan_ready = True
    return env


def _register_engines(env: up.environment.Environment) -> None:
    """Put cogplan's subclasses of installed engines (cogplan.planning.engines) in their place."""
    try:
        from cogplan.planning.engines import ENGINES
    except ImportError:  # an engine's package is missing: UP's own engines stay as they are
        return
    for name, class_name in ENGINES.items():
        env.factory.add_engine(name, "cogplan.planning.engines", class_name)


def available_planners() -> list[str]:
    """Names of the installed engines that can solve a problem in one shot."""
    return list(_installed_planners())


@functools.lru_cache(maxsize=1)
def _installed_planners() -> tuple[str, ...]:
    factory = planning_environment().factory
    names = []
    for name in factory.engines:
        try:
            if factory.engine(name).is_oneshot_planner():
                names.append(name)
        except Exception as exc:  # an engine whose package is broken is simply not available
            logging.getLogger(__name__).debug("planning engine %s unavailable: %s", name, exc)
            continue
    return tuple(names)
