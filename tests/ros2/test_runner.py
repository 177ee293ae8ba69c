"""The node's runner without ROS: commands one at a time over a LiveSession, the queue and busy, cancel, reset and
stop, and the feedback each job gets. Skills are slowed down so that a command can be caught running."""

import threading
import time
from dataclasses import dataclass

import pytest

from cogplan.backends.symbolic import SymbolicBackend
from cogplan.errors import BackendUnavailable
from cogplan.ros2.contract import Command, read_command
from cogplan.ros2.runner import CommandRunner, Hooks
from cogplan.session import LiveSession, RunConfig

SEED = "Pick up the red cup and place it on the table"


class SlowSkill:
    """A symbolic skill that takes `seconds` of wall time."""

    def __init__(self, skill, seconds: float) -> None:
        self.skill, self.until = skill, time.monotonic() + seconds
        self.feedback, self.cannot = "slowly", None

    def step(self):
        time.sleep(0.01)
        if time.monotonic() < self.until:
            from cogplan.backends import SkillStatus

            return SkillStatus.RUNNING
        status = self.skill.step()
        self.feedback = self.skill.feedback
        return status

    def cancel(self) -> None:
        self.skill.cancel()


@dataclass
class SlowSymbolic:
    """A BackendMaker: the symbolic backend, each action taking `seconds`."""

    seconds: float = 0.3
    name: str = "slow-symbolic"

    def __call__(self, scene):
        backend = SymbolicBackend(scene)
        start = backend.start
        backend.start = lambda action: SlowSkill(start(action), self.seconds)
        return backend


class Outlet:
    """What the runner publishes, kept."""

    def __init__(self) -> None:
        self.results, self.events, self.trees, self.states, self.frames = [], [], [], [], []

    def result(self, payload):
        self.results.append(payload)

    def feedback(self, payload):
        self.events.append(payload)

    def tree(self, payload):
        self.trees.append(payload)

    def state(self, payload):
        self.states.append(payload)

    def frame(self, jpeg, t):
        self.frames.append(t)


@pytest.fixture
def make_runner(kitchen):
    made = []

    def make(queue_limit=10, seconds=0.3, hooks=None):
        live = LiveSession(RunConfig(backend="symbolic", keep_records=False), kitchen, front_end="test",
                           make_backend=SlowSymbolic(seconds))
        outlet = Outlet()
        runner = CommandRunner(live, outlet, queue_limit, hooks)
        runner.start()
        made.append(runner)
        return runner, outlet

    yield make
    for runner in made:
        runner.stop()
        runner.live.close()


def wait_running(runner):
    deadline = time.monotonic() + 30
    while runner.running is None:
        assert time.monotonic() < deadline, "the command never started"
        time.sleep(0.01)


def test_a_job_gets_its_result_and_its_feedback_in_order_with_its_id(make_runner):
    runner, outlet = make_runner(seconds=0.0)
    job = runner.submit(Command("one", SEED))
    assert job.done.wait(60) and job.success
    assert outlet.results[-1]["id"] == "one" and outlet.results[-1]["success"]
    events = [f for f in outlet.events if f["id"] == "one"]
    assert [f["seq"] for f in events] == list(range(len(events)))
    assert events[0]["kind"] == "run_start" and events[-1]["kind"] == "run_end"
    assert outlet.trees and all(tree["id"] == "one" for tree in outlet.trees)
    assert outlet.states and "(on red_cup table)" in outlet.states[-1]["state"]
    assert outlet.results[-1]["backend"] == "slow-symbolic"


def test_with_no_queue_a_command_sent_while_one_runs_is_busy(make_runner):
    runner, outlet = make_runner(queue_limit=0)
    first = runner.submit(Command("first", SEED))
    wait_running(runner)
    second = runner.submit(Command("second", "pick up the ball"))
    assert second.done.is_set() and second.result["error"]["kind"] == "busy"
    assert "running 'Pick up the red cup" in second.result["error"]["message"]
    assert first.done.wait(60) and first.success


def test_cancel_stops_the_running_command_and_drops_those_waiting(make_runner):
    runner, outlet = make_runner(queue_limit=1, seconds=0.5)
    first = runner.submit(Command("first", SEED))
    wait_running(runner)
    waiting = runner.submit(Command("waiting", "pick up the ball"))
    refused = runner.submit(Command("refused", "pick up the ball"))
    assert refused.result["error"]["kind"] == "busy" and not waiting.done.is_set()
    assert runner.cancel() == f"stopped {SEED!r}; dropped 1 waiting"
    assert waiting.done.is_set() and waiting.result["error"]["kind"] == "interrupted"
    assert first.done.wait(10) and first.result["error"]["kind"] == "interrupted"
    assert runner.cancel() is None


def test_reset_is_refused_while_a_command_runs_and_done_between_commands(make_runner):
    runner, outlet = make_runner(seconds=0.2)
    job = runner.submit(Command("move", "put the red cup on the table"))
    wait_running(runner)
    refused, why = runner.reset()
    assert not refused and "cancel it first" in why
    assert job.done.wait(60) and job.success
    assert "(on red_cup table)" in outlet.states[-1]["state"]
    done, message = runner.reset()
    assert done and message.startswith("back to the scene's start")
    assert "(on red_cup counter)" in outlet.states[-1]["state"]


def test_stop_publishes_the_running_commands_result_and_answers_those_waiting(make_runner):
    runner, outlet = make_runner(seconds=0.5)
    first = runner.submit(Command("first", SEED))
    wait_running(runner)
    waiting = runner.submit(Command("waiting", "pick up the ball"))
    assert runner.stop(timeout=10)
    assert first.result["error"]["kind"] == "interrupted" and waiting.result["error"]["kind"] == "interrupted"
    late = runner.submit(Command("late", "pick up the ball"))
    assert late.result["error"]["kind"] == "interrupted" and "shutting down" in late.result["error"]["message"]


def test_what_a_command_waits_for_is_said_and_its_failure_answered(make_runner):
    said = []

    def prepare(job, say):
        say("waiting for performer 'arm' (no heartbeat yet)", {"performer": "arm"})
        said.append(job.id)
        return BackendUnavailable("performer 'arm' is not up")

    runner, outlet = make_runner(hooks=Hooks(prepare=prepare))
    job = runner.submit(Command("needs-arm", "pick up the ball"))
    assert job.done.wait(10) and job.result["error"]["kind"] == "backend_unavailable"
    waiting = [f for f in outlet.events if f["id"] == "needs-arm"]
    assert [(f["kind"], f["seq"]) for f in waiting] == [("waiting", 0)] and said == ["needs-arm"]


def test_a_refused_message_is_answered_at_once(make_runner):
    runner, outlet = make_runner()
    payload = runner.refuse(read_command("   "))
    assert payload["id"] == "   " and payload["error"]["kind"] == "unparseable" and outlet.results == [payload]
