"""``askhelp table1`` end to end on one episode per run: the files it writes, the matched
comparison over several draws, the λ_h sweep's rows and its comparison with random help
at each learned gate's rate, and the cache that lets the committed table rebuild without
rerunning anything."""

from __future__ import annotations

import csv
import json
import math
import shutil
import statistics

import numpy as np
import pytest
from scipy import stats

from app.experiments.table1 import (
    COMPARE_RATE,
    LAMBDAS,
    MATCHED_DRAWS,
    PAPER,
    SWEEP_LAMBDAS,
    TABLE_FIELDS,
    Row,
    build_table1,
    monotonic_rates,
    signed,
)
from app.experiments.table1_comparisons import comparison_row
from app.measures.intervals import Interval
from policies.gate.checkpoint import default_gate_path

ALL_LAMBDAS = LAMBDAS + tuple(lam for lam in SWEEP_LAMBDAS if default_gate_path(lam).exists())
EPISODES = 1
"""Episodes per run: the table makes about fifty runs (the sweep's comparison most of them), and
what is checked is how they are put together, not their values."""


@pytest.fixture(scope="module")
def tiny_table(tmp_path_factory, repo_root):
    out = tmp_path_factory.mktemp("table1")
    # The train-split thresholds are keyed by the nav and novelty checkpoints; reusing the
    # committed file skips their 40-episode calibration, which a changed key would redo.
    shutil.copy(repo_root / "results" / "thresholds.json", out / "thresholds.json")
    result = build_table1("val", episodes=EPISODES, seed=0, workers=1, out=out, sweeps=True)
    return out, result


