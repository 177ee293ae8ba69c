"""`cogplan bench memory`: write and read times of the household memory, in a file of its own."""

import json

from cogplan.bench.memory import bench_memory


def test_the_memory_benchmark_times_committed_writes_and_reads_in_its_own_file(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    result = bench_memory(writes=12)
    for name in ("write_ms", "read_ms"):
        assert 0 < result[name]["p50"] <= result[name]["p95"]
    assert result["read_ms"]["p50"] < result["write_ms"]["p50"] * 10  # a read takes no transaction of its own
    assert not (tmp_path / "state").exists() and json.dumps(result)


def test_bench_memory_on_the_command_line(cogplan):
    status, result, _ = cogplan("bench", "memory", "--writes", "5", "--json")
    assert status == 0 and result["machine"]["cores"] and result["write_ms"]["p50"] > 0
