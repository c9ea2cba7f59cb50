"""Bootstrap intervals over episodes (app/measures/intervals.py), each against a computation written
here independently: a percentile bootstrap of the resampled indices by hand, scipy's
bootstrap, a normal approximation; the paired difference refusing runs that hold other
episodes; and a reading's bootstrap equal to re-reading by hand the resampled data."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from app.measures.intervals import (
    RESAMPLES,
    SEED,
    Episodes,
    Interval,
    UnpairedEpisodes,
    bootstrap_reading,
    bootstrap_readings,
    difference,
    frontier,
    mean_interval,
    paired_difference,
    percentile_interval,
    ratio,
    resample_indices,
    run_interval,
    success_at,
    time_to_reach,
)


def _episodes(ids, seeds, **cols) -> Episodes:
    return Episodes(tuple(zip(ids, seeds)), {k: np.asarray(v, dtype=float) for k, v in cols.items()})


def _by_hand(x: np.ndarray, resamples: int = RESAMPLES, seed: int = SEED) -> tuple[float, float]:
    """The percentile bootstrap written out: draw indices, take each resample's mean."""
    idx = np.random.default_rng(seed).integers(0, len(x), size=(resamples, len(x)))
    means = x[idx].mean(axis=1)
    return tuple(np.percentile(means, [2.5, 97.5]))


def test_a_mean_interval_is_the_percentile_bootstrap_of_the_resampled_episodes():
    rng = np.random.default_rng(7)
    x = rng.random(60) < 0.8  # 60 episodes' success
    got = mean_interval(x)
    assert got.value == pytest.approx(x.mean())
    assert (got.lo, got.hi) == pytest.approx(_by_hand(x.astype(float)), abs=1e-12)
    again = mean_interval(x)
    assert (again.lo, again.hi) == (got.lo, got.hi)  # fixed seed: the same interval every time


def test_a_mean_interval_agrees_with_scipy_and_with_the_normal_approximation():
    rng = np.random.default_rng(3)
    spl = rng.beta(4, 2, size=200)
    got = mean_interval(spl)
    ref = stats.bootstrap((spl,), np.mean, n_resamples=RESAMPLES, method="percentile",
                          rng=np.random.default_rng(11)).confidence_interval
    assert got.lo == pytest.approx(ref.low, abs=0.003) and got.hi == pytest.approx(ref.high, abs=0.003)
    half = 1.96 * spl.std(ddof=0) / math.sqrt(len(spl))
    assert got.lo == pytest.approx(spl.mean() - half, abs=0.004) and got.hi == pytest.approx(spl.mean() + half, abs=0.004)


def test_the_paired_difference_is_the_bootstrap_of_per_episode_differences_matched_by_id_and_seed():
    rng = np.random.default_rng(5)
    hard = rng.random(100)  # each episode's difficulty, shared by both gates
    a = (rng.random(100) > hard * 0.8).astype(float)
    b = (rng.random(100) > hard * 0.9).astype(float)
    ids = [f"val-{k // 2:03d}/{k % 2:03d}" for k in range(100)]
    seeds = list(range(1000, 1100))
    ra = _episodes(ids, seeds, success=a)
    order = rng.permutation(100)  # the other run lists its episodes in another order
    rb = _episodes([ids[i] for i in order], [seeds[i] for i in order], success=b[order])
    got = paired_difference(ra, rb, "success")
    assert got.value == pytest.approx(a.mean() - b.mean())
    assert (got.lo, got.hi) == pytest.approx(_by_hand(a - b), abs=1e-12)
    ref = stats.bootstrap((a, b), lambda x, y: np.mean(x) - np.mean(y), paired=True, vectorized=False,
                          n_resamples=2000, method="percentile", rng=np.random.default_rng(1)).confidence_interval
    assert got.lo == pytest.approx(ref.low, abs=0.01) and got.hi == pytest.approx(ref.high, abs=0.01)
    # pairing removes the shared difficulty: narrower than the two runs' own intervals suggest
    ia, ib = mean_interval(a), mean_interval(b)
    assert got.hi - got.lo < math.hypot(ia.hi - ia.lo, ib.hi - ib.lo)


