"""``askhelp table2`` end to end on one episode per run: every family swept, the operator
figures recomputed from each run's CSV, the interpolation at the target success and at
the scarce budget, and a rebuild that reruns nothing."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from scipy import stats

from app.experiments.table2 import (
    DRAWS,
    FAMILIES,
    build_table2,
    family_key,
    frontier,
    interpolate_at,
    operator_figures,
    success_at,
    sweep,
)
from app.measures import metrics
from app.measures.intervals import Interval


def test_interpolation_on_a_sweep():
    pts = [(10.0, 0.6), (20.0, 0.8), (40.0, 0.95)]
    assert interpolate_at(pts, 0.9) == pytest.approx(20 + 0.1 / 0.15 * 20)
    assert interpolate_at(pts, 0.5) == 10.0  # reached at the cheapest point already
    assert interpolate_at(pts, 0.99) is None  # never reached on the sweep
    assert success_at(pts, 15.0) == pytest.approx(0.7) and success_at(pts, 5.0) is None
    assert success_at(pts, 50.0) == 0.95  # more time than the sweep's dearest point


def test_dominated_points_are_off_the_curve():
    """A knob value that costs more time for less success is never what a budget buys:
    through it, the curve would reach 0.90 only at 55.6, not at 53.1."""
    pts = [(50.5, 0.885), (54.8, 0.800), (55.7, 0.915), (59.5, 0.755)]
    assert frontier(pts) == [(50.5, 0.885), (55.7, 0.915)]
    assert interpolate_at(pts, 0.90) == pytest.approx(50.5 + 0.015 / 0.030 * 5.2)
    assert success_at(pts, 54.8) == pytest.approx(0.885 + 4.3 / 5.2 * 0.030)


SMOKE = dict(families=("stuck", "novelty", "random"), lengths=(4, 8), select_openings=(0.36,), openings=(0.36,))
"""A few families at one opening each: every code path of the table, in a few minutes."""


@pytest.fixture(scope="module")
def tiny_table2(tmp_path_factory):
    out = tmp_path_factory.mktemp("table2")
    return out, build_table2("val", episodes=1, seed=0, workers=1, out=out, **SMOKE)


def test_the_sweep_holds_every_family():
    families = {family_key(p.family) for p in sweep()}
    assert families == set(FAMILIES) and len({p.family for p in sweep()}) == 9
    assert all(p.draws == DRAWS for p in sweep() if p.gate.startswith("random") or p.knob == -1.0)
    assert len({p.name for p in sweep()}) == len(sweep())  # every run has its own cache folder
    with pytest.raises(ValueError, match="unknown Table II families"):
        build_table2("val", episodes=1, families=("stuck", "nope"))


@pytest.mark.slow
def test_the_chosen_families_are_swept_and_written(tiny_table2):
    out, result = tiny_table2
    chosen = [p for p in sweep(result["random_takeover_length"], SMOKE["openings"])
              if family_key(p.family) in SMOKE["families"]]
    assert set(result["families"]) == {p.family for p in chosen}
    with (out / "table2.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(chosen)
    assert (out / "operator-pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "operator min / 100 ep" in (out / "table2.md").read_text()
    stochastic = [p for p in chosen if p.draws > 1]
    assert stochastic and all(p.draws == DRAWS for p in stochastic)
    for p in stochastic:  # each draw is its own cached run
        assert all((out / "runs" / (p.name + (f"-draw{k}" if k else "")) / "episodes.csv").exists()
                   for k in range(DRAWS))


@pytest.mark.slow
def test_takeover_length_is_chosen_on_train(tiny_table2):
    out, result = tiny_table2
    selection = json.loads((out / "takeovers" / "random-length-train" / "selection.json").read_text())
    assert selection["split"] == "train" and set(selection["runs"]) == {str(n) for n in SMOKE["lengths"]}
    assert result["random_takeover_length"] == selection["chosen_length"] in SMOKE["lengths"]
    chosen = [p for p in sweep(selection["chosen_length"]) if p.family.startswith("random")]
    assert {p.takeover for p in chosen} == {f"sustained:min={selection['chosen_length']},after={selection['chosen_length']}"}


@pytest.mark.slow
def test_operator_figures_come_from_the_csv(tiny_table2):
    out, _ = tiny_table2
    folder = out / "runs" / "stuck-10"
    figs = operator_figures(folder)
    with (folder / "episodes.csv").open() as f:
        row = next(csv.DictReader(f))
    secs = metrics.operator_seconds(int(row["help_requests"]), int(row["human_steps"]))
    assert figs["operator_minutes_per_100"] == pytest.approx(100 * secs / 60)
    assert float(row["operator_seconds"]) == pytest.approx(secs)
    spec = json.loads((folder / "spec.json").read_text())
    assert spec["takeover"].startswith("sustained") and spec["gate"] == "stuck:10"


@pytest.mark.slow
def test_rebuild_reuses_every_cached_run(tiny_table2):
    out, result = tiny_table2
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    before = (out / "table2.csv").read_bytes()
    again = build_table2("val", episodes=1, seed=0, workers=1, out=out, **SMOKE)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps
    assert (out / "table2.csv").read_bytes() == before
    assert json.dumps(again["families"]) == json.dumps(result["families"])


# -- intervals, on the committed runs ------------------------------------------------------------

REAL = dict(families=("stuck", "random"))
"""Two families of the committed Table II (val, 200 episodes): rebuilt from their cached
runs, nothing simulated, so the intervals are checked on real episodes."""


@pytest.fixture(scope="module")
def real_table2(tmp_path_factory, repo_root):
    import shutil

    out = tmp_path_factory.mktemp("table2-real")
    shutil.copytree(repo_root / "results" / "takeovers" / "random-length-train",
                    out / "takeovers" / "random-length-train")
    for run in (repo_root / "results" / "runs").iterdir():
        if run.name.startswith(("stuck-", "random-l8-")):
            shutil.copytree(run, out / "runs" / run.name)
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    result = build_table2("val", episodes=200, seed=0, workers=1, out=out, **REAL)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps  # nothing rerun
    return out, result


def _column(folder, key):
    with (folder / "episodes.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    if key == "operator_seconds":
        return np.array([metrics.operator_seconds(int(r["help_requests"]), int(r["human_steps"])) for r in rows])
    return np.array([float(r[key] == "True") if key == "success" else float(r[key]) for r in rows])


def _resampled_means(x):
    """Every resample's mean, by hand: seed 0, 10,000 resamples of the episode indices."""
    idx = np.random.default_rng(0).integers(0, len(x), size=(10_000, len(x)))
    return x[idx].mean(axis=1)


