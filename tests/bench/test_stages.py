"""The benchmarks' reports: what `cogplan bench` prints is read from these."""

from __future__ import annotations

import pytest

from cogplan.bench.stages import bench_pybullet, describe_results


@pytest.mark.pybullet
def test_the_pybullet_benchmark_reports_each_command_and_the_medians(kitchen):
    result = bench_pybullet(kitchen, 1, commands=("grab the apple", "go to the kitchen"))
    assert (result["runs"], result["succeeded"]) == (2, 2)
    assert set(result["commands"]) == {"grab the apple", "go to the kitchen"}
    apple = result["commands"]["grab the apple"]
    assert (apple["runs"], apple["succeeded"]) == (1, 1) and apple["median_sim_s"] > 1.0
    assert apple["sim_to_real_ratio_physics"] > apple["sim_to_real_ratio_end_to_end"] > 0
    text = describe_results({"machine": {"cpu": "x", "cores": 2, "memory_gib": 1, "python": "3"}, "pybullet": result})
    assert "'grab the apple': 1/1 succeeded" in text and "commands: {" not in text
