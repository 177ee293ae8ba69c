"""`--inject` read into chances: single kinds, `all` at the default rates or at one rate, later specs overriding."""

import pytest

from cogplan.backends.options import backend_options
from cogplan.backends.pybullet.fault_kinds import DEFAULT_RATES, FAULT_KINDS, default_rates_text, parse_injections
from cogplan.errors import UsageError


def test_all_arms_every_kind_at_its_default_rate():
    chances = parse_injections(["all"])
    assert set(chances) == set(FAULT_KINDS) == set(DEFAULT_RATES)
    assert chances == DEFAULT_RATES and all(0 < rate < 1 for rate in chances.values())


def test_all_with_a_rate_arms_every_kind_at_it():
    assert parse_injections(["all=0.25"]) == dict.fromkeys(FAULT_KINDS, 0.25)


@pytest.mark.parametrize("specs, slip, miss", [
    (["all", "grasp-slip=0.5"], 0.5, DEFAULT_RATES["grasp-miss"]),
    (["grasp-slip=0.5", "all"], DEFAULT_RATES["grasp-slip"], DEFAULT_RATES["grasp-miss"]),  # later wins
    (["all=0.1", "grasp-miss"], 0.1, 1.0),
    (["all", "all=0.4", "grasp-slip=0"], 0.0, 0.4),
])
def test_later_specs_override_earlier_ones(specs, slip, miss):
    chances = parse_injections(specs)
    assert set(chances) == set(FAULT_KINDS)
    assert chances["grasp-slip"] == slip and chances["grasp-miss"] == miss


@pytest.mark.parametrize("bad", [["all=2"], ["all=-0.1"], ["all=nan"], ["all=x"], ["all="], ["every"],
                                 ["all", "grasp-slip=1.5"]])
def test_bad_specs_say_what_is_wrong(bad):
    with pytest.raises(ValueError, match="from 0 to 1|unknown fault .* or all"):
        parse_injections(bad)


def test_the_help_text_lists_every_default_rate():
    text = default_rates_text()
    assert all(f"{name}={DEFAULT_RATES[name]:g}" in text for name in FAULT_KINDS)


def test_a_run_asked_for_all_gets_every_kind_in_its_backend_options():
    options = backend_options("pybullet", inject=["all", "door-closed=0.9"])
    assert options["faults"] == {**DEFAULT_RATES, "door-closed": 0.9}
    with pytest.raises(UsageError, match="from 0 to 1"):
        backend_options("pybullet", inject=["all=3"])
