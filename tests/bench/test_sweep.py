"""`cogplan bench faults --sweep`: the rates read and checked, every rate run with recovery and without, and the plot."""

import pytest

from cogplan.bench.sweep import parse_rates


def test_rates_are_read_sorted_and_checked():
    assert parse_rates("0.3,0.1,0.2") == (0.1, 0.2, 0.3)
    for bad, says in (("0.1,x", "each rate must be a number from 0 to 1"), ("1.5", "from 0 to 1"),
                      ("nan", "from 0 to 1"), ("0.1,0.1", "a rate is given twice"), ("", "from 0 to 1")):
        with pytest.raises(ValueError, match=says):
            parse_rates(bad)


@pytest.mark.pybullet
@pytest.mark.slow
def test_a_sweep_runs_each_rate_both_ways_and_draws_them(cogplan, tmp_path):
    """At rate 0 nothing is staged, so every episode succeeds either way; at rate 1 every fault in reach is staged."""
    plot = tmp_path / "sweep.png"
    status, out, _ = cogplan("bench", "faults", "--sweep", "1,0", "--episodes", "2", "--workers", "1",
                             "--plot", str(plot), "--json", timeout=600)
    assert status == 0 and out["success"] is True
    assert [point["rate"] for point in out["sweep"]] == [0.0, 1.0]
    calm, stormy = out["sweep"]
    assert calm["success_recovery"] == 1.0 and calm["success_no_recovery"] == 1.0
    assert set(stormy["inject"].values()) == {1.0} and len(stormy["inject"]) == 7
    assert stormy["success_no_recovery"] < 1.0  # one attempt per step does not survive every fault
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out["plot"] == str(plot)


@pytest.mark.parametrize("args, says", [
    (["--plot", "x.png"], "--plot draws a sweep: give --sweep too"),
    (["--sweep", "0.1,often"], "each rate must be a number from 0 to 1"),
    (["--sweep", "--no-recovery"], "not allowed with argument --sweep"),
])
def test_a_sweep_asked_wrongly_is_a_usage_error(cogplan, args, says):
    status, _, err = cogplan("bench", "faults", *args)
    assert status == 2 and says in err
