"""The planning environment: ConfigSpace (and with it scipy) deferred until an engine's settings space is asked for."""

import json
import subprocess
import sys

SEED = "Pick up the red cup and place it on the table"


def run_fresh(code: str) -> dict:
    """What `code` prints last as JSON, run in a fresh interpreter."""
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


REAL_CONFIGSPACE = "type(sys.modules.get('ConfigSpace')).__name__ == 'module'"


def test_planning_the_seed_command_imports_neither_scipy_nor_configspace():
    found = run_fresh(f"""
import json, sys
import cogplan.planning
loaded = {{"scipy": "scipy" in sys.modules, "configspace": {REAL_CONFIGSPACE}}}
from cogplan.cli import main
main(["plan", {SEED!r}, "--json"])
print(json.dumps({{"on_import": loaded, "after": {{"scipy": "scipy" in sys.modules, "configspace": {REAL_CONFIGSPACE}}}}}))
""")
    assert found == {"on_import": {"scipy": False, "configspace": False}, "after": {"scipy": False, "configspace": False}}


def test_an_engine_still_gives_its_real_configuration_space():
    found = run_fresh(f"""
import json, sys
import cogplan.planning
from up_pyperplan.engine import EngineImpl
space = EngineImpl.get_configuration_space()
from ConfigSpace import ConfigurationSpace
print(json.dumps({{"real": {REAL_CONFIGSPACE}, "is_space": type(space) is ConfigurationSpace,
                  "isinstance": isinstance(space, sys.modules["unified_planning.engines.engine"].ConfigurationSpace),
                  "names": sorted(space.keys())}}))
""")
    assert found == {"real": True, "is_space": True, "isinstance": True, "names": ["heuristic", "search"]}


def test_a_submodule_imported_after_the_stand_in_is_the_real_packages_own():
    found = run_fresh(f"""
import json, sys
import cogplan.planning
deferred = not {REAL_CONFIGSPACE}
import ConfigSpace.api
import ConfigSpace
print(json.dumps({{"deferred": deferred, "real": {REAL_CONFIGSPACE}, "api": ConfigSpace.api is sys.modules["ConfigSpace.api"],
                  "once": ConfigSpace.api.Categorical is ConfigSpace.Categorical,
                  "spec": ConfigSpace.api.__spec__.origin.endswith("__init__.py")}}))
""")
    assert found == {"deferred": True, "real": True, "api": True, "once": True, "spec": True}
