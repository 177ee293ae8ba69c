"""Every IPC benchmark problem and every household problem, solved through cogplan's planning layer."""

from pathlib import Path

import pytest

from cogplan.planning import load_pddl_problem, solve_problem

from paths import BENCHMARKS, PROJECT_ROOT, beyond_pyperplan, benchmark_rows

ROWS = benchmark_rows()
DOMAIN_PROBLEMS = sorted(
    p for p in (PROJECT_ROOT / "domains").glob("*/problems/*.pddl")
)


def _load(row):
    folder = BENCHMARKS / row["domain"]
    return load_pddl_problem(folder / "domain.pddl", folder / f"{row['problem']}.pddl")


@pytest.mark.parametrize("row", ROWS, ids=[f"{r['domain']}-{r['problem']}" for r in ROWS])
def test_fast_downward_matches_expected_plan_length(row):
    result = solve_problem(_load(row), "fast-downward", timeout=60)
    assert result.validation == "VALID"
    assert len(result.actions) == int(row["fd_plan_length"])


# pyperplan takes 15-30 s on depot p05 on a 2-core machine: `cogplan bench plan` runs it, the suite does not.
SLOW_FOR_THE_SUITE = {("depot", "p05")}
PYPERPLAN_ROWS = [r for r in ROWS if (r["domain"], r["problem"]) not in beyond_pyperplan() | SLOW_FOR_THE_SUITE]


@pytest.mark.parametrize("row", PYPERPLAN_ROWS, ids=[f"{r['domain']}-{r['problem']}" for r in PYPERPLAN_ROWS])
def test_pyperplan_solves_and_validates_within_an_outside_limit(row):
    result = solve_problem(_load(row), "pyperplan", timeout=60)
    assert result.validation == "VALID"
    optimal = row["optimal_length"]
    if optimal != "-":
        assert len(result.actions) >= int(optimal)


@pytest.mark.parametrize("path", DOMAIN_PROBLEMS, ids=[p.stem for p in DOMAIN_PROBLEMS])
@pytest.mark.parametrize("planner", ["pyperplan", "fast-downward"])
def test_domain_problems_solve_and_validate(path: Path, planner):
    problem = load_pddl_problem(path.parent.parent / "domain.pddl", path)
    result = solve_problem(problem, planner, timeout=60)
    assert result.validation == "VALID" and result.actions


def test_domain_problems_exist():
    assert len(DOMAIN_PROBLEMS) >= 5
