"""How sure a figure is: 95 % bootstrap intervals over episodes, and the one rule that
reads a sweep.

**Why the bootstrap over episodes.** A run's episodes are drawn from the split's pool
by a seeded shuffle and each gets its own seed, so they are exchangeable: any of them
could have been any other. What varies from one draw of episodes to the next is which
episodes (an easy floor, a hard one), so the interval of a figure is read off the
figure recomputed on episodes resampled with replacement (Efron's percentile
bootstrap): the 2.5 % and 97.5 % quantiles of RESAMPLES recomputations.

**Why paired.** Every gate of a table plays the same episodes with the same seeds, and
most of the spread of a gate's success is the episodes' difficulty, which two gates
share. Resampling the *same* episode indices for both and taking the difference on each
resample removes that shared part: the interval of a difference is that of the
per-episode differences, far narrower than two separate intervals suggest. Runs are
paired by (episode_id, seed) and :class:`UnpairedEpisodes` refuses runs whose episodes
differ (a transfer run plays some episodes twice with other seeds, so the id alone
would not do).

**Why whole readings.** "Operator time to reach 0.90" is read off a family's sweep of
several runs; its uncertainty is not any one run's. :func:`bootstrap_readings` resamples
episode indices once, applies the same indices to every run, recomputes every sweep
point's figures and re-reads: the interval covers the reading as a whole (its frontier
may change shape on a resample), and a difference or ratio between two families'
readings is paired for the same reason as above.

Deterministic: the resamples come from ``numpy.random.default_rng(SEED)`` (seed 0,
10,000 resamples by default), drawn as one (resamples x episodes) index matrix that every
figure over the same number of episodes shares, so the same files give the same
interval on every machine, and a row's interval, a paired difference and a reading are
computed from the same resampled episodes. Intervals are percentile intervals
(``numpy.percentile``, linear); ``scipy.stats.bootstrap(method="percentile")`` agrees to
its Monte Carlo error (tests/measures/test_intervals.py).

The reading rule (:func:`frontier`, :func:`time_to_reach`, :func:`success_at`) is
Table II's, fixed here once for every table that reads a sweep.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from itertools import pairwise
from pathlib import Path

import numpy as np

from app.measures.metrics import OPERATOR, OperatorModel, operator_seconds

RESAMPLES = 10_000
SEED = 0
LEVEL = 0.95

EPISODE_METRICS = ("success", "spl", "interaction_rate", "help_requests", "operator_seconds")
"""The per-episode figures every table averages: success (0/1), SPL, interaction rate,
handovers (``help_requests``) and operator seconds (from handovers and helper actions by
the operator-time model, so they can be recomputed for another operator)."""

Key = tuple[str, int]
"""An episode as runs are paired on: (episode_id, seed)."""


class UnpairedEpisodes(ValueError):
    """Two runs compared episode by episode do not hold the same episodes."""


# -- an interval ------------------------------------------------------------------------------

@dataclass(frozen=True)
class Interval:
    """A figure with its 95 % interval. ``value`` is the figure on the episodes as they
    are (None: the reading has none, e.g. the sweep never reaches the target); ``lo`` and
    ``hi`` bound it (``math.inf`` where a resample's reading is unbounded: see
    :func:`bootstrap_readings`; None where no resample has a value). ``unreached`` is the
    share of resamples on which the reading had no value of its own."""

    value: float | None
    lo: float | None
    hi: float | None
    unreached: float = 0.0
    level: float = LEVEL
    resamples: int = RESAMPLES
    n: int | None = None
    """How many units (episodes, participants) it was read over, where that is part of it."""
    sd: float | None = None
    """The units' spread (sample standard deviation), where a report shows it."""
    note: str = ""
    """Why there is no interval (one participant, none), where there is none."""

    def text(self, digits: int = 3, bound_digits: int | None = None, sign: bool = False) -> str:
        """``0.905 [0.85, 0.94]``: the bounds one digit shorter than the figure (they are
        less sure than it) and rounded outward (the printed interval holds the computed
        one), ``∞`` for an unbounded end; ``—`` for no figure."""
        bd = max(digits - 1, 1) if bound_digits is None else bound_digits
        head = _num(self.value, digits, sign)
        if self.lo is None or self.hi is None:
            return head
        left = "(-∞" if self.lo == -math.inf else f"[{_num(_outward(self.lo, bd, -1), bd, sign)}"
        right = "∞)" if self.hi == math.inf else f"{_num(_outward(self.hi, bd, 1), bd, sign)}]"
        return f"{head} {left}, {right}"

    def fields(self, name: str, unreached: bool = False) -> dict:
        """``{name: value, name_lo: lo, name_hi: hi}`` (and ``name_unreached``), for a CSV or JSON row."""
        out = {name: self.value, f"{name}_lo": self.lo, f"{name}_hi": self.hi}
        if unreached:
            out[f"{name}_unreached"] = self.unreached
        return out


