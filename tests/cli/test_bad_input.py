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


# /proc takes no new files, for root too, though os.access says it may be written: only trying tells.
REFUSED_BY_TRYING = [
    (["run", "pick up the ball", "--record", "/proc/cogplan-run.gif"], "--record"),
    (["run", "pick up the ball", "--record", "/proc/cogplan-frames"], "--record"),
    (["run", "pick up the ball", "--backend", "symbolic", "--trace", "/proc/cogplan.jsonl"], "--trace"),
    (["plan", "pick up the ball", "--pddl", "/proc/cogplan-pddl"], "--pddl"),
    (["tree", "pick up the ball", "-o", "/proc/cogplan-tree.txt"], "-o/--output"),
    (["scene", "--generate", "30", "-o", "/proc/cogplan-home.toml"], "-o/--output"),
    (["scene", "--snapshot", "/proc/cogplan.png"], "--snapshot"),
    (["bench", "scale", "--plot", "/proc/cogplan-scale.png"], "--plot"),
    (["trace", "t.jsonl", "--plot", "/proc/cogplan-trace.png"], "--plot"),
    (["alfred", "import", "tasks.jsonl", "--out", "/proc/cogplan-scenes"], "--out"),
    (["alfred", "eval", "tasks.jsonl", "--output", "/proc/cogplan-results.jsonl"], "--output"),
]


@pytest.mark.parametrize("args, option", REFUSED_BY_TRYING, ids=lambda v: " ".join(v[:2]) if isinstance(v, list) else v)
def test_an_output_the_system_refuses_is_a_usage_error_before_any_work(cogplan, args, option):
    status, result, err = cogplan(*args, "--json", timeout=60)
    assert status == 2 and result["error"]["kind"] == "usage", err
    assert f"argument {option}: /proc/cogplan" in result["error"]["message"]  # refused as the line is read
    assert "cannot be written" in result["error"]["message"]


def test_trying_an_output_keeps_what_was_there_and_leaves_nothing_new(cogplan, tmp_path):
    kept = tmp_path / "kept.txt"
    kept.write_text("mine\n")
    status, _, _ = cogplan("tree", "pick up the unicorn", "-o", str(kept))  # fails after the check: unknown object
    assert status == 4 and kept.read_text() == "mine\n"
    status, _, _ = cogplan("plan", "pick up the unicorn", "--pddl", str(tmp_path / "new" / "pddl"))
    assert status == 4 and not (tmp_path / "new").exists()  # the folders made to try were removed
    status, _, err = cogplan("tree", "pick up the ball", "-o", str(tmp_path / "nowhere" / "tree.txt"))
    assert status == 2 and "its folder does not exist" in err  # tree -o makes no folders, so none is made to try


def test_generating_a_home_larger_than_can_be_planned_in_is_refused_with_the_reason(cogplan):
    status, result, _ = cogplan("scene", "--generate", "100000000", "--json", timeout=20)
    assert status == 2 and result["error"]["kind"] == "usage"
    assert "at most 10,000 objects" in result["error"]["message"] and "planning a command takes" in result["error"]["message"]


def test_generating_a_large_home_shows_progress_at_a_terminal(tmp_path):
    import subprocess

    from paths import COGPLAN

    leader, follower = os.openpty()
    try:
        done = subprocess.run([str(COGPLAN), "scene", "--generate", "2000", "-o", str(tmp_path / "home.toml")],
                              stdout=subprocess.PIPE, stderr=follower, stdin=subprocess.DEVNULL, timeout=120)
        os.close(follower)
        shown = b""
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # the terminal is closed and read to its end
                break
            if not chunk:
                break
            shown += chunk
    finally:
        os.close(leader)
    assert done.returncode == 0 and b"2000 objects" in done.stdout
    assert b"making a home of 2,000 objects" in shown and b"reading" in shown


def test_a_scene_with_a_thing_on_itself_is_malformed_not_unsolvable(cogplan, tmp_path):
    path = tmp_path / "self.toml"
    path.write_text('domain = "household"\n[rooms.kitchen]\n[furniture.table]\ntype = "surface"\nroom = "kitchen"\n'
                    '[items.a]\nnoun = "apple"\n[state]\nfacts = ["(on a a)", "(robot-at kitchen)", "(hand-empty)"]\n')
    status, result, _ = cogplan("plan", "put the apple on the table", "--scene", str(path), "--json")
    assert status == 2 and result["error"]["kind"] == "usage"
    assert str(path) in result["error"]["message"] and "(on a a) puts a on itself" in result["error"]["message"]
