"""`cogplan shell`: commands in one session share the world, the backend and what was said."""

import json
import os
import subprocess

import pytest

from paths import COGPLAN

from cogplan.backends import SkillStatus
from cogplan.backends.symbolic import SymbolicBackend, SymbolicSkill
from cogplan.session import RunConfig, RunInterrupted, Session


def shell(tmp_path, lines, *args, timeout=240):
    """Pipe `lines` into the console script; returns (exit status, JSON objects printed, stderr)."""
    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path / "runs")}
    done = subprocess.run([str(COGPLAN), "shell", *args], input="".join(f"{line}\n" for line in lines),
                          capture_output=True, text=True, timeout=timeout, env=env)
    assert "Traceback" not in done.stderr, done.stderr
    results = [json.loads(line) for line in done.stdout.splitlines()] if "--json" in args else done.stdout
    return done.returncode, results, done.stderr


def test_it_in_the_second_command_is_what_the_first_picked_up(tmp_path):
    status, results, _ = shell(tmp_path, ["pick up the red cup", "put it on the table"], "--backend", "symbolic", "--json")
    assert status == 0
    assert [r["command"] for r in results] == ["pick up the red cup", "put it on the table"]
    first, second = results
    assert first["success"] and "(holding red_cup)" in first["final_state"]
    assert second["success"] and "(on red_cup table)" in second["final_state"]
    assert second["plan"] == ["(navigate counter table)", "(place red_cup table)"]  # from where the first left the robot
    assert set(first) >= {"goals", "plan", "final_state", "replans", "plans", "backend", "ticks", "record"}
    assert len(list((tmp_path / "runs").glob("*.json"))) == 2  # every command is recorded


def test_a_line_in_error_prints_its_error_and_the_session_goes_on(tmp_path):
    lines = ["pick up the cup", "pick up the unicorn", "put the red cup on the table"]
    status, results, stderr = shell(tmp_path, lines, "--backend", "symbolic", "--json")
    assert status == 0
    assert [r["error"]["kind"] if r["error"] else None for r in results] == ["ambiguous_reference", "unknown_object", None]
    assert "(on red_cup counter)" in results[0]["final_state"]  # the state now, though nothing ran
    assert "(on red_cup table)" in results[2]["final_state"]


def test_meta_commands_show_the_state_and_the_plan_and_reset(tmp_path):
    lines = [":help", "pick up the ball", ":plan", ":state", ":tree", ":reset", ":state", ":nonsense"]
    status, results, _ = shell(tmp_path, lines, "--backend", "symbolic", "--json")
    assert status == 0
    help_, picked, plan, state, tree, reset, after, wrong = results
    assert set(help_["commands"]) >= {":state", ":plan", ":tree", ":reset", ":help", ":quit"}
    assert plan["plans"] == picked["plans"] and plan["executed"] == picked["plan"]
    assert "(holding ball)" in state["state"] and "(cuts knife)" not in state["state"]  # static facts left out
    assert "(pick ball sofa)" in tree["tree"] and "✓" in tree["tree"]
    assert reset["reset"] and "(on ball sofa)" in after["state"]
    assert wrong["error"]["kind"] == "usage"


def test_text_mode_prints_the_account_of_each_command(tmp_path):
    status, out, _ = shell(tmp_path, ["pick up the red cup", "put it on the table", ":quit", "go to the sofa"],
                           "--backend", "symbolic", "--quiet")
    assert status == 0
    assert "Done: 'pick up the red cup'" in out and "Now true: (on red_cup table)." in out
    assert "go to the sofa" not in out  # nothing after :quit runs


@pytest.fixture
def session(kitchen):
    made = Session(RunConfig(backend="symbolic", timeout=30), kitchen)
    yield made
    made.close()


def test_a_pronoun_reaches_back_to_the_command_before(session):
    assert session.run("find the ball").report.success
    outcome = session.run("pick it up")  # nothing is held: only the last command's mention says what "it" is
    assert outcome.understanding.goals.as_strings() == [["(holding ball)"]]
    assert outcome.report.success