def _outward(x: float, digits: int, direction: int) -> float:
    """``x`` rounded down (direction −1) or up (+1) to ``digits`` decimals; a bound within
    1e-9 of the grid (float noise: 0.9400000000000003) stays on it."""
    if not math.isfinite(x):
        return x
    scaled = x * 10 ** digits
    near = round(scaled)
    if abs(scaled - near) < 1e-9 * max(1.0, abs(scaled)):
        return near / 10 ** digits
    return (math.floor(scaled) if direction < 0 else math.ceil(scaled)) / 10 ** digits


def _num(x: float | None, digits: int, sign: bool) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if sign and round(x, digits) == 0:
        return f"{0:.{digits}f}"
    return f"{x:+.{digits}f}" if sign else f"{x:.{digits}f}"


# -- one run's episodes -----------------------------------------------------------------------

@dataclass(frozen=True)
class Episodes:
    """One run's episodes, in the run's order: their keys (episode_id, seed) and one array
    per figure (:data:`EPISODE_METRICS`, and ``human_steps``)."""

    keys: tuple[Key, ...]
    values: Mapping[str, np.ndarray]

    def __len__(self) -> int:
        return len(self.keys)

    def __getitem__(self, metric: str) -> np.ndarray:
        return self.values[metric]

    @classmethod
    def from_rows(cls, rows: Iterable[Mapping[str, str]], model: OperatorModel = OPERATOR) -> Episodes:
        """From ``episodes.csv`` rows (as :class:`csv.DictReader` gives them)."""
        rows = list(rows)
        hand = np.array([int(r["help_requests"]) for r in rows], dtype=float)
        human = np.array([int(r["human_steps"]) for r in rows], dtype=float)
        values = {"success": np.array([str(r["success"]) == "True" for r in rows], dtype=float),
                  "spl": np.array([float(r["spl"]) for r in rows]),
                  "interaction_rate": np.array([float(r["interaction_rate"]) for r in rows]),
                  "help_requests": hand, "human_steps": human,
                  "operator_seconds": np.array([operator_seconds(h, a, model) for h, a in zip(hand, human, strict=True)])}
        return cls(tuple((r["episode_id"], int(r["seed"])) for r in rows), values)

    @classmethod
    def read(cls, path: Path, model: OperatorModel = OPERATOR) -> Episodes:
        """A run's ``episodes.csv`` (``path``: the file or its folder)."""
        path = Path(path)
        if path.is_dir():
            path = path / "episodes.csv"
        with path.open(newline="") as f:
            return cls.from_rows(csv.DictReader(f), model)

    def aligned(self, keys: Sequence[Key]) -> Episodes:
        """These episodes in the order of ``keys``; refuses another set of episodes."""
        if tuple(keys) == self.keys:
            return self
        _unique(self.keys)
        _unique(keys)
        if set(keys) != set(self.keys):
            missing, extra = len(set(keys) - set(self.keys)), len(set(self.keys) - set(keys))
            raise UnpairedEpisodes(f"the runs hold different episodes ({missing} of one run's (episode_id, seed) "
                                   f"are not in the other, which has {extra} of its own): they cannot be paired")
        where = {k: i for i, k in enumerate(self.keys)}
        order = np.array([where[k] for k in keys])
        return Episodes(tuple(keys), {m: v[order] for m, v in self.values.items()})

    @staticmethod
    def pooled(draws: Sequence[Episodes]) -> Episodes:
        """Several draws over the same episodes (a sampled gate's coin flips drawn again)
        as one run: each episode's figures averaged over the draws. A point's mean over
        its draws is the mean over episodes of these, and resampling episodes keeps the
        draws of an episode together (the draws are paired by episode, not independent)."""
        first = draws[0]
        rest = [d.aligned(first.keys) for d in draws[1:]]
        return Episodes(first.keys, {m: np.mean([first[m]] + [d[m] for d in rest], axis=0) for m in first.values})


