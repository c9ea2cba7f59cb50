"""The online threshold's long-run bound (app.roles.online_threshold), played against
adversaries: it must hold for every sequence, and fail for a rule that does not adapt."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.roles.online_threshold import OnlineThreshold, default_step, failure_bound

LO, HI = 0.0, 1.0


@dataclass
class FixedThreshold:
    """A rule that never moves: what the bound's check must catch."""

    target: float
    start: float
    step: float
    lo: float = LO
    hi: float = HI

    def __post_init__(self) -> None:
        self.tau = self.start

    @property
    def asks_always(self) -> bool:
        return self.tau <= self.lo

    def update(self, success: bool) -> float:
        return self.tau


def worst_case(tau: float, t: int) -> bool:
    """Fails every episode it is allowed to: all those not fully helped."""
    return tau <= LO


def alternating(tau: float, t: int) -> bool:
    """Succeeds only at low thresholds and on every third episode."""
    return tau < 0.3 or t % 3 == 0


def shifted(tau: float, t: int) -> bool:
    """An easy building, then a hard one where only a much lower threshold succeeds."""
    return tau < (0.9 if t < 300 else 0.15)


def holds_bound(rule, adversary, episodes: int) -> bool:
    """Whether after every episode the failure rate is within the bound, the adversary
    seeing the threshold in force (and fully helped episodes always succeeding)."""
    failures = 0
    alpha = 1.0 - rule.target
    for t in range(1, episodes + 1):
        tau = rule.tau
        success = True if rule.asks_always else adversary(tau, t)
        failures += not success
        rule.update(success)
        if failures / t > failure_bound(rule.start, LO, rule.step, t, alpha) + 1e-12:
            return False
    return True


@pytest.mark.parametrize("adversary", [worst_case, alternating, shifted])
@pytest.mark.parametrize("target", [0.85, 0.9, 0.95])
def test_the_bound_holds_against_adversaries(adversary, target):
    start = 0.98
    rule = OnlineThreshold(target, start, default_step(start, LO, HI), LO, HI)
    assert holds_bound(rule, adversary, 2000)
    assert rule.failures / rule.episodes <= 1.0 - target + rule.bound() + 1e-12


@pytest.mark.parametrize("adversary", [worst_case, alternating, shifted])
def test_a_rule_that_does_not_adapt_breaks_the_bound(adversary):
    assert not holds_bound(FixedThreshold(0.9, 0.98, default_step(0.98, LO, HI)), adversary, 2000)


@settings(derandomize=True, max_examples=150, deadline=None)
@given(outcomes=st.lists(st.booleans(), min_size=1, max_size=400),
       target=st.floats(0.5, 0.99), start=st.floats(0.0, 1.0), step=st.floats(0.005, 0.5))
def test_the_bound_holds_for_any_sequence(outcomes, target, start, step):
    rule = OnlineThreshold(target, start, step, LO, HI)
    assert holds_bound(rule, lambda tau, t: outcomes[(t - 1) % len(outcomes)], len(outcomes))


def test_the_threshold_moves_down_on_failure_up_on_success_and_stays_below_its_top():
    rule = OnlineThreshold(0.9, 0.5, 0.1, LO, HI)
    assert math.isclose(rule.update(False), 0.5 - 0.1 * 0.9)
    assert math.isclose(rule.update(True), 0.5 - 0.09 + 0.01)
    for _ in range(1000):
        rule.update(True)
    assert rule.tau == HI


@pytest.mark.parametrize("bad", [dict(target=1.0), dict(target=0.0), dict(step=0.0), dict(lo=1.0, hi=0.0),
                                 dict(start=math.nan)])
def test_bad_settings_are_refused(bad):
    kw = dict(target=0.9, start=0.5, step=0.1, lo=LO, hi=HI) | bad
    with pytest.raises(ValueError):
        OnlineThreshold(**kw)


def test_the_default_step_gives_the_promised_slack():
    step = default_step(0.98, LO, HI)
    assert math.isclose(failure_bound(0.98, LO, step, 1000), 0.05)
