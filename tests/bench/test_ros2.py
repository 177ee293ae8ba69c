"""`cogplan bench ros2` without ROS: its options, how each part's figures are shaped and judged, and its text."""

import pytest

from cogplan.bench.ros2 import (REMOTE_TARGET, ROUND_TRIP_TARGET, bench_ros2, correct, describe_ros2_bench,
                                summarize_load, summarize_remote, summarize_round_trips)
from cogplan.cli import build_parser
from cogplan.errors import BackendUnavailable


def test_its_options_and_their_defaults():
    args = build_parser().parse_args(["bench", "ros2"])
    assert (args.runs, args.clients, args.commands, args.seed_runs, args.json) == (20, 4, 25, 5, False)
    args = build_parser().parse_args(["bench", "ros2", "--runs", "3", "--seed-runs", "2", "--json"])
    assert (args.runs, args.seed_runs, args.json) == (3, 2, True)


@pytest.mark.parametrize("option, value", [("--runs", "0"), ("--clients", "-1"), ("--seed-runs", "two")])
def test_a_bad_count_is_refused_with_a_message_and_status_2(cogplan, option, value):
    status, _, err = cogplan("bench", "ros2", option, value)
    assert status == 2
    assert f"argument {option}" in err and "whole number of at least 1" in err and "Traceback" not in err


def test_a_result_is_right_when_it_succeeded_and_its_last_goals_hold():
    ok = {"success": True, "goals": [["(holding ball)"], ["(on ball sofa)"]], "final_state": ["(on ball sofa)"]}
    assert correct(ok) is None
    assert correct({**ok, "final_state": ["(holding ball)"]}) == "its goals do not hold in its final state"
    assert correct({"success": False, "error": {"kind": "busy", "message": "the node is running"}}) == "the node is running"


def test_round_trips_give_medians_in_ms_and_the_ratio_judged_against_the_target():
    trips = summarize_round_trips([0.030, 0.020, 0.040], [0.020, 0.010, 0.030], [])
    assert (trips["ros2_ms"], trips["http_ms"], trips["ratio"], trips["runs"]) == (30.0, 20.0, 1.5, 3)
    assert trips["met"] and trips["target"] == ROUND_TRIP_TARGET and trips["ros2_range_ms"] == [20.0, 40.0]
    assert not summarize_round_trips([0.031], [0.020], [])["met"]
    assert summarize_round_trips([], [0.02], [])["ratio"] is None


def test_the_load_is_met_only_when_every_command_was_answered_right():
    assert summarize_load(2, 2, [0.1, 0.2, 0.1, 0.3], [], 1.0)["met"]
    lost = summarize_load(2, 2, [0.1, 0.2, 0.1], [], 1.0)
    assert (lost["lost"], lost["answered"], lost["met"]) == (1, 3, False)
    wrong = summarize_load(2, 2, [0.1] * 4, ["client 0 'pick up the ball': it failed"], 1.0)
    assert (wrong["correct"], wrong["met"]) == (3, False)


def test_remote_performers_are_judged_on_the_median_wall_times_and_any_wrong_run_misses():
    remote = summarize_remote([2.0, 2.4, 2.2], [2.0, 1.8, 1.9], [])
    assert (remote["remote_s"], remote["local_s"], remote["ratio"]) == (2.2, 1.9, 1.16)
    assert remote["met"] and remote["target"] == REMOTE_TARGET
    assert not summarize_remote([2.2], [1.9], ["remote run 1: it failed"])["met"]
    assert not summarize_remote([3.0], [2.0], [])["met"]


def test_the_text_says_which_targets_were_missed_and_what_went_wrong():
    summary = {"round_trip": summarize_round_trips([0.05], [0.02], []),
               "load": summarize_load(1, 1, [0.1], [], 0.1),
               "remote_performers": summarize_remote([2.0], [1.0], ["local run 1: it failed"])}
    text = describe_ros2_bench(summary)
    assert "2.5× (target ≤ 1.5×, NOT met)" in text and "1/1 answered, 1 right" in text
    assert "2.0× (target ≤ 1.3×, NOT met)" in text and "wrong: local run 1: it failed" in text


def test_without_ros_2_it_says_how_to_install_it_before_starting_anything(monkeypatch):
    import cogplan.ros2.environment as environment

    monkeypatch.setattr(environment, "ros2_installed", lambda: False)
    with pytest.raises(BackendUnavailable, match=r"pip install 'cogplan\[ros2\]'"):
        bench_ros2(say=pytest.fail)