def test_the_paired_difference_refuses_runs_whose_episodes_differ():
    a = _episodes(["e/0", "e/1", "e/2"], [1, 2, 3], success=[1, 0, 1])
    other_seed = _episodes(["e/0", "e/1", "e/2"], [1, 2, 4], success=[1, 1, 1])  # the same ids, another seed
    fewer = _episodes(["e/0", "e/1"], [1, 2], success=[1, 1])
    twice = _episodes(["e/0", "e/0", "e/1"], [1, 1, 2], success=[1, 1, 1])
    for b in (other_seed, fewer, twice):
        with pytest.raises(UnpairedEpisodes):
            paired_difference(a, b, "success")
    with pytest.raises(UnpairedEpisodes):
        bootstrap_reading(lambda f: f["a"]["success"], {"a": a, "b": fewer}, ("success",))


def test_draws_over_the_same_episodes_are_pooled_per_episode():
    d0 = _episodes(["e/0", "e/1"], [1, 2], success=[1, 0])
    d1 = _episodes(["e/1", "e/0"], [2, 1], success=[1, 1])
    pooled = Episodes.pooled([d0, d1])
    assert pooled.keys == d0.keys and list(pooled["success"]) == [1.0, 0.5]
    assert run_interval([d0, d1], "success").value == pytest.approx(0.75)


def test_a_reading_bootstrap_equals_re_reading_the_resampled_runs_by_hand():
    """Two families of three sweep points each over the same 8 episodes; the reading is the
    operator time to reach 0.6 on each family's frontier, and its difference."""
    rng = np.random.default_rng(2)
    n, resamples = 8, 400
    keys = ([f"e/{k}" for k in range(n)], list(range(n)))
    runs = {}
    for fam in ("a", "b"):
        for p in range(3):
            runs[f"{fam}{p}"] = _episodes(*keys, success=rng.random(n) < 0.3 + 0.25 * p,
                                          operator_seconds=rng.integers(0, 40, n) * (p + 1))

    def reading(fam):
        return lambda f: time_to_reach([(f[f"{fam}{p}"]["operator_seconds"], f[f"{fam}{p}"]["success"])
                                        for p in range(3)], 0.6)

    got = bootstrap_readings({"a": reading("a"), "b": reading("b"),
                              "a-b": lambda f: difference(reading("a")(f), reading("b")(f))},
                             runs, ("success", "operator_seconds"), none_as={"a": math.inf}, resamples=resamples)
    idx = resample_indices(n, resamples)
    by_hand = {"a": [], "b": [], "a-b": []}
    for row in idx:  # resample the episodes, recompute every point, re-read
        t = {}
        for fam in ("a", "b"):
            pts = [(runs[f"{fam}{p}"]["operator_seconds"][row].mean(), runs[f"{fam}{p}"]["success"][row].mean())
                   for p in range(3)]
            t[fam] = time_to_reach(pts, 0.6)
        by_hand["a"].append(math.inf if t["a"] is None else t["a"])
        by_hand["b"].append(t["b"])
        by_hand["a-b"].append(difference(t["a"], t["b"]))
    a = np.array(by_hand["a"])
    assert got["a"].unreached == pytest.approx(np.isinf(a).mean())
    assert (got["a"].lo, got["a"].hi) == pytest.approx(percentile_interval(a), abs=1e-9)
    b = np.array([v for v in by_hand["b"] if v is not None])
    assert got["b"].unreached == pytest.approx(1 - len(b) / resamples)
    assert (got["b"].lo, got["b"].hi) == pytest.approx(tuple(np.percentile(b, [2.5, 97.5])), abs=1e-9)
    d = np.array([v for v in by_hand["a-b"] if v is not None])
    assert (got["a-b"].lo, got["a-b"].hi) == pytest.approx(percentile_interval(d), abs=1e-9)
    point = {fam: time_to_reach([(runs[f"{fam}{p}"]["operator_seconds"].mean(), runs[f"{fam}{p}"]["success"].mean())
                                 for p in range(3)], 0.6) for fam in ("a", "b")}
    assert got["a"].value == point["a"] and got["b"].value == point["b"]


