"""Shared fixtures: the real kitchen scene, and the installed console script."""

import json
import os
import subprocess

import pytest

from paths import COGPLAN

from cogplan.world import load_scene


# No run reads or writes a household memory unless its test names one (`--memory PATH`, `RunConfig(memory=…)`),
# so no test touches the user's memory nor depends on what an earlier one told. Set for the whole process, not
# in a fixture: a module's server or node, started before any test's own fixtures, must run without one too.
os.environ["COGPLAN_MEMORY"] = "off"


@pytest.fixture(autouse=True)
def runs_kept_apart(tmp_path, monkeypatch):
    """Every run a test makes is recorded in the test's own folder, never among the user's runs."""
    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path / "runs"))


@pytest.fixture(scope="session")
def kitchen():
    return load_scene("kitchen")


@pytest.fixture
def cogplan(tmp_path):
    """Run the installed console script; returns (exit status, parsed JSON or stdout text, stderr)."""
    runs = tmp_path / "runs"

    def run(*args, timeout=120):
        env = {**os.environ, "COGPLAN_RUNS_DIR": str(runs)}
        done = subprocess.run([str(COGPLAN), *args], capture_output=True, text=True, timeout=timeout,
                              stdin=subprocess.DEVNULL, env=env)
        assert "Traceback" not in done.stderr, done.stderr
        out = done.stdout
        if "--json" in args:
            assert out.count("\n") == 1, f"--json prints one line of JSON, got: {out!r}"
            out = json.loads(out)
        return done.returncode, out, done.stderr

    run.runs = runs
    return run