def _unique(keys: Sequence[Key]) -> None:
    if len(set(keys)) != len(keys):
        raise UnpairedEpisodes("a run holds the same (episode_id, seed) twice: its episodes cannot be paired")


# -- the resamples ----------------------------------------------------------------------------

@lru_cache(maxsize=8)
def resample_counts(n: int, resamples: int = RESAMPLES, seed: int = SEED) -> np.ndarray:
    """How many times each resample drew each of ``n`` episodes, shape (resamples, n), so
    that ``counts @ x / n`` is every resample's mean of x (summed as counts, then divided
    once: a success rate comes out as k / n exactly). The draws are
    ``default_rng(seed).integers(0, n, size=(resamples, n))``, one row per resample
    (:func:`resample_indices`); every figure over n episodes shares them."""
    idx = resample_indices(n, resamples, seed)
    counts = np.bincount((np.arange(resamples)[:, None] * n + idx).ravel(), minlength=resamples * n)
    c = counts.reshape(resamples, n).astype(float)
    c.flags.writeable = False
    return c


def resampled_means(x: np.ndarray, resamples: int = RESAMPLES, seed: int = SEED) -> np.ndarray:
    """Every resample's mean of each column of ``x`` (episodes first): shape (resamples, ...)."""
    x = np.asarray(x, dtype=float)
    n = x.shape[0]
    return (resample_counts(n, resamples, seed) @ x.reshape(n, -1)).reshape((resamples,) + x.shape[1:]) / n


def resample_indices(n: int, resamples: int = RESAMPLES, seed: int = SEED) -> np.ndarray:
    """The resampled episode indices, shape (resamples, n): row b is resample b."""
    if n < 1:
        raise ValueError("no episodes to resample")
    return np.random.default_rng(seed).integers(0, n, size=(resamples, n))


def percentile_interval(stats: np.ndarray, level: float = LEVEL) -> tuple[float, float]:
    """The percentile interval of bootstrap statistics (``numpy.percentile``, linear).
    With infinite statistics among them (an unbounded reading), an end that falls
    between a finite and an infinite statistic takes the outer one."""
    stats = np.asarray(stats, dtype=float)
    qs = (round(50 * (1 - level), 10), round(50 * (1 + level), 10))  # 2.5 and 97.5 exactly, not 2.5000000000000022
    if np.isfinite(stats).all():
        lo, hi = np.percentile(stats, qs)
        return float(lo), float(hi)
    s = np.sort(stats)
    out = []
    for q, outer in zip(qs, (0, 1)):
        h = (len(s) - 1) * q / 100
        a, b = s[math.floor(h)], s[math.ceil(h)]
        if a == b or h == math.floor(h):
            out.append(float(a))
        elif np.isfinite(a) and np.isfinite(b):
            out.append(float(np.percentile(s, q)))
        else:
            out.append(float(b if outer else a))
    return out[0], out[1]


# -- means and paired differences -------------------------------------------------------------

