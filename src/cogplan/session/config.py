"""`RunConfig`: everything a run is made of besides the command, with its defaults declared once."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

from cogplan.backends import BACKENDS
from cogplan.errors import UsageError
from cogplan.language import READERS

DEFAULT_SCENE = "kitchen"
DEFAULT_PLANNER = "auto"
DEFAULT_TIMEOUT_S = 60.0  # per planning call
DEFAULT_RETRIES = 3  # attempts per step before recovery
DEFAULT_MAX_REPLANS = 3  # per command
# Who answers "which one?" for a phrase that fits several objects: "ask" puts the question to the
# person when a front end can reach one (a terminal), else it goes back as an ambiguous_reference
# error; "nearest" takes the candidate with the cheapest plan.
CHOOSERS = ("ask", "nearest")


@dataclass(frozen=True)
class RunConfig:
    """How commands are run: the world, where to act, how to plan and read, what to record.

    Every front end (the CLI, the shell, the server, the ROS 2 node, the batch evaluations and the
    benchmarks) builds one of these and hands it to a `Session`; a field left out is the default here.
    """

    scene: str = DEFAULT_SCENE  # a scene name or a .toml path
    backend: str | None = None  # None: the scene's own, else its domain's
    planner: str = DEFAULT_PLANNER
    timeout: float = DEFAULT_TIMEOUT_S
    retries: int = DEFAULT_RETRIES
    max_replans: int = DEFAULT_MAX_REPLANS
    recovery: bool = True  # False: no step gets a recovery branch (the fault bench's "without recovery")
    seed: int = 0  # pybullet: the simulation's seed (item jitter, faults)
    reader: str = "spacy"  # one of language.READERS: the rules, a language model, or the model for what they refuse
    chooser: str = "ask"
    failures: tuple[str, ...] = ()  # symbolic: ACTION[=N] fails N times
    faults: tuple[str, ...] = ()  # pybullet: FAULT[=P] staged with probability P
    gui: bool = False  # pybullet: the simulator's window
    recording: str | None = None  # pybullet: a GIF or a folder of frames
    trace: str | None = None  # where a one-shot run's trace goes; None: beside the run records
    durable_trace: bool = True  # each trace line fsync'ed (a one-shot run); a session's many runs only flush
    keep_records: bool = True  # a record and a trace of every command; batch runs keep their own results
    sequential: bool = False  # one step at a time, even where the plan lets steps overlap (for comparison)
    robots: int | None = None  # robots in the scene; None: the scene's own count (1 + its [[robots]] tables)
    # The household memory's file (habits, named places, preferences kept between runs); None: a clean run
    # that neither reads nor writes one, as the evaluations, the benchmarks and the tests run.
    memory: str | None = None

    def __post_init__(self) -> None:
        if self.reader not in READERS:
            raise UsageError(f"the reader is one of {', '.join(READERS)}, not {self.reader!r}", list(READERS))
        if self.chooser not in CHOOSERS:
            raise UsageError(f"the chooser is one of {', '.join(CHOOSERS)}, not {self.chooser!r}", list(CHOOSERS))
        if self.backend is not None and self.backend not in BACKENDS:
            raise UsageError(f"unknown backend {self.backend!r}; choose one of {', '.join(BACKENDS)}", list(BACKENDS))
        if self.timeout <= 0:
            raise UsageError("the planning time limit must be positive")
        if self.robots is not None and not 1 <= self.robots <= 9:
            raise UsageError(f"a scene has 1 to 9 robots, not {self.robots}")

    def with_(self, **given: Any) -> "RunConfig":
        """This configuration with what is given (None: not given, the value here stays)."""
        known = {f.name for f in fields(self)}
        unknown = sorted(set(given) - known)
        if unknown:
            raise UsageError(f"unknown setting(s): {', '.join(unknown)}")
        chosen = {key: tuple(value) if isinstance(value, list) else value
                  for key, value in given.items() if value is not None}
        return replace(self, **chosen)

    def backend_for(self, scene) -> str:
        """The backend to act on: the one asked for, else the scene's, else its domain's."""
        return self.backend or scene.layout.get("backend") or scene.domain.default_backend

    def backend_options(self, backend: str) -> dict:
        """The keyword arguments of `create_backend` for this configuration; a request the backend cannot
        honour (faults on the symbolic one, failures on the physics) is a UsageError saying which it needs."""
        from cogplan.backends.options import backend_options

        return backend_options(backend, fail=self.failures, inject=self.faults, seed=self.seed, gui=self.gui,
                               record=self.recording)