def test_that_one_and_it_keep_pointing_back_past_a_command_that_names_only_a_place(session):
    session.run("find the blue book")
    assert session.run("pick up that one").understanding.goals.as_strings() == [["(holding blue_book)"]]
    session.run("go to the kitchen")
    outcome = session.run("bring it to me")
    assert outcome.understanding.goals.as_strings() == [["(delivered blue_book)"]] and outcome.report.success


def test_leaving_things_as_found_means_as_at_the_start_of_the_command(session):
    session.run("open the fridge")
    outcome = session.run("put the apple on the table")
    assert outcome.report.success and outcome.report.tidied == []
    assert session.state.holds_all([*outcome.understanding.goals.final]) and "(open fridge)" in session.state.sorted_strings()
    session.reset()
    outcome = session.run("put the apple on the table")
    assert outcome.report.tidied == ["(not (open fridge))"]


class _InterruptingSkill(SymbolicSkill):
    """A skill during which Ctrl-C is pressed: it runs one tick, then the interrupt comes."""

    def step(self):
        if self.feedback:
            raise KeyboardInterrupt
        self.feedback = "on its way"
        return SkillStatus.RUNNING

    def cancel(self) -> None:
        self.backend.cancelled.append(str(self.action))
        super().cancel()


class _InterruptedOnce(SymbolicBackend):
    """A symbolic world whose first skill is interrupted."""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.cancelled: list[str] = []

    def start(self, action):
        if not self.cancelled:
            return _InterruptingSkill(self, action, self.ticks_per_action, False)
        return super().start(action)


def test_ctrl_c_stops_the_running_command_and_not_the_session(kitchen):
    session = Session(RunConfig(backend="symbolic"), kitchen, backend=_InterruptedOnce(kitchen))
    with pytest.raises(RunInterrupted) as interrupted:  # Ctrl-C: the command stops, its result kept
        session.run("pick up the red cup")
    stopped = interrupted.value.result
    assert stopped.report.error.kind == "interrupted" and not stopped.report.success
    assert session.backend.cancelled == ["(navigate kitchen counter)"]  # the tree was stopped: its skill cancelled
    assert session.run("pick up the red cup").report.success


@pytest.mark.pybullet
def test_the_same_session_on_the_physics(tmp_path):
    status, results, _ = shell(tmp_path, ["pick up the red cup", "put it on the table"], "--backend", "pybullet", "--json")
    assert status == 0
    assert [r["success"] for r in results] == [True, True]
    assert results[1]["backend"] == "pybullet" and "(on red_cup table)" in results[1]["final_state"]
    assert results[1]["sim_time_s"] > 0  # this command's simulated time, not the session's


def test_the_session_benchmark_times_every_example_command(kitchen):
    from cogplan.bench.stages import bench_shell
    from cogplan.examples import SEED_COMMANDS

    result = bench_shell(kitchen, repeats=1)
    assert set(result["median_ms"]) == set(SEED_COMMANDS)
    assert all(ms >= 0 for ms in result["median_ms"].values())


