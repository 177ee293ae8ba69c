"""Bad input everywhere: every subcommand, fed malformed options and files, exits non-zero with a message, never a traceback."""

import os

import pytest


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bad")
    made = {
        "empty": folder / "empty.txt",
        "binary": folder / "binary.bin",
        "huge": folder / "huge.bin",
        "missing": folder / "missing.txt",
        "folder": folder / "a-folder",
    }
    made["empty"].write_text("")
    made["binary"].write_bytes(b"\xff\xfe\x00\x01binary\x00" * 64)
    made["huge"].write_bytes(os.urandom(2_000_000))
    made["folder"].mkdir()
    made["unwritable"] = "/dev/null/out.txt"  # under a file: no one can create it, root included
    return {name: str(path) for name, path in made.items()}


BAD_FILE_CASES = [
    # (arguments with {kind} for the bad file, the bad kinds to try)
    (["solve", "{f}", "{f}"], ("empty", "binary", "huge", "missing", "folder")),
    (["scene", "--scene", "{f}"], ("empty", "binary", "huge", "missing", "folder")),
    (["parse", "pick up the ball", "--scene", "{f}"], ("empty", "binary", "missing")),
    (["plan", "pick up the ball", "--scene", "{f}"], ("binary", "missing")),
    (["run", "pick up the ball", "--backend", "symbolic", "--scene", "{f}"], ("empty", "binary", "missing")),
    (["eval-language", "{f}"], ("empty", "binary", "huge", "missing", "folder")),
    (["trace", "{f}"], ("empty", "binary", "huge", "missing", "folder")),
    (["alfred", "import", "{f}", "--out", "{out}"], ("empty", "binary", "huge", "missing", "folder")),
    (["alfred", "eval", "{f}"], ("empty", "binary", "huge", "missing")),
]

UNWRITABLE_CASES = [
    ["run", "pick up the ball", "--record", "{u}"],
    ["run", "pick up the ball", "--backend", "symbolic", "--trace", "{u}"],
    ["tree", "pick up the ball", "-o", "{u}"],
    ["plan", "pick up the ball", "--pddl", "{u}"],
    ["scene", "--snapshot", "{u}"],
    ["scene", "--generate", "30", "-o", "{u}"],
    ["bench", "scale", "--plot", "{u}"],
    ["alfred", "import", "tasks.jsonl", "--out", "{u}"],
    ["alfred", "eval", "tasks.jsonl", "--output", "{u}"],
    ["trace", "t.jsonl", "--plot", "{u}"],
]

BAD_OPTIONS = [
    ["run", "pick up the ball", "--timeout", "nan"],
    ["run", "pick up the ball", "--timeout", "inf"],
    ["run", "pick up the ball", "--timeout", "-3"],
    ["run", "pick up the ball", "--retries", "lots"],
    ["run", "pick up the ball", "--seed", "1.5"],
    ["run", "pick up the ball", "--inject", "gremlins=0.5"],
    ["run", "pick up the ball", "--inject", "grasp-slip=2"],
    ["run", "pick up the ball", "--backend", "gazebo"],
    ["run", "pick up the ball", "--backend", "symbolic", "--fail", "pick=many"],
    ["plan", "pick up the ball", "--planner", "no-such-engine"],
    ["plan", "pick up the ball", "--choose", "randomly"],
    ["tree", "pick up the ball", "--format", "jpeg"],
    ["scene", "--generate", "3"],
    ["bench", "everything"],
    ["bench", "faults", "--episodes", "0"],
    ["alfred", "eval", "tasks.jsonl", "--workers", "0"],
    ["alfred"],
    ["frobnicate"],
    ["run"],
]


def _expect_clean_failure(cogplan, args):
    status, _, err = cogplan(*args, timeout=180)  # the fixture fails on any traceback in stderr
    assert status not in (0, 1), f"{args}: exit {status}"  # 1 is the internal-error status
    assert "cogplan:" in err or "usage:" in err, f"{args}: {err!r}"  # a message, in words
    assert "internal error" not in err


@pytest.mark.parametrize("template, kinds", BAD_FILE_CASES, ids=lambda v: " ".join(v) if isinstance(v, list) else "")
def test_bad_files_are_refused_cleanly(cogplan, files, tmp_path, template, kinds):
    for kind in kinds:
        args = [a.replace("{f}", files[kind]).replace("{out}", str(tmp_path / "scenes")) for a in template]
        _expect_clean_failure(cogplan, args)


@pytest.mark.parametrize("template", UNWRITABLE_CASES, ids=lambda v: " ".join(v[:2]))
def test_unwritable_outputs_are_refused_before_any_work(cogplan, files, template):
    _expect_clean_failure(cogplan, [a.replace("{u}", files["unwritable"]) for a in template])


@pytest.mark.parametrize("args", BAD_OPTIONS, ids=lambda v: " ".join(v[:4]))
def test_malformed_options_are_usage_errors(cogplan, args):
    _expect_clean_failure(cogplan, args)
