"""Usage errors of the fault and trace options: a message and a usage status, before any simulation."""

from __future__ import annotations

import pytest

from cogplan.cli import main
from cogplan.errors import EXIT_STATUS


@pytest.mark.parametrize("argv, words", [
    (["run", "go to the sofa", "--inject", "slippery=1"], "unknown fault"),
    (["run", "go to the sofa", "--inject", "grasp-slip=nan"], "from 0 to 1"),
    (["run", "go to the sofa", "--backend", "symbolic", "--inject", "grasp-slip"], "needs the pybullet backend"),
    (["bench", "faults", "--inject", "grasp-slip=1.5"], "from 0 to 1"),
    (["bench", "faults", "--inject", "all=1.5"], "from 0 to 1"),
    (["bench", "faults", "--inject", "all", "--inject", "everything"], "unknown fault"),
    (["run", "go to the sofa", "--inject", "all=often"], "from 0 to 1"),
    (["bench", "language", "--inject", "grasp-slip"], "bench faults"),
    (["trace", "/nonexistent/trace.jsonl"], "does not exist"),
])
def test_bad_fault_and_trace_options_are_usage_errors(argv, words, capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path))
    assert main(argv) == EXIT_STATUS["usage"]
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err


def test_a_trace_that_cannot_be_written_is_refused_before_the_run(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_RUNS_DIR", str(tmp_path))
    blocker = tmp_path / "file"
    blocker.write_text("")
    argv = ["run", "go to the sofa", "--backend", "symbolic", "--trace", str(blocker / "t.jsonl")]
    assert main(argv) == EXIT_STATUS["usage"]
    err = capsys.readouterr().err
    assert "--trace" in err and "cannot be written" in err
    assert not list(tmp_path.glob("*.jsonl"))  # refused before anything ran or was traced