def mean_interval(values: Sequence[float] | np.ndarray, resamples: int = RESAMPLES, seed: int = SEED,
                  level: float = LEVEL) -> Interval:
    """The per-episode mean of ``values`` (success as 0/1, SPL, the interaction rate,
    handovers, operator seconds, ...) with its percentile interval over episodes."""
    x = np.asarray(values, dtype=float)
    stats = resampled_means(x, resamples, seed)
    return Interval(float(x.mean()), *percentile_interval(stats, level), level=level, resamples=resamples)


def run_interval(run: Episodes | Sequence[Episodes], metric: str, scale: float = 1.0, **kw) -> Interval:
    """A run's mean of ``metric`` (times ``scale``, e.g. 100/60 for operator minutes per
    100 episodes), with its interval; several draws over the same episodes are pooled
    per episode (:meth:`Episodes.pooled`)."""
    run = _one(run)
    return mean_interval(run[metric] * scale, **kw)


def paired_difference(a: Episodes | Sequence[Episodes], b: Episodes | Sequence[Episodes], metric: str,
                      scale: float = 1.0, resamples: int = RESAMPLES, seed: int = SEED,
                      level: float = LEVEL) -> Interval:
    """mean(a) − mean(b) of ``metric`` over the same episodes, paired by (episode_id,
    seed), with the interval of the difference over resampled episodes (the same episodes
    for both runs: the episodes' difficulty, which both share, drops out). Several draws
    of a run are pooled per episode. Refuses runs whose episodes differ
    (:class:`UnpairedEpisodes`)."""
    a, b = _one(a), _one(b)
    b = b.aligned(a.keys)
    return mean_interval((a[metric] - b[metric]) * scale, resamples, seed, level)


def _one(run: Episodes | Sequence[Episodes]) -> Episodes:
    return run if isinstance(run, Episodes) else Episodes.pooled(list(run))


# -- readings over several runs ---------------------------------------------------------------

Figures = Mapping[str, Mapping[str, float]]
"""What a reading reads: for each run (by name), its mean of each metric."""
Reading = Callable[[Figures], float | None]


def bootstrap_readings(readings: Mapping[str, Reading], runs: Mapping[str, Episodes | Sequence[Episodes]],
                       metrics: Sequence[str] = EPISODE_METRICS, none_as: Mapping[str, float] | None = None,
                       resamples: int = RESAMPLES, seed: int = SEED, level: float = LEVEL) -> dict[str, Interval]:
    """Each reading (a function of every run's mean figures, e.g. a family's operator time
    to reach 0.90 read off its sweep, or the difference of two families' readings) with
    its interval from bootstrapping episodes through the whole reading: one set of
    resampled episode indices, applied to every run alike (all runs must hold the same
    episodes; draws of a run are pooled per episode), every run's figures recomputed on
    each resample, every reading re-read.

    A reading may have no value (None) on a resample, e.g. the target not reached on
    the sweep: ``unreached`` counts those. ``none_as[name]`` gives such a resample a
    value that orders it (``math.inf`` for a time never reached: more than the sweep
    buys), so the interval is one-sided (``[lo, ∞)``) when more than 2.5 % of the
    resamples do not reach it; a reading not in ``none_as`` leaves those resamples out
    and its interval covers the resamples that have a value (report ``unreached`` beside
    it). A reading may also return ±inf itself (a difference with an unreached side)."""
    named = {name: _one(r) for name, r in runs.items()}
    if not named:
        raise ValueError("no runs to read")
    keys = next(iter(named.values())).keys
    named = {name: r.aligned(keys) for name, r in named.items()}
    names = list(named)
    stacked = np.stack([named[n][m] for n in names for m in metrics], axis=1)  # (episodes, runs x metrics)
    means = resampled_means(stacked, resamples, seed).reshape(resamples, len(names), len(metrics))
    point = stacked.mean(axis=0).reshape(len(names), len(metrics))

    def figures(table: np.ndarray) -> dict[str, dict[str, float]]:
        return {n: dict(zip(metrics, map(float, row))) for n, row in zip(names, table)}

    none_as = none_as or {}
    values = {name: [] for name in readings}
    for b in range(resamples):
        figs = figures(means[b])
        for name, read in readings.items():
            values[name].append(read(figs))
    out = {}
    for name, read in readings.items():
        got = values[name]
        missing = sum(v is None for v in got)
        if name in none_as:
            stats = np.array([none_as[name] if v is None else v for v in got], dtype=float)
        else:
            stats = np.array([v for v in got if v is not None], dtype=float)
        stats = stats[~np.isnan(stats)]
        lo, hi = percentile_interval(stats, level) if len(stats) else (None, None)
        out[name] = Interval(read(figures(point)), lo, hi, missing / resamples, level, resamples)
    return out


