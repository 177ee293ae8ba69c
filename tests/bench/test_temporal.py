"""`cogplan bench temporal`: Tamer's temporal plans for bench parallel's commands against cogplan's schedule."""

from cogplan.bench.parallel import KITCHEN_COMMANDS
from cogplan.bench.temporal import bench_temporal, describe_temporal


def test_tamer_overlaps_the_fridge_with_the_errand_and_the_figures_add_up():
    chilling = next(i for i, command in enumerate(KITCHEN_COMMANDS) if command.startswith("chill"))
    result = bench_temporal("tamer", ("kitchen-1",), timeout=60, limit=chilling + 1)
    (group,) = result["groups"]
    row = group["commands"][-1]
    assert row["command"] == KITCHEN_COMMANDS[chilling]
    temporal, schedule = row["temporal"], row["schedule"]
    assert temporal["found"] and temporal["validation"] == "VALID"
    assert temporal["makespan_s"] >= 28, "no plan is shorter than the fridge's 28 s of chilling"
    assert row["ratio"] == round(temporal["makespan_s"] / schedule["makespan_s"], 3)
    assert temporal["planning_time_s"] > 0 and schedule["planning_time_s"] > 0
    assert group["found"] == sum(r["temporal"]["found"] for r in group["commands"])
    assert "median makespan" in describe_temporal(result)


def test_an_engine_not_known_is_a_json_error_with_its_kind(cogplan):
    status, out, err = cogplan("bench", "temporal", "--engine", "nosuch", "--json")
    assert status != 0 and out["error"]["kind"] == "usage"
    assert "no temporal engine 'nosuch'" in out["error"]["message"] and "tamer" in out["error"]["message"]
