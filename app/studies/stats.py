"""The statistics of a study report: intervals over participants and paired tests.

A study's unit of replication is the participant, not the episode: two episodes of one
person are not independent evidence. So every interval here resamples participants,
and every comparison pairs one participant's value under one condition with the same
participant's value under another (Wilcoxon signed-rank), or models the participant
as a random intercept (the mixed model for success).

Each function returns its result with the test's name and a note; data that a test
cannot use (no pairs, all differences zero, a singular fit) gives a result with no
p-value and a note that says why, never an exception, so a study in progress still
gets a report. scipy and statsmodels are imported inside the functions: the
console and the command line start without them.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.measures.intervals import Interval

CONFIDENCE = 0.95
BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 0
"""Every interval draws its resamples from a fresh ``numpy.random.default_rng(0)``, so the
same recording gives the same report, and each interval can be recomputed on its own."""


def bootstrap_mean(values: Sequence[float], resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED,
                   confidence: float = CONFIDENCE) -> Interval:
    """The mean of per-participant values with a percentile bootstrap interval.

    Procedure (so that it can be checked independently): ``rng =
    numpy.random.default_rng(seed)``; ``idx = rng.integers(0, n, size=(resamples, n))``;
    the resampled means are ``values[idx].mean(axis=1)``; the interval is their
    ``numpy.percentile`` at 2.5 and 97.5 (default linear interpolation). ``values`` come
    in participant-id order, so the same participants give the same interval.

    A percentile bootstrap over a handful of participants is narrower than it should
    be (it cannot see variation no participant showed); with fewer than about ten
    participants read it as a description of these participants, not a population."""
    x = np.asarray(list(values), dtype=float)
    n = len(x)
    if n == 0:
        return Interval(None, None, None, n=0, note="no participant has a value")
    mean = float(x.mean())
    sd = float(x.std(ddof=1)) if n > 1 else None
    if n == 1:
        return Interval(mean, None, None, n=1, note="one participant: no interval")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, n, size=(resamples, n))
    means = x[idx].mean(axis=1)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(means, [tail, 100 - tail])
    return Interval(mean, float(low), float(high), n=n, sd=sd, level=confidence, resamples=resamples)


@dataclass(frozen=True)
class TestResult:
    """One test: its name, what it estimates, and its p-value, or a note why there is none."""

    test: str
    n: int
    """Participants (or episodes, for the mixed model) the test used."""
    estimate: float | None = None
    statistic: float | None = None
    p: float | None = None
    note: str = ""


WILCOXON = "Wilcoxon signed-rank"


def wilcoxon_paired(a: Sequence[float], b: Sequence[float]) -> TestResult:
    """Paired differences ``a - b`` (one per participant) tested against zero, two-sided.

    Zero differences are dropped (Wilcoxon's own treatment). scipy picks the method:
    exact for up to 50 pairs without ties, the exact sign-flip distribution over all
    2^n signs for up to 13 pairs with tied ranks, the normal approximation beyond; the
    name says which. The estimate is the mean difference over every pair, zeros
    included."""
    from scipy import stats

    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    if len(d) == 0:
        return TestResult(WILCOXON, 0, note="no participant has values under both conditions")
    estimate = float(d.mean())
    nonzero = d[np.abs(d) > 1e-12]
    n = len(nonzero)
    if n == 0:
        return TestResult(WILCOXON, len(d), estimate,
                          note=f"all {len(d)} differences are zero: there is nothing to test")
    ties = len(np.unique(np.round(np.abs(nonzero), 9))) < n
    method = "exact" if n <= 50 and not ties else ("exact by sign flips (tied ranks)" if n <= 13
                                                  else "normal approximation")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = stats.wilcoxon(nonzero)
    p = float(res.pvalue)
    notes = []
    if n < len(d):
        notes.append(f"{len(d) - n} zero difference(s) dropped")
    if len(np.unique(np.round(nonzero, 9))) == 1 and n > 1:
        notes.append("every difference is the same: the test sees only their sign")
    smallest = 2.0 / 2 ** n
    if method != "normal approximation" and smallest > 0.05:
        notes.append(f"with {n} pair(s) no two-sided p below {smallest:.3g} is possible")
    if not math.isfinite(p):
        return TestResult(f"{WILCOXON}, {method}", n, estimate, note="; ".join(notes + ["no p-value"]))
    return TestResult(f"{WILCOXON}, {method}", n, estimate, float(res.statistic), p, "; ".join(notes))


def repeated_measures(columns: Sequence[Sequence[float]], labels: Sequence[str]) -> TestResult:
    """Whether k within-participant levels (positions in the order, blocks) differ:
    ``columns[j][i]`` is participant i's value at level j, only participants with every
    level. Two levels: Wilcoxon signed-rank on first minus second; three or more: the
    Friedman test (scipy)."""
    from scipy import stats

    k = len(columns)
    if k < 2:
        return TestResult("", 0, note="one level only: nothing to compare")
    if k == 2:
        res = wilcoxon_paired(columns[0], columns[1])
        return TestResult(f"{res.test} ({labels[0]} - {labels[1]})", res.n, res.estimate, res.statistic, res.p,
                          res.note)
    x = np.asarray(columns, dtype=float)
    n = x.shape[1]
    name = "Friedman"
    if n < 2:
        return TestResult(name, n, note="fewer than two participants have every level")
    if np.all(np.ptp(x, axis=0) < 1e-12):
        return TestResult(name, n, note="every participant has the same value at every level: nothing to test")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = stats.friedmanchisquare(*x)
    if not math.isfinite(float(res.pvalue)):
        return TestResult(name, n, note="no p-value (the ranks are all tied)")
    return TestResult(f"{name} chi-square", n, None, float(res.statistic), float(res.pvalue),
                      "large-sample chi-square; rough with few participants" if n < 10 else "")


MIXED = "linear mixed model: success ~ condition + (1 | participant), REML, Wald z"


def mixed_success(participants: Sequence[str], conditions: Sequence[str], success: Sequence[float],
                  reference: str, other: str) -> TestResult:
    """The difference in success (``other`` minus ``reference``, as a probability) with
    a random intercept per participant, fitted on the episodes (statsmodels MixedLM).

    A linear probability model rather than a logistic one: statsmodels' binomial mixed
    model is Bayesian (variational) and gives no p-value, and the linear model's
    coefficient reads directly as the change in success rate. The fit starts with
    Powell's method and refines with L-BFGS; L-BFGS alone stalls at zero variance,
    which is where small studies often are."""
    from statsmodels.regression.mixed_linear_model import MixedLM

    cond = np.asarray(conditions, dtype=object)
    keep = (cond == reference) | (cond == other)
    y = np.asarray(success, dtype=float)[keep]
    groups = np.asarray(participants, dtype=object)[keep]
    treated = (cond[keep] == other).astype(float)
    n, n_groups = len(y), len(set(groups))
    if treated.min(initial=1.0) == treated.max(initial=0.0):
        return TestResult(MIXED, n, None, note="episodes under only one of the two conditions")
    raw = float(y[treated == 1].mean() - y[treated == 0].mean())
    if n_groups < 2:
        return TestResult(MIXED, n, raw, note="fewer than two participants: no participant variance to model")
    if np.ptp(y[treated == 1]) == 0 and np.ptp(y[treated == 0]) == 0:
        outcome = "; ".join(f"{c}: {'all succeeded' if y[treated == t][0] else 'all failed'}"
                            for c, t in ((reference, 0), (other, 1)))
        return TestResult(MIXED, n, raw, note=f"every episode of each condition had the same outcome ({outcome}): "
                                              "the model has no residual variance and cannot be fitted (singular); "
                                              "the estimate is the raw difference")
    # Arrays, not a formula over the names: a recorded condition may be called anything.
    exog = np.column_stack([np.ones(n), treated])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            fit = MixedLM(y, exog, groups=groups).fit(reml=True, method=["powell", "lbfgs"])
        except (np.linalg.LinAlgError, ValueError, ArithmeticError, RuntimeError) as exc:
            return TestResult(MIXED, n, raw, note=f"the fit failed ({exc}); the estimate is the raw difference")
    messages = {str(w.message) for w in caught}
    est, se, p = (float(np.asarray(v)[1]) for v in (fit.params, fit.bse, fit.pvalues))
    if not fit.converged or not all(map(math.isfinite, (est, se, p))) or se <= 0:
        return TestResult(MIXED, n, raw, note="singular fit or no convergence: no p-value; the estimate is the raw "
                                              "difference")
    notes = []
    group_var = float(np.asarray(fit.cov_re).ravel()[0])
    if group_var < 1e-6 * max(float(fit.scale), 1e-12) or any("boundary" in m for m in messages):
        notes.append("participant variance estimated at zero (boundary): participants did not differ beyond "
                     "chance, and the model reduces to a plain regression")
    if n_groups < 10:
        notes.append(f"Wald z with {n_groups} participants: p is optimistic")
    return TestResult(MIXED, n, est, est / se, p, "; ".join(notes))


def holm(pvalues: Sequence[float | None]) -> list[float | None]:
    """Holm's step-down adjustment over the tests that have a p-value (None stays None):
    the k comparisons of one metric then keep the chance of any false positive at 5 %."""
    idx = [i for i, p in enumerate(pvalues) if p is not None]
    out: list[float | None] = [None] * len(pvalues)
    if not idx:
        return out
    from statsmodels.stats.multitest import multipletests

    adjusted = multipletests([pvalues[i] for i in idx], method="holm")[1]
    for i, p in zip(idx, adjusted, strict=True):
        out[i] = float(p)
    return out
