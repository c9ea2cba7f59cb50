"""``adaptive:TARGET`` headless: streams played in order, the threshold in force in every
row, moved by the online rule after each outcome, and the same CSV however it is spread."""

from __future__ import annotations

import csv
import math
import subprocess
import sys

import pytest

from app.roles.gates import build_gate
from app.sim.config import SimConfig
from policies.gate.adaptive import AdaptiveGate


def _run(tmp_path, name: str, *extra: str) -> list[dict]:
    out = tmp_path / name
    done = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate",
                           "adaptive:0.9:step=0.2", "--episodes", "6", "--seed", "1", "--max-steps", "40",
                           "--out", str(out), *extra], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    with open(out / "episodes.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.slow
def test_streams_play_in_order_with_the_threshold_of_the_rule(tmp_path):
    rows = _run(tmp_path, "a", "--streams", "2")
    assert len(rows) == 6 and all(r["gate"].startswith("adaptive:0.9") for r in rows)
    for stream in (rows[:3], rows[3:]):  # consecutive episodes, each stream from the start
        tau = 0.98
        for r in stream:
            assert math.isclose(float(r["threshold"]), tau, abs_tol=1e-6)
            tau = min(tau + 0.2 * (0.1 - (r["success"] != "True")), 1.0)
    again = _run(tmp_path, "b", "--streams", "2", "--workers", "2", "--batch-size", "1")
    assert again == rows


@pytest.mark.slow
def test_orders_play_every_episode_once_per_order_each_order_one_stream_from_the_start(tmp_path):
    rows = _run(tmp_path, "orders", "--orders", "3", "--episodes", "4")
    assert len(rows) == 12 and [r["stream"] for r in rows] == [str(k) for k in range(3) for _ in range(4)]
    orders = [[(r["episode_id"], r["seed"]) for r in rows[4 * k: 4 * k + 4]] for k in range(3)]
    assert all(sorted(o) == sorted(orders[0]) for o in orders)  # the same episodes, with the same seeds
    assert len({tuple(o) for o in orders}) == 3  # in three orders
    for k in range(3):
        tau = 0.98
        for r in rows[4 * k: 4 * k + 4]:
            assert math.isclose(float(r["threshold"]), tau, abs_tol=1e-6) and r["target"] == "0.9"
            tau = min(tau + 0.2 * (0.1 - (r["success"] != "True")), 1.0)
    # an episode's outcome at the same threshold is the same in every order it meets it
    first = {(r["episode_id"], r["seed"], r["threshold"]): r["success"] for r in rows}
    assert all(first[(r["episode_id"], r["seed"], r["threshold"])] == r["success"] for r in rows)
    assert _run(tmp_path, "orders2", "--orders", "3", "--episodes", "4", "--workers", "2") == rows


@pytest.mark.slow
def test_one_stream_is_the_default_and_a_fixed_gate_writes_no_threshold_column(tmp_path):
    rows = _run(tmp_path, "one")
    assert float(rows[0]["threshold"]) == pytest.approx(0.98) and len({r["threshold"] for r in rows}) > 1
    done = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--agent", "nav", "--gate",
                           "never", "--episodes", "2", "--max-steps", "20", "--out", str(tmp_path / "fixed")],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "threshold" not in (tmp_path / "fixed" / "episodes.csv").read_text().splitlines()[0]


@pytest.mark.parametrize("spec, message", [("adaptive", "needs a success target"), ("adaptive:high", "a number"),
                                           ("adaptive:0.9:over=magic", "over= must be one of"),
                                           ("adaptive:0.9:speed=2", "unknown option"),
                                           ("adaptive:1.5", "between 0 and 1")])
def test_bad_specs_say_what_is_wrong(spec, message):
    with pytest.raises(ValueError, match=message):
        build_gate(spec, SimConfig())


def test_each_score_starts_at_its_calibration_and_asks_always_at_the_foot():
    for spec, start in (("adaptive:0.9", 0.98), ("adaptive:0.9:over=handover", 0.5)):
        gate = build_gate(spec, SimConfig())
        assert isinstance(gate, AdaptiveGate) and gate.control.tau == pytest.approx(start)
    cf = build_gate("adaptive:0.9:over=counterfactual", SimConfig())
    assert cf.control.lo < cf.control.tau < cf.control.hi
    gate = build_gate("adaptive:0.9:start=0", SimConfig())
    assert gate.control.asks_always
