"""`cogplan bench parallel`: each command run overlapped and one step at a time, makespans from the runs' clocks."""

import pytest

from cogplan.bench.parallel import HUB_COMMANDS, bench_parallel, describe_parallel


@pytest.mark.pybullet
@pytest.mark.slow
def test_the_hubs_robots_overlap_in_pybullet_and_one_at_a_time_takes_longer():
    result = bench_parallel(("hub-3",), limit=1)
    (group,) = result["groups"]
    assert group["robots"] == 3 and group["backend"] == "pybullet"
    assert [row["command"] for row in group["commands"]] == list(HUB_COMMANDS[:1])
    assert group["succeeded"] == {"parallel": 1, "sequential": 1}, group["commands"]
    (row,) = group["commands"]
    overlapped, in_turn = row["parallel"]["makespan_s"], row["sequential"]["makespan_s"]
    assert 0 < overlapped < in_turn and row["ratio"] == round(overlapped / in_turn, 3)
    assert group["median_ratio"] < 0.8, "three robots at once take well under the time of one step at a time"
    assert "median makespan ratio" in describe_parallel(result)