@pytest.mark.slow
def test_table_rows_and_files(tiny_table):
    out, result = tiny_table
    with (out / "table1.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(ALL_LAMBDAS) == len(LAMBDAS) + len(SWEEP_LAMBDAS)  # the sweep's checkpoints are committed
    assert [r["lambda_h"] for r in rows] == ["autonomous"] + [f"{lam}" for lam in ALL_LAMBDAS]
    assert list(rows[0]) == TABLE_FIELDS  # each figure with its interval beside it
    assert {"lambda_h", "spl", "success", "interaction_rate", "xi", "success_lo", "xi_hi"} <= set(rows[0])
    assert float(rows[0]["interaction_rate"]) == 0.0 and rows[0]["xi"] == ""
    assert (out / "pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (out / "table1.md").read_text()
    assert "| λ_h |" in md and f"mean of {MATCHED_DRAWS} draws" in md
    table_lines = md.split("\n\n")[0].splitlines()[2:]  # Table I: λ_h in order, autonomous last
    assert [line.split(" | ")[0].lstrip("| ") for line in table_lines] == [f"{lam:g}" for lam in ALL_LAMBDAS] + [
        "autonomous"]
    assert md.index("| gate at the learned λ_h=0.5 rate |") < md.index("| λ_h | learned rate |")
    for r in json.loads((out / "table1.json").read_text())["table"][1:]:
        assert 0.0 <= r["success"] <= 1.0 and 0.0 <= r["interaction_rate"] <= 1.0


@pytest.mark.slow
def test_matched_comparison_averages_independent_draws(tiny_table):
    out, result = tiny_table
    cmp_ = result["comparison"]
    learned, rnd = cmp_["learned_lh0.5"], cmp_["random_matched"]
    assert len(learned["draws"]) == len(rnd["draws"]) == MATCHED_DRAWS
    assert learned["draws"][0]["gate"] == "learned:policies/checkpoints/gate-lh0.5.pt"
    assert [d["gate"].rsplit(":", 1)[-1] for d in learned["draws"][1:]] == [
        f"draw={k}" for k in range(1, MATCHED_DRAWS)]
    rate = sum(d["interaction_rate"] for d in learned["draws"]) / MATCHED_DRAWS
    assert learned["interaction_rate"] == pytest.approx(rate)
    assert rnd["gate"] == f"random:{rate:.3f}"
    assert rnd["success"] == pytest.approx(sum(d["success"] for d in rnd["draws"]) / MATCHED_DRAWS)
    assert cmp_["learned_minus_random"] == pytest.approx(learned["success"] - rnd["success"])
    with (out / "pareto.csv").open() as f:
        fams = [r["family"] for r in csv.DictReader(f)]
    assert fams.count("learned_draw") == fams.count("random_matched_draw") == MATCHED_DRAWS
    assert fams.count("learned") == len(ALL_LAMBDAS) and fams.count("autonomous") == 1
    assert fams.count("paper") == len(PAPER) + 1


@pytest.mark.slow
def test_sweep_comparison_covers_every_gate_at_or_below_the_rate(tiny_table):
    out, result = tiny_table
    sweep = json.loads((out / "table1.json").read_text())["sweep_comparison"]
    rows, left_out = sweep["rows"], sweep["not_compared"]
    assert rows, "no learned gate asks at most COMPARE_RATE on these two episodes: nothing below is checked"
    assert sorted(r["lambda_h"] for r in rows + left_out) == sorted(ALL_LAMBDAS)  # every gate, one place or other
    assert all(x["interaction_rate"] > COMPARE_RATE for x in left_out)
    md = (out / "table1.md").read_text()
    for r in rows:
        learned, rnd = r["learned"], r["random"]
        assert learned["interaction_rate"] <= COMPARE_RATE
        assert len(learned["draws"]) == len(rnd["draws"]) == MATCHED_DRAWS
        rate = statistics.fmean(d["interaction_rate"] for d in learned["draws"])
        assert learned["interaction_rate"] == pytest.approx(rate)
        assert rnd["gate"] == f"random:{rate:.3f}"
        assert [d["gate"] for d in rnd["draws"][1:]] == [f"random:{rate:.3f}:draw={k}" for k in range(1, MATCHED_DRAWS)]
        ls, rs = [d["success"] for d in learned["draws"]], [d["success"] for d in rnd["draws"]]
        assert r["learned_minus_random"] == pytest.approx(statistics.fmean(ls) - statistics.fmean(rs))
        se = math.sqrt(statistics.variance(ls) / len(ls) + statistics.variance(rs) / len(rs))
        assert r["se"] == pytest.approx(se)
        assert f"| {r['lambda_h']:g} | {learned['interaction_rate']:.3f} |" in md
        assert f"| {signed(r['learned_minus_random'])} | {r['se']:.3f} |" in md
    if 0.5 in [r["lambda_h"] for r in rows]:  # the same runs as the λ_h = 0.5 comparison above it
        mid = next(r for r in rows if r["lambda_h"] == 0.5)
        assert mid["learned"]["draws"] == result["comparison"]["learned_lh0.5"]["draws"]
        assert mid["random"]["draws"] == result["comparison"]["random_matched"]["draws"]


@pytest.mark.slow
def test_monotonic_flag_follows_the_table(tiny_table):
    out, result = tiny_table
    saved = json.loads((out / "table1.json").read_text())
    rates = [r["interaction_rate"] for r in saved["table"][1:]]
    falls = all(b < a for a, b in zip(rates, rates[1:]))
    assert saved["monotonic"]["falls_monotonically"] is falls
    assert saved["monotonic"]["lambda_h"] == list(ALL_LAMBDAS)
    assert f"Falls monotonically with λ_h: {'yes' if falls else 'no'}" in (out / "table1.md").read_text()


def test_monotonic_rates_names_each_step_that_does_not_fall():
    assert monotonic_rates((0.0, 1.0, 2.0), [0.7, 0.3, 0.1])["falls_monotonically"] is True
    mono = monotonic_rates((0.0, 1.0, 2.0, 4.0), [0.7, 0.3, 0.3, 0.4])
    assert mono["falls_monotonically"] is False
    assert [(s["from_lambda_h"], s["to_lambda_h"]) for s in mono["not_falling"]] == [(1.0, 2.0), (2.0, 4.0)]


def test_compared_row_difference_and_its_standard_error():
    def rows(successes, rate):
        return [Row(f"r{k}", f"g:draw={k}", {"success": s, "interaction_rate": rate}) for k, s in enumerate(successes)]

    r = comparison_row(2.0, rows([0.70, 0.72, 0.74], 0.16), rows([0.60, 0.66, 0.63], 0.17))
    assert r["learned_minus_random"] == pytest.approx(0.72 - 0.63)
    assert r["se"] == pytest.approx(math.sqrt(0.02 ** 2 / 3 + 0.03 ** 2 / 3))
    assert r["learned"]["interaction_rate"] == pytest.approx(0.16) and r["random"]["gate"] == "g:draw=0"
    assert comparison_row(4.0, rows([0.565, 0.570, 0.595], 0.1), rows([0.570, 0.610, 0.550], 0.1))[
        "learned_minus_random"] == 0.0  # equal means: no float noise, no sign
    assert [signed(x) for x in (0.05, -0.0222, 1e-16, -0.0004)] == ["+0.050", "-0.022", "0.000", "0.000"]


@pytest.mark.slow
def test_rebuild_reuses_every_cached_run(tiny_table):
    out, result = tiny_table
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    assert len(stamps) >= 1 + len(ALL_LAMBDAS) + 2 * MATCHED_DRAWS - 1
    before = (out / "table1.csv").read_bytes(), (out / "pareto.csv").read_bytes()
    again = build_table1("val", episodes=EPISODES, seed=0, workers=1, out=out, sweeps=True)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps
    assert ((out / "table1.csv").read_bytes(), (out / "pareto.csv").read_bytes()) == before
    assert json.dumps(again["comparison"]) == json.dumps(result["comparison"])  # NaN-safe
    assert json.dumps(again["sweep_comparison"]) == json.dumps(result["sweep_comparison"])


# -- intervals, on the committed runs ------------------------------------------------------------

@pytest.fixture(scope="module")
def real_table1(tmp_path_factory, repo_root):
    """The committed Table I (val, 200 episodes) rebuilt from copies of its cached runs:
    nothing is simulated, so the intervals are checked on the real episodes."""
    out = tmp_path_factory.mktemp("table1-real")
    shutil.copytree(repo_root / "results" / "runs", out / "runs")
    shutil.copy(repo_root / "results" / "thresholds.json", out / "thresholds.json")
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    result = build_table1("val", episodes=200, seed=0, workers=1, out=out, sweeps=True)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps  # nothing rerun
    return out, result


def _col(folder, key):
    with (folder / "episodes.csv").open(newline="") as f:
        return np.array([float(r[key] == "True") if key == "success" else float(r[key]) for r in csv.DictReader(f)])


IDX = np.random.default_rng(0).integers(0, 200, size=(10_000, 200))
"""The resampled episodes, by hand: seed 0, 10,000 resamples of 200 episode indices."""


def test_table_one_intervals_are_the_bootstrap_of_its_episodes(real_table1):
    out, result = real_table1
    row = next(r for r in result["table"] if r["lambda_h"] == 0.5)
    runs = out / "runs"
    s, ir = _col(runs / "learned-lh0.5", "success"), _col(runs / "learned-lh0.5", "interaction_rate")
    base = _col(runs / "autonomous", "success")
    assert (row["success_lo"], row["success_hi"]) == pytest.approx(
        tuple(np.percentile(s[IDX].mean(axis=1), [2.5, 97.5])), rel=1e-9)
    xi = (s[IDX].mean(axis=1) - base[IDX].mean(axis=1)) / ir[IDX].mean(axis=1)  # both runs on the same resamples
    assert (row["xi_lo"], row["xi_hi"]) == pytest.approx(tuple(np.percentile(xi, [2.5, 97.5])), rel=1e-9)
    # a closed-form check: the normal approximation to a success rate's interval
    half = 1.96 * math.sqrt(row["success"] * (1 - row["success"]) / 200)
    assert row["success_lo"] == pytest.approx(row["success"] - half, abs=0.01)
    assert row["success_hi"] == pytest.approx(row["success"] + half, abs=0.01)
    spl = _col(runs / "learned-lh0.5", "spl")
    ref = stats.bootstrap((spl,), np.mean, n_resamples=10_000, method="percentile",
                          rng=np.random.default_rng(1)).confidence_interval
    assert row["spl_lo"] == pytest.approx(ref.low, abs=0.005) and row["spl_hi"] == pytest.approx(ref.high, abs=0.005)
    md = (out / "table1.md").read_text()
    assert f"| 0.5 | {Interval(row['spl'], row['spl_lo'], row['spl_hi']).text()} |" in md


def test_the_matched_comparison_is_paired_over_episodes_with_the_draws_pooled(real_table1):
    out, result = real_table1
    runs = out / "runs"
    learned = np.mean([_col(runs / n, "success") for n in ("learned-lh0.5", "learned-lh0.5-draw1",
                                                           "learned-lh0.5-draw2")], axis=0)
    rnd = np.mean([_col(runs / n, "success") for n in ("random-matched", "random-matched-draw1",
                                                       "random-matched-draw2")], axis=0)
    cmp_ = result["comparison"]
    lo, hi = np.percentile((learned - rnd)[IDX].mean(axis=1), [2.5, 97.5])
    assert (cmp_["learned_minus_random_lo"], cmp_["learned_minus_random_hi"]) == pytest.approx((lo, hi), rel=1e-9)
    mid = next(r for r in result["sweep_comparison"]["rows"] if r["lambda_h"] == 0.5)
    assert (mid["learned_minus_random_lo"], mid["learned_minus_random_hi"]) == pytest.approx((lo, hi), rel=1e-9)
    # entropy, interpolated at the learned gate's rate, re-read on every resample
    ent = [n.name for n in sorted(runs.glob("entropy-0.*"))]
    pts = [(_col(runs / n, "interaction_rate")[IDX].mean(axis=1), _col(runs / n, "success")[IDX].mean(axis=1))
           for n in ent]
    rate = np.mean([_col(runs / n, "interaction_rate") for n in ("learned-lh0.5", "learned-lh0.5-draw1",
                                                                 "learned-lh0.5-draw2")], axis=0)[IDX].mean(axis=1)
    diffs = []
    for b in range(len(IDX)):
        xs = sorted((x[b], y[b]) for x, y in pts)
        if xs[0][0] <= rate[b] <= xs[-1][0]:
            diffs.append(learned[IDX[b]].mean() - np.interp(rate[b], [p[0] for p in xs], [p[1] for p in xs]))
    assert cmp_["learned_minus_entropy_unreached"] == pytest.approx(1 - len(diffs) / len(IDX))
    assert (cmp_["learned_minus_entropy_lo"], cmp_["learned_minus_entropy_hi"]) == pytest.approx(
        tuple(np.percentile(diffs, [2.5, 97.5])), rel=1e-6)
    md = (out / "table1.md").read_text()
    assert Interval(cmp_["learned_minus_random"], lo, hi).text(sign=True) in md
