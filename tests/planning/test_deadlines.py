"""Time limits: a search stopped at its limit, by the alarm in the main thread and in any other."""

import pytest

from cogplan.errors import PlanningTimeout
from cogplan.planning import load_pddl_problem, solve_problem

from paths import BENCHMARKS


def test_time_limit_holds_for_an_engine_without_one():
    problem = load_pddl_problem(BENCHMARKS / "depot" / "domain.pddl", BENCHMARKS / "depot" / "p04.pddl")
    with pytest.raises(PlanningTimeout):
        solve_problem(problem, "pyperplan", timeout=2)


def test_the_deadline_lands_even_when_the_alarm_first_strikes_inside_a_callback(capsys):
    import time
    import weakref

    from cogplan.planning import deadline

    class Thing:
        pass

    started = time.monotonic()
    with pytest.raises(PlanningTimeout):
        with deadline(0.2):
            refs = []
            while time.monotonic() - started < 30:  # work whose callbacks swallow an exception raised in them
                thing = Thing()
                refs.append(weakref.ref(thing, lambda ref: sum(range(500))))
                del thing
                refs = refs[-100:]
    assert time.monotonic() - started < 10
    assert "OutOfTime" not in capsys.readouterr().err  # swallowed ones are not reported as errors


def test_the_deadline_holds_in_a_thread_other_than_the_main_one():
    import threading
    import time

    from cogplan.planning import deadline

    outcome = {}

    def search_forever() -> None:
        started = time.monotonic()
        try:
            with deadline(0.2):
                while time.monotonic() - started < 30:
                    sum(range(1000))
        except PlanningTimeout:
            outcome["stopped_after"] = time.monotonic() - started
        with deadline(5):  # a block that ends in time raises nothing, then or later
            sum(range(1000))
        time.sleep(0.3)
        outcome["after"] = "fine"

    worker = threading.Thread(target=search_forever)
    worker.start()
    worker.join(timeout=30)
    assert 0.15 < outcome["stopped_after"] < 5 and outcome["after"] == "fine"