def bootstrap_reading(reading: Reading, runs: Mapping[str, Episodes | Sequence[Episodes]],
                      metrics: Sequence[str] = EPISODE_METRICS, none_as: float | None = None,
                      **kw) -> Interval:
    """One reading's interval (:func:`bootstrap_readings`)."""
    return bootstrap_readings({"r": reading}, runs, metrics, None if none_as is None else {"r": none_as}, **kw)["r"]


def difference(a: float | None, b: float | None) -> float | None:
    """a − b of two readings of a time to reach a target, where None is "not reached on
    the sweep" (more time than it buys): +inf when only a is unreached, −inf when only b
    is, None when neither reaches it."""
    if a is None and b is None:
        return None
    if a is None:
        return math.inf
    if b is None:
        return -math.inf
    return a - b


def ratio(a: float | None, b: float | None) -> float | None:
    """a / b of two readings of a time to reach a target (None: not reached): +inf when
    only a is unreached, 0 when only b is, None when neither is or b is 0."""
    if a is None and b is None:
        return None
    if a is None:
        return math.inf
    if b is None:
        return 0.0
    return a / b if b > 0 else None


# -- the reading rule -------------------------------------------------------------------------

def frontier(points: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    """A gate family's operating curve: its (operator time, success) points sorted by
    time, without the ones another point beats on both axes (less or equal time, higher
    success). Whoever uses the gate picks the knob value that does best for the time they
    have, so a dominated point is never what a budget buys, and interpolating through it
    would let a gate's worse settings pull its curve down.

    **The reading rule**, one for every table: "operator time to reach success S" is
    :func:`time_to_reach` and "success at a budget" (the scarce budget: the time at which
    random takeovers reach 0.70) is :func:`success_at`, both linear between the points of
    this frontier. (Before Table II's frontier, the time to 0.90 was read through every
    point in knob order; the frontier is the rule now, and its intervals bootstrap
    episodes through it: :func:`bootstrap_readings`.)"""
    out: list[tuple[float, float]] = []
    for x, y in sorted(points, key=lambda p: (p[0], -p[1])):
        if not out or y > out[-1][1]:
            out.append((x, y))
    return out


def time_to_reach(points: Sequence[tuple[float, float]], target: float) -> float | None:
    """Operator time at which the family's :func:`frontier` first reaches ``target``
    success (linear between its points); None if it never does. Reached at its cheapest
    point already, that point's time (an upper bound: the sweep goes no lower)."""
    pts = frontier(points)
    if pts and pts[0][1] >= target:
        return pts[0][0]
    for (x0, y0), (x1, y1) in pairwise(pts):
        if y0 < target <= y1:
            return x0 + (target - y0) * (x1 - x0) / (y1 - y0)
    return None


interpolate_at = time_to_reach
"""The name Table II first gave :func:`time_to_reach`."""


def success_at(points: Sequence[tuple[float, float]], x: float | None) -> float | None:
    """The frontier's success at operator time ``x`` (None outside the swept range, or
    for no ``x``); more time than the sweep's dearest point buys no less than it."""
    if x is None:
        return None
    pts = frontier(points)
    for (x0, y0), (x1, y1) in pairwise(pts):
        if x0 <= x <= x1:
            return y0 + (x - x0) * (y1 - y0) / (x1 - x0) if x1 > x0 else max(y0, y1)
    if pts and x >= pts[-1][0]:
        return pts[-1][1]
    return None