def test_a_rows_intervals_are_the_percentile_bootstrap_of_its_episodes(real_table2):
    out, result = real_table2
    row = next(r for r in result["rows"] if r["name"] == "stuck-10")
    for key, column, scale in (("success", "success", 1), ("spl", "spl", 1),
                               ("handovers_per_episode", "help_requests", 1),
                               ("operator_minutes_per_100", "operator_seconds", 100 / 60)):
        lo, hi = np.percentile(_resampled_means(_column(out / "runs" / "stuck-10", column) * scale), [2.5, 97.5])
        assert (row[f"{key}_lo"], row[f"{key}_hi"]) == pytest.approx((lo, hi), rel=1e-9)
    spl = _column(out / "runs" / "stuck-10", "spl")
    ref = stats.bootstrap((spl,), np.mean, n_resamples=10_000, method="percentile",
                          rng=np.random.default_rng(1)).confidence_interval
    assert row["spl_lo"] == pytest.approx(ref.low, abs=0.005) and row["spl_hi"] == pytest.approx(ref.high, abs=0.005)
    md = (out / "table2.md").read_text()
    assert f"| {Interval(row['success'], row['success_lo'], row['success_hi']).text()} |" in md
    # three draws over the same episodes: pooled per episode, then resampled
    pooled = np.mean([_column(out / "runs" / n, "success")
                      for n in ("random-l8-0.02", "random-l8-0.02-draw1", "random-l8-0.02-draw2")], axis=0)
    row = next(r for r in result["rows"] if r["name"] == "random-l8-0.02")
    assert (row["success_lo"], row["success_hi"]) == pytest.approx(
        tuple(np.percentile(_resampled_means(pooled), [2.5, 97.5])), rel=1e-9)
    with (out / "table2.csv").open() as f:
        header = next(csv.reader(f))
    assert {"success_lo", "success_hi", "operator_minutes_per_100_lo", "interaction_rate_hi"} <= set(header)


def test_the_readings_intervals_come_from_re_reading_every_resample_by_hand(real_table2):
    """Operator time to 0.90 for the stuck heuristic and for random takeovers, and their
    paired ratio: every run's points recomputed on the same resampled episodes, both
    frontiers re-read, the percentiles taken."""
    out, result = real_table2
    idx = np.random.default_rng(0).integers(0, 200, size=(10_000, 200))
    fams = {}
    for r in result["rows"]:
        names = [r["name"]] + [f"{r['name']}-draw{k}" for k in range(1, r["draws"])]
        succ = np.mean([_column(out / "runs" / n, "success") for n in names], axis=0)
        secs = np.mean([_column(out / "runs" / n, "operator_seconds") for n in names], axis=0)
        fams.setdefault(r["family"], []).append((100 * secs[idx].mean(axis=1) / 60, succ[idx].mean(axis=1)))
    stuck, rnd = (next(f for f in fams if f.startswith(k)) for k in ("stuck", "random"))
    times = {}
    for fam in (stuck, rnd):
        got = [interpolate_at([(x[b], y[b]) for x, y in fams[fam]], 0.90) for b in range(10_000)]
        times[fam] = np.array([math.inf if t is None else t for t in got])
    for fam in (stuck, rnd):
        s = result["families"][fam]
        assert s["operator_minutes_to_target_unreached"] == pytest.approx(np.isinf(times[fam]).mean())
        if np.isfinite(times[fam]).all():
            lo, hi = np.percentile(times[fam], [2.5, 97.5])
            assert (s["operator_minutes_to_target_lo"], s["operator_minutes_to_target_hi"]) == pytest.approx((lo, hi))
    ratio = times[stuck] / times[rnd]
    vs = result["families"][stuck]["vs_random"]["operator_minutes_to_target_ratio"]
    assert vs["value"] == pytest.approx(result["families"][stuck]["operator_minutes_to_target"]
                                        / result["families"][rnd]["operator_minutes_to_target"])
    if np.isfinite(ratio).all():
        assert (vs["lo"], vs["hi"]) == pytest.approx(tuple(np.percentile(ratio, [2.5, 97.5])))
    md = (out / "table2.md").read_text()
    assert "÷ random takeovers" in md and "Scarce budget:" in md
