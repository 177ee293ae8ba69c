"""`cogplan bench faults`: its commands cover the domain's skills, workers change nothing, the tables add up."""

from __future__ import annotations

import pytest

from cogplan.cli import main
from cogplan.errors import EXIT_STATUS
from cogplan.bench.faults import BENCH_COMMANDS, SEED_COMMAND, bench_faults, kinds_in_reach

QUICK = (SEED_COMMAND, "turn on the lamp and then turn it off", "go to the living room and find the blue book")
CHANCES = {"grasp-slip": 0.5, "nav-blocked": 0.5, "perception-miss": 0.5, "grasp-miss": 0.5}


def test_the_commands_use_every_skill_the_domain_declares(kitchen):
    from cogplan.session import plan_command

    used = {kitchen.domain.skill_for(action.name)
            for command in BENCH_COMMANDS for action in plan_command(command, kitchen, "pyperplan", 60).actions}
    declared = {spec.skill for spec in kitchen.domain.actions.values()}
    assert declared - used == set(), "add a command to BENCH_COMMANDS for these skills"


@pytest.mark.parametrize("skills, kinds", [
    (["navigate", "pick", "navigate", "place"],
     {"nav-blocked", "grasp-slip", "grasp-miss", "object-moved", "knocked-to-floor"}),
    (["navigate", "open", "take-out", "navigate", "place"], {"nav-blocked", "door-closed", "grasp-slip"}),
    (["navigate", "open", "close"], {"nav-blocked"}),  # nothing runs between the open and its close
    (["navigate", "take-out", "put-in", "navigate"], {"nav-blocked"}),  # the hand is empty on the drive
    (["navigate", "find"], {"nav-blocked", "perception-miss"}),
    (["switch-on"], set()),
])
def test_the_kinds_in_reach_of_a_plan_are_those_whose_moment_it_holds(skills, kinds):
    assert set(kinds_in_reach(skills)) == kinds


def _per_episode(summary: dict) -> list[dict]:
    return [{k: v for k, v in r.items() if k != "wall_s"} for r in summary["episodes_detail"]]


@pytest.mark.pybullet
@pytest.mark.slow
def test_workers_and_a_ray_cluster_give_the_episodes_one_gives_and_the_tables_add_up(kitchen):
    one = bench_faults(kitchen, CHANCES, 4, seed=3, workers=1, commands=QUICK)
    two = bench_faults(kitchen, CHANCES, 4, seed=3, workers=2, commands=QUICK)
    assert _per_episode(two) == _per_episode(one)
    # as Ray tasks on a local Ray, the scene carried in each episode: the same episodes again
    ray = bench_faults(kitchen, CHANCES, 4, seed=3, workers=2, commands=QUICK, cluster="local")
    assert _per_episode(ray) == _per_episode(one) and ray["cluster"] == "local"
    assert [r["episode"] for r in two["episodes_detail"]] == [0, 1, 2, 3]
    assert [r["command"] for r in two["episodes_detail"]] == [QUICK[0], QUICK[1], QUICK[2], QUICK[0]]
    assert two["faults_staged"], "these seeds stage at least one fault"
    for summary in (one, two):
        rows = summary["per_command"].values()
        detail = summary["episodes_detail"]
        assert sum(row["episodes"] for row in rows) == summary["episodes"] == 4
        assert sum(row["succeeded"] for row in rows) == summary["succeeded"]
        assert sum(row["retries"] for row in rows) == sum(r["retries"] for r in detail)
        assert sum(sum(row["failures"].values()) for row in rows) == 4 - summary["succeeded"]
        assert sum(row["staged"] for row in summary["per_fault"].values()) == sum(len(set(r["faults"])) for r in detail)
        assert summary["without_faults"]["episodes"] == sum(not r["faults"] for r in detail)
        for kind, row in summary["per_fault"].items():
            assert row["succeeded"] <= row["staged"] <= row["armed"]
        # The lamp is switched without a pick or a find: those kinds are not in its reach.
        assert summary["per_command"][QUICK[1]]["in_reach"] == ["nav-blocked"]


@pytest.mark.parametrize("argv", [
    ["bench", "faults", "--workers", "0"],
    ["bench", "faults", "--workers", "-1"],
    ["bench", "faults", "--workers", "two"],
    ["bench", "planning", "--workers", "2"],
    ["bench", "planning", "--cluster", "local"],
])
def test_bad_worker_counts_are_usage_errors(argv, capsys):
    assert main(argv) == EXIT_STATUS["usage"]
    err = capsys.readouterr().err
    assert argv[2] in err and "Traceback" not in err  # the option refused is named


@pytest.mark.pybullet
@pytest.mark.slow
def test_a_bowl_moved_with_an_apple_in_it_keeps_the_apple():
    from cogplan.bench.faults import episode_specs, run_episode

    # Episode 110 of the measured run: the bowl is moved to the table just before its pick.
    spec = episode_specs("kitchen", {"object-moved": 0.2, "grasp-slip": 0.3, "door-closed": 0.3,
                                     "perception-miss": 0.3, "nav-blocked": 0.2}, 111)[110]
    assert spec["command"] == "put the apple in the bowl and put the bowl on the table"
    result = run_episode(spec)
    assert result["faults"] == ["object-moved"]
    assert "moved the bowl from the counter to the table" in result["incidents"][0]
    assert result["success"], result["message"]
