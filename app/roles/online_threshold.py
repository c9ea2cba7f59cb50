"""A threshold that keeps a success rate online, for any sequence of episodes.

Why: a threshold calibrated once (split conformal on deploy) keeps its promise only on
episodes exchangeable with the calibration episodes, and a new building is exactly where
they are not. Adaptive conformal inference (Gibbs and Candès, NeurIPS 2021) instead moves
the threshold after every outcome, and bounds the long-run error rate for *every*
sequence, shifted or adversarial. This is that rule on a gate's ask threshold ``tau``: the
gate asks for help when its score exceeds ``tau``, so a lower ``tau`` asks more.

After each finished episode, with ``alpha = 1 - target`` and ``err = 1`` for a failure::

    tau <- min(tau + eta * (alpha - err), hi)

A failure lowers the threshold by ``eta * (1 - alpha)`` (ask more), a success raises it by
``eta * alpha`` (ask less); ``hi`` is where the gate never asks.

**The bound.** Assume that an episode played at a threshold at or below ``lo`` succeeds
(at ``lo`` the gate hands every step to the helper; the shortest-path expert then reaches
the goal). Then ``tau`` never falls below ``lo - eta * (1 - alpha)``: below ``lo`` no
episode fails, so the threshold only rises there. Summing the updates (a clipped step at
``hi`` only ever rises less), after any ``T`` episodes::

    failures / T  <=  alpha + (tau_1 - lo + eta) / (eta * T)

for every sequence of episodes and outcomes, whatever chose them (:func:`failure_bound`).

**What it does not promise.** Nothing about a single episode, nor about a short run: the
slack term shrinks as ``1 / T`` (with the defaults, a few points after 1,000 episodes, about
ten after 200). It bounds failures from above only: it does not promise to ask as little
as possible, and a run can succeed more often than asked (the threshold then sits at
``hi``). If the assumption fails (a helper who fails even when driving every step), the
bound fails with it, by at most that helper's own failure rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class OnlineThreshold:
    """The threshold in force and its update rule; one per stream of episodes."""

    target: float
    """The success rate to keep (1 - alpha)."""
    start: float
    """The threshold of the first episode (a deploy calibration)."""
    step: float
    """``eta``: how far one outcome moves the threshold."""
    lo: float
    """At or below it the gate asks at every step."""
    hi: float
    """At or above it the gate never asks."""

    def __post_init__(self) -> None:
        if not 0.0 < self.target < 1.0:
            raise ValueError(f"a success target must be between 0 and 1, got {self.target:g}")
        if not self.step > 0.0:
            raise ValueError(f"the step of an online threshold must be positive, got {self.step:g}")
        if not self.lo < self.hi:
            raise ValueError(f"the threshold's range is empty: [{self.lo:g}, {self.hi:g}]")
        if not math.isfinite(self.start):
            raise ValueError("the threshold must start at a number")
        self.tau = min(max(self.start, self.lo), self.hi)
        self.episodes = 0
        self.failures = 0

    @property
    def alpha(self) -> float:
        return 1.0 - self.target

    @property
    def asks_always(self) -> bool:
        """Whether the threshold is at or below ``lo``: the gate then asks at every step,
        which the bound's assumption rests on."""
        return self.tau <= self.lo

    def update(self, success: bool) -> float:
        """Take one finished episode's outcome; the threshold for the next one."""
        err = 0.0 if success else 1.0
        self.tau = min(self.tau + self.step * (self.alpha - err), self.hi)
        self.episodes += 1
        self.failures += int(not success)
        return self.tau

    def bound(self) -> float:
        """The most the failure rate so far can exceed ``alpha`` by (:func:`failure_bound`)."""
        return failure_bound(self.start, self.lo, self.step, max(1, self.episodes))


def failure_bound(start: float, lo: float, step: float, episodes: int, alpha: float = 0.0) -> float:
    """``alpha + (start - lo + step) / (step * episodes)``: the long-run failure rate's
    bound after ``episodes`` episodes, for any sequence (module docstring)."""
    return alpha + (max(start, lo) - lo + step) / (step * episodes)


def default_step(start: float, lo: float, hi: float, episodes: int = 1000, slack: float = 0.05) -> float:
    """The step that makes the bound's slack at most ``slack`` after ``episodes`` episodes:
    set from the bound alone, so no split's outcomes choose it. A start at the range's foot
    would give no step at all, so the distance counted is at least a twentieth of the range."""
    return max(max(start, lo) - lo, (hi - lo) / 20) / (slack * episodes - 1)