def test_an_unbounded_end_takes_the_outer_statistic():
    s = np.array([1.0, 2.0, 3.0] + [math.inf] * 97)
    assert percentile_interval(s) == (3.0, math.inf)  # the lower end falls between 3 and ∞: the outer, 3
    assert percentile_interval(np.full(10, math.inf)) == (math.inf, math.inf)
    s = np.concatenate([np.arange(1, 98, dtype=float), [math.inf] * 3])
    lo, hi = percentile_interval(s)
    assert lo == pytest.approx(np.percentile(np.arange(1, 98), 2.5), abs=0.1) and hi == math.inf
    assert Interval(51.0, 45.25, math.inf, 0.04).text(1) == "51.0 [45.2, ∞)"


def test_the_reading_rule_and_how_figures_are_written():
    pts = [(50.5, 0.885), (54.8, 0.800), (55.7, 0.915), (59.5, 0.755)]
    assert frontier(pts) == [(50.5, 0.885), (55.7, 0.915)]
    assert time_to_reach(pts, 0.90) == pytest.approx(50.5 + 0.015 / 0.030 * 5.2)
    assert success_at(pts, None) is None and success_at(pts, 60.0) == 0.915
    assert difference(None, 3.0) == math.inf and difference(3.0, None) == -math.inf and difference(None, None) is None
    assert ratio(None, 2.0) == math.inf and ratio(1.0, None) == 0.0 and ratio(1.0, 2.0) == 0.5
    assert Interval(0.905, 0.861, 0.94).text() == "0.905 [0.86, 0.94]"
    assert Interval(0.9, 0.855, 0.9450000000000003).text() == "0.900 [0.85, 0.95]"  # outward
    assert Interval(0.9, 0.8550000000000002, 0.9400000000000003).text() == "0.900 [0.85, 0.94]"  # float noise: on the grid
    assert Interval(-0.0002, -0.05, 0.041).text(sign=True) == "0.000 [-0.05, +0.05]"
    assert Interval(None, None, None).text() == "—"
    assert Interval(0.9, 0.86, 0.94).fields("success") == {"success": 0.9, "success_lo": 0.86, "success_hi": 0.94}


def test_another_handover_cost_recomputes_operator_time_from_the_recorded_counts(tmp_path):
    """``--t-switch`` / ``--t-action``: operator seconds from each row's handovers and helper
    actions under the given model, the file name saying which model (nothing replayed)."""
    from app.measures.intervals import Episodes
    from app.measures.metrics import OPERATOR, model_suffix, operator_model

    path = tmp_path / "episodes.csv"
    path.write_text("episode_id,seed,success,spl,interaction_rate,help_requests,human_steps,operator_seconds\n"
                    "a,1,True,0.9,0.2,2,10,11.5\nb,2,False,0.0,0.0,0,0,0.0\n")
    model = operator_model(10.0, None)
    assert model.t_switch_s == 10.0 and model.t_action_s == OPERATOR.t_action_s
    assert Episodes.read(path, model)["operator_seconds"].tolist() == [2 * 10.0 + 10 * OPERATOR.t_action_s, 0.0]
    assert Episodes.read(path)["operator_seconds"].tolist() == [2 * 3.1 + 10 * 0.53, 0.0]
    assert model_suffix(OPERATOR) == "" and model_suffix(model) == "-tswitch10"
    assert model_suffix(operator_model(None, 0.4)) == "-taction0.4"
    for bad in (-1.0, math.nan, math.inf):
        with pytest.raises(ValueError):
            operator_model(bad, None)
