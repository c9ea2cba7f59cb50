"""Setting a gate's threshold from the success one needs, or from a help budget.

**Conformal risk control** (Angelopoulos, Bates, Fisch, Lei and Schuster, "Conformal Risk
Control", ICLR 2024). Calibration episodes are run at every threshold of a grid; an
episode's loss at threshold τ is 1 if it failed, 0 if it succeeded. A higher τ asks less,
so the loss should not fall as τ rises; where an episode breaks that (helped less and
succeeded), its loss is raised to the highest loss at any lower τ (the monotone envelope,
never below the real loss). With n calibration episodes and α = 1 - TARGET,

    τ̂ = the largest τ on the grid with  n/(n+1) · mean_i L̃_i(τ) + 1/(n+1) ≤ α.

**Guarantee.** If the calibration episodes and a new episode are exchangeable (drawn the
same way from the same distribution of scenes and episodes), the new episode's expected
loss at τ̂ is at most α: its success probability is at least TARGET, with the least help
the grid allows under that bound. It is a guarantee in expectation over the draw of the
calibration set and the new episode, not for each episode nor for every calibration draw.
The assumption is what can fail: deploy's scenes and test's are drawn by the same
generator in the same (val) style, so they are exchangeable by construction; episodes of
one scene are not independent of each other, so the effective n is smaller than the count;
the transfer split (an office floor) is not exchangeable with deploy and carries no
guarantee. When no τ on the grid meets the bound, none is returned: the target cannot be
certified with these calibration episodes.

**Budget.** ``budget:MIN_PER_100`` turns the rule around: the most help (lowest τ) whose
mean operator time over the same calibration episodes stays within the budget of
operator-minutes per 100 episodes: ThriftyDAgger's rule of setting the threshold at the
quantile of the calibration data that spends the intervention budget, read on operator
time (what the budget is in) instead of the share of states.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def monotone_losses(losses: np.ndarray) -> np.ndarray:
    """(n, m) losses over thresholds ascending: each row's running maximum, the least
    non-decreasing envelope at or above it."""
    return np.maximum.accumulate(np.asarray(losses, dtype=np.float64), axis=1)


def crc_threshold(thresholds: Sequence[float], successes: np.ndarray, target: float) -> tuple[float | None, dict]:
    """The conformal-risk-control threshold for success ``target`` (see the module).

    ``successes``: (n episodes, m thresholds) of 0/1, columns in the order of
    ``thresholds`` (ascending). Returns (τ̂ or None, the figures behind it)."""
    taus = np.asarray(thresholds, dtype=np.float64)
    if np.any(np.diff(taus) <= 0):
        raise ValueError("thresholds must be strictly ascending")
    s = np.asarray(successes, dtype=np.float64)
    if s.ndim != 2 or s.shape[1] != len(taus) or s.shape[0] < 1:
        raise ValueError(f"successes must be (episodes, {len(taus)}), got {s.shape}")
    if not 0.0 < target < 1.0:
        raise ValueError(f"target success must be in (0, 1), got {target}")
    n = s.shape[0]
    alpha = 1.0 - target
    risk = monotone_losses(1.0 - s).mean(axis=0)
    bound = n / (n + 1) * risk + 1.0 / (n + 1)
    ok = np.nonzero(bound <= alpha + 1e-12)[0]  # a bound equal to alpha qualifies, whatever the rounding
    # the envelope is non-decreasing, so the admissible thresholds are a prefix of the grid
    chosen = float(taus[ok.max()]) if len(ok) else None
    return chosen, {"n": n, "alpha": alpha, "risk": risk.round(4).tolist(), "bound": bound.round(4).tolist(),
                    "success": s.mean(axis=0).round(4).tolist()}


def budget_threshold(thresholds: Sequence[float], operator_seconds: np.ndarray, minutes_per_100: float) \
        -> tuple[float | None, dict]:
    """The lowest threshold (the most help) whose mean operator time over the calibration
    episodes is within ``minutes_per_100`` operator-minutes per 100 episodes."""
    taus = np.asarray(thresholds, dtype=np.float64)
    secs = np.asarray(operator_seconds, dtype=np.float64)
    if secs.ndim != 2 or secs.shape[1] != len(taus):
        raise ValueError(f"operator_seconds must be (episodes, {len(taus)}), got {secs.shape}")
    if minutes_per_100 < 0:
        raise ValueError(f"a help budget must be >= 0 operator-minutes per 100 episodes, got {minutes_per_100}")
    per_100 = secs.mean(axis=0) * 100 / 60
    ok = np.nonzero(per_100 <= minutes_per_100)[0]
    chosen = float(taus[ok.min()]) if len(ok) else None
    return chosen, {"operator_minutes_per_100": per_100.round(2).tolist()}
