"""cogplan bench plan and bench optimal: cogplan against the bare engines, and auto's plan lengths."""

import shutil

from paths import BENCHMARKS


def _small_benchmarks(tmp_path):
    """Blocks p01 and p04 with their rows of expected.csv: the smallest real benchmark folder."""
    folder = tmp_path / "benchmarks"
    (folder / "blocks").mkdir(parents=True)
    shutil.copy(BENCHMARKS / "blocks" / "domain.pddl", folder / "blocks")
    for name in ("p01", "p04"):
        shutil.copy(BENCHMARKS / "blocks" / f"{name}.pddl", folder / "blocks")
    rows = [line for line in (BENCHMARKS / "expected.csv").read_text().splitlines()
            if line.startswith("domain,") or line.startswith(("blocks,p01,", "blocks,p04,"))]
    (folder / "expected.csv").write_text("\n".join(rows) + "\n")
    return folder


def test_bench_plan_times_cogplan_and_the_bare_engine_on_the_same_files(cogplan, tmp_path):
    folder = _small_benchmarks(tmp_path)
    status, out, _ = cogplan("bench", "plan", "--benchmarks", str(folder), "--engine", "fast-downward", "--json",
                             timeout=300)
    assert status == 0
    blocks = [row for row in out["problems"] if row["domain"] == "blocks"]
    assert [row["problem"] for row in blocks] == ["p01", "p04"]
    for row in blocks:
        assert row["engine"] == "fast-downward" and row["cogplan_s"] > 0 and row["direct_s"] > 0
        # The same engine with the same settings on the same problem: the same plan length.
        assert row["cogplan_length"] == row["direct_length"] > 0
        assert abs(row["ratio"] - row["cogplan_s"] / row["direct_s"]) < 0.01
        assert 0 < row["validate_s"] < row["cogplan_s"]  # the validator's share of cogplan's time
    assert {row["domain"] for row in out["problems"]} >= {"household", "warehouse"}  # the domains' own problems
    assert out["median_ratio"] > 0 and out["compared"] == len([r for r in out["problems"] if r["ratio"] is not None])
    assert out["machine"]["cores"] >= 1


def test_bench_optimal_compares_auto_with_the_known_optimum(cogplan, tmp_path):
    folder = _small_benchmarks(tmp_path)
    status, out, _ = cogplan("bench", "optimal", "--benchmarks", str(folder), "--json", timeout=300)
    assert status == 0
    by_name = {(row["domain"], row["problem"]): row for row in out["problems"]}
    p04 = by_name[("blocks", "p04")]
    assert p04["optimal_length"] == 16 and p04["fd_plan_length"] == 20
    assert p04["auto_length"] == 16 and p04["proven_optimal"]
    assert out["optimal_where_known"] == out["with_known_optimum"] == 2


def test_bench_plan_refuses_an_engine_it_cannot_run_directly(cogplan):
    status, out, _ = cogplan("bench", "plan", "--engine", "tamer", "--json")
    assert status == 2 and out["error"]["kind"] == "usage"


def test_the_problems_of_a_domain_added_by_cogplan_domains_are_benchmarked(monkeypatch, tmp_path):
    from cogplan.bench.engines import benchmark_problems
    from cogplan.world.scene import domain_folders

    mine = tmp_path / "more" / "blocksworld"
    (mine / "problems").mkdir(parents=True)
    shutil.copy(BENCHMARKS / "blocks" / "domain.pddl", mine / "domain.pddl")
    shutil.copy(BENCHMARKS / "blocks" / "p01.pddl", mine / "problems" / "p01.pddl")
    monkeypatch.setenv("COGPLAN_DOMAINS", str(tmp_path / "more"))
    problems = benchmark_problems(None, domain_folders())
    added = [case for case in problems if case.domain == "blocksworld"]
    assert [(case.problem, case.domain_file, case.problem_file) for case in added] == [
        ("p01", mine / "domain.pddl", mine / "problems" / "p01.pddl")]
    assert {"household", "warehouse"} <= {case.domain for case in problems}  # and the installed ones
