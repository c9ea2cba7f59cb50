"""How a fleet is shared, apart from any robot: the allocation orders, the dealing of a plan
and the operator names (property tests with a fixed seed, so every machine draws the same)."""

from __future__ import annotations

import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st

from app.fleets.allocation import ALLOCATIONS, Asking, check_allocation, order, stuck
from app.fleets.dealing import MAX_ROBOTS, deal
from app.fleets.operator_names import DEFAULT_OPERATOR, BadOperatorName, check_operator, check_operators

asking = st.builds(Asking, robot=st.integers(1, 64), since=st.floats(0, 1e4),
                   certainty=st.none() | st.floats(0, 1), risk=st.none() | st.floats(0, 1), violation=st.booleans())


@seed(43)
@settings(max_examples=200, deadline=None)
@given(st.lists(asking, max_size=12, unique_by=lambda a: a.robot), st.sampled_from(sorted(ALLOCATIONS)))
def test_every_allocation_serves_each_asking_robot_once_in_its_own_order(robots, allocation):
    served = order(robots, allocation)
    assert sorted(a.robot for a in served) == sorted(a.robot for a in robots)
    if allocation == "oldest":
        assert [a.since for a in served] == sorted(a.since for a in robots)
    if allocation == "cur" and any(a.violation for a in robots):
        assert served[0].violation  # a robot in constraint violation goes first
    if allocation == "uncertain":
        known = [a.certainty for a in served if a.certainty is not None]
        assert known == sorted(known)
        assert all(a.certainty is not None for a in served[:len(known)])  # without a reading: after


def test_cur_puts_violation_then_uncertainty_then_risk_then_the_oldest():
    a = Asking(1, since=0.0, certainty=0.9, risk=0.1)
    b = Asking(2, since=5.0, certainty=0.2, risk=0.1)
    c = Asking(3, since=9.0, certainty=0.9, risk=0.1, violation=True)
    d = Asking(4, since=1.0, certainty=0.2, risk=0.8)
    assert [x.robot for x in order([a, b, c, d], "cur")] == [3, 4, 2, 1]
    with pytest.raises(ValueError, match="allocation must be one of"):
        check_allocation("fastest")


def test_stuck_reads_progress_over_the_window():
    assert not stuck([5.0] * 10)  # not enough steps yet
    assert stuck([5.0] * 11)
    assert not stuck([5.0] + [4.7] * 10)
    assert stuck([5.0] + [4.8] * 10)


@seed(44)
@settings(max_examples=200, deadline=None)
@given(st.integers(1, 200), st.integers(1, MAX_ROBOTS))
def test_dealing_gives_every_robot_its_share_in_plan_order(n, robots):
    plan = list(range(n))
    if robots > n:
        with pytest.raises(ValueError, match="need at least"):
            deal(plan, robots)
        return
    hands = deal(plan, robots)
    assert len(hands) == robots and all(hands) and sorted(sum(hands, [])) == plan
    assert all(h == sorted(h) for h in hands) and max(map(len, hands)) - min(map(len, hands)) <= 1


def test_operator_names():
    assert check_operator(None) == check_operator("") == DEFAULT_OPERATOR
    assert check_operator("alice.b-2") == "alice.b-2"
    for bad in ("<b>", "a" * 33, "-x", "x y", "é"):
        with pytest.raises(BadOperatorName):
            check_operator(bad)
    assert check_operators(["a", "b"]) == ("a", "b")
    with pytest.raises(BadOperatorName, match="twice"):
        check_operators(["a", "a"])
    with pytest.raises(ValueError):
        deal([1, 2], 0)
