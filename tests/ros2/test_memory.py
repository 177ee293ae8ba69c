"""The node's runner shares the household memory: a habit told to one node is used by the node started after it."""

from cogplan.ros2.contract import Command
from cogplan.ros2.runner import CommandRunner
from cogplan.session import LiveSession, RunConfig


class Results:
    """The runner's outlet, keeping the results and dropping the rest."""

    def __init__(self) -> None:
        self.results = []

    def result(self, payload):
        self.results.append(payload)

    def feedback(self, payload):
        pass

    tree = state = feedback

    def frame(self, jpeg, t):
        pass


def node_run(kitchen, memory, command: str) -> dict:
    live = LiveSession(RunConfig(backend="symbolic", keep_records=False, memory=str(memory)), kitchen, front_end="ros2")
    runner = CommandRunner(live, Results(), 10)
    runner.start()
    try:
        job = runner.submit(Command("one", command))
        assert job.done.wait(60)
        return job.result
    finally:
        runner.stop()
        live.close()


def test_a_habit_told_to_one_node_is_used_by_the_next(kitchen, tmp_path):
    memory = tmp_path / "memory.sqlite3"
    told = node_run(kitchen, memory, "we keep the cups on the sofa")
    assert told["success"] and told["answer"]["text"] == "noted: cups go on sofa"
    put = node_run(kitchen, memory, "put the red cup away")
    assert put["success"] and put["goals"] == [["(on red_cup sofa)"]] and "(on red_cup sofa)" in put["final_state"]