@pytest.mark.pybullet
def test_ctrl_c_in_the_shell_process_stops_the_command_on_the_physics(tmp_path):
    import signal

    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path / "runs")}
    proc = subprocess.Popen([str(COGPLAN), "shell", "--backend", "pybullet"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    proc.stdin.write("put the apple on the table\npick up the red cup\n")
    proc.stdin.close()
    out = []
    for line in proc.stdout:  # the first line of feedback: the robot is on its way
        out.append(line)
        if line.startswith("   …") and sum(l.startswith("   …") for l in out) == 1:
            proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=240) == 0
    text = "".join(out)
    assert "Not done: 'put the apple on the table'" in text and "stopped 'put the apple on the table'" in text
    assert "Done: 'pick up the red cup'" in text  # the session went on
    assert "Traceback" not in proc.stderr.read()


def test_at_a_terminal_it_prompts_asks_and_keeps_a_history(tmp_path):
    import pty
    import select
    import time

    env = {**os.environ, "COGPLAN_RUNS_DIR": str(tmp_path / "runs"), "XDG_STATE_HOME": str(tmp_path / "state"),
           "TERM": "dumb"}
    pid, fd = pty.fork()
    if pid == 0:  # the child: the shell on the pseudo-terminal
        os.execve(str(COGPLAN), [str(COGPLAN), "shell", "--backend", "symbolic", "--quiet"], env)

    unread = [b""]  # what the terminal showed after the last marker waited for

    def until(marker: str, within: float = 120) -> str:
        seen, deadline = unread[0], time.monotonic() + within
        while marker.encode() not in seen and time.monotonic() < deadline:
            if select.select([fd], [], [], 0.2)[0]:
                seen += os.read(fd, 4096)
        assert marker.encode() in seen, f"waited {within} s for {marker!r}; the terminal showed {seen!r}"
        end = seen.index(marker.encode()) + len(marker.encode())
        unread[0] = seen[end:]
        return seen[:end].decode(errors="replace")

    assert "cogplan> " in until("cogplan> ")
    os.write(fd, b"pick up the cup\r")
    assert "1) red_cup on the counter" in until("choose 1-2: ")  # a person is there to ask
    os.write(fd, b"1\r")
    assert "Now true: (holding red_cup)." in until("cogplan> ")
    os.write(fd, b":plan\r")
    assert "stage 1: (holding red_cup)" in until("stage 1: (holding red_cup)")
    until("cogplan> ")  # Ctrl-D at the prompt, once readline reads keys
    os.write(fd, b"\x04")  # Ctrl-D ends it
    deadline = time.monotonic() + 60
    while (done := os.waitpid(pid, os.WNOHANG))[0] == 0 and time.monotonic() < deadline:
        time.sleep(0.1)
    if done[0] == 0:
        os.kill(pid, 9)
        raise AssertionError("the shell did not end at Ctrl-D")
    status = done[1]
    os.close(fd)
    assert os.waitstatus_to_exitcode(status) == 0
    assert (tmp_path / "state" / "cogplan" / "history").read_text().split() == ["pick", "up", "the", "cup", ":plan"]


def test_ctrl_c_at_the_prompt_drops_the_line_and_the_session_goes_on(monkeypatch, capsys):
    # At a terminal Ctrl-C reaches input() as KeyboardInterrupt; a pseudo-terminal cannot time
    # it reliably against readline, so the prompt's reader is given one here.
    from cogplan.cli import prompt

    typed = iter([KeyboardInterrupt, "pick up the ball", EOFError])

    def read_line(prompt):
        line = next(typed)
        if isinstance(line, type) and issubclass(line, BaseException):
            raise line
        return line

    monkeypatch.setattr(prompt, "read_line", read_line)
    monkeypatch.setattr(prompt, "start_history", lambda: None)
    monkeypatch.setattr(prompt, "save_history", lambda history: None)
    assert list(prompt.prompted_lines()) == ["pick up the ball"]



def test_an_empty_line_typed_at_the_prompt_is_an_empty_command_and_a_script_s_blank_lines_separate(monkeypatch):
    import io
    import sys

    from cogplan.cli import prompt
    from cogplan.cli.shell import interact

    monkeypatch.setattr(sys, "stdin", type("Tty", (io.StringIO,), {"isatty": lambda self: True})())
    monkeypatch.setattr(prompt, "prompted_lines", lambda: iter(["", "   ", "pick up the ball", ":quit"]))
    terminal, lines = prompt.command_lines(None)
    assert terminal and list(lines) == ["", "", "pick up the ball"]
    out = io.StringIO()
    session = Session(RunConfig(backend="symbolic", keep_records=False))
    try:
        assert interact(session, out, json_mode=True) == 0
    finally:
        session.close()
    answers = [json.loads(line) for line in out.getvalue().splitlines()]
    assert [a["error"]["kind"] if a["error"] else None for a in answers] == ["unparseable", "unparseable", None]
    _, scripted = prompt.command_lines(["", "  ", "# a comment", "pick up the ball"])
    assert list(scripted) == ["pick up the ball"]
