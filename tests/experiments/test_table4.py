"""Table IV's reading rules on episodes whose figures are known by construction."""

from __future__ import annotations

import numpy as np
import pytest

from app.experiments.table4 import _readings, _running_success, scores
from app.measures.intervals import Episodes


def _episodes(keys, success, seconds) -> Episodes:
    success, seconds = np.asarray(success, float), np.asarray(seconds, float)
    zeros = np.zeros(len(keys))
    return Episodes(tuple(keys), {"success": success, "operator_seconds": seconds, "spl": zeros,
                                  "interaction_rate": zeros, "help_requests": zeros, "human_steps": zeros})


KEYS = [(f"e{i}", i) for i in range(10)]


def test_success_is_pooled_over_orders_the_tail_is_each_orders_own_and_comparisons_read_at_its_success():
    # Two orders of the same ten episodes; order 1 meets them reversed.
    s0 = [0, 0, 1, 1, 1, 1, 1, 1, 1, 1]  # fails early, in its own order
    first = _episodes(KEYS, s0, [60.0] * 10)
    second = _episodes(KEYS[::-1], s0, [60.0] * 10)  # the same outcomes by position, other episodes
    grid = {"fixed-a": [_episodes(KEYS, [1] * 7 + [0] * 3, [30.0] * 10)],  # 0.7 at 0.5 min / episode
            "fixed-b": [_episodes(KEYS, [1] * 9 + [0], [90.0] * 10)]}  # 0.9 at 1.5 min / episode
    row = _readings([first, second], grid, grid, target=0.8, last=5)
    assert row["success"] == pytest.approx(0.8) and row["success_orders_lo"] == row["success_orders_hi"] == 0.8
    assert row["success_last"] == pytest.approx(1.0)  # the last five of each order all succeed
    assert row["operator_minutes_per_100"] == pytest.approx(100.0)
    # At success 0.8 the fixed frontier, linear between 50 and 150 min / 100, costs 100.
    assert row["fixed_time"] == pytest.approx(100.0) and row["fixed_ratio"] == pytest.approx(1.0)
    assert row["fixed_ratio_lo"] <= 1.0 <= row["fixed_ratio_hi"]
    assert row["meets_all"] and row["meets_last"]
    below = _readings([first, second], grid, grid, target=0.85, last=5)
    assert not below["meets_all"] and below["meets_last"]  # 0.80 < 0.85 - 0.02; 1.0 >= 0.85 - 0.03


def test_a_comparison_that_never_reaches_the_success_counts_as_more_than_its_sweep_buys():
    adaptive = [_episodes(KEYS, [1] * 10, [60.0] * 10)]
    weak = {"r": [_episodes(KEYS, [1] * 5 + [0] * 5, [10.0] * 10)]}
    row = _readings(adaptive, weak, weak, target=0.9, last=5)
    assert row["random_time"] is None and row["random_ratio"] == 0.0  # unreached: read as infinitely dear
    assert row["random_ratio_hi"] == 0.0 and row["random_diff"] == float("-inf")


def test_running_success_is_the_mean_over_orders_of_each_orders_running_mean():
    a = _episodes(KEYS, [1, 0] * 5, [0.0] * 10)
    b = _episodes(KEYS, [0, 1] * 5, [0.0] * 10)
    curve = _running_success([a, b])
    assert curve[0] == pytest.approx(0.5) and curve[1] == pytest.approx(0.5) and len(curve) == 10


def test_each_score_pairs_with_random_takeovers_driving_its_own_nav_policy():
    by_key = {s.key: s for s in scores()}
    assert all(f.agent == "nav" for f in by_key["handover"].control)
    assert all(f.agent == by_key["counterfactual"].agent for f in by_key["counterfactual"].control)
    assert all(f.agent == s.agent for s in by_key.values() for f in s.fixed)
    assert {f.gate.split("ask=")[1].split("+")[0] for f in by_key["default"].fixed} >= {"0.98", "0.5"}
    with pytest.raises(ValueError, match="unknown Table IV scores"):
        scores(("magic",))


def test_the_step_is_the_longest_horizon_that_keeps_the_target_on_deploy(tmp_path):
    import json

    from app.experiments.table4 import adaptive_gate, choose_horizon

    def write(h, success):
        (tmp_path / f"horizon-{h}").mkdir()
        (tmp_path / f"horizon-{h}" / "summary.json").write_text(json.dumps({"success": success}))

    write(1000, 0.84)
    assert choose_horizon(tmp_path)["chosen"] is None  # nothing is chosen before every run is in
    write(200, 0.885)
    write(100, 0.91)
    assert choose_horizon(tmp_path)["chosen"] == 200  # 0.885 >= 0.90 - 0.02; the longest that does
    (tmp_path / "horizon-200" / "summary.json").write_text(json.dumps({"success": 0.87}))
    assert choose_horizon(tmp_path)["chosen"] == 100
    (tmp_path / "horizon-100" / "summary.json").write_text(json.dumps({"success": 0.86}))
    assert choose_horizon(tmp_path)["chosen"] == 100  # none reaches it: the shortest
    assert adaptive_gate("handover", 0.9) == "adaptive:0.9:over=handover"
    spec = adaptive_gate("handover", 0.9, 200)
    assert spec.startswith("adaptive:0.9:over=handover:step=") and abs(float(spec.rsplit("=", 1)[1]) - 0.5 / 9) < 1e-6


def test_each_targets_start_is_the_cheapest_deploy_threshold_that_reaches_it():
    from app.experiments.table4 import adaptive_gate, build_table4, choose_starts
    from app.roles.gates import build_gate
    from app.sim.config import SimConfig

    seen = {0.1: {"success": 0.96, "operator_seconds": 90.0}, 0.3: {"success": 0.91, "operator_seconds": 50.0},
            0.5: {"success": 0.90, "operator_seconds": 40.0}, 0.7: {"success": 0.80, "operator_seconds": 20.0}}
    assert choose_starts(seen, (0.85, 0.90, 0.95)) == {0.85: 0.5, 0.90: 0.5, 0.95: 0.1}
    assert choose_starts(seen, (0.99,)) == {0.99: 0.1}  # none reaches it: the most successful
    tie = {0.2: {"success": 0.8, "operator_seconds": 30.0}, 0.4: {"success": 0.8, "operator_seconds": 20.0}}
    assert choose_starts(tie, (0.9,)) == {0.9: 0.4}
    spec = adaptive_gate("handover", 0.95, 200, start=0.1)
    assert spec.endswith(":start=0.1") and build_gate(spec, SimConfig()).start == pytest.approx(0.1)
    with pytest.raises(ValueError, match="handover score only"):
        build_table4("transfer", score_names=("default",), start="deploy", cached_only=True)
    with pytest.raises(ValueError, match="--start"):
        build_table4("transfer", start="sometimes", cached_only=True)
