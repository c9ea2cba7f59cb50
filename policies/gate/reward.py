"""The interaction policy's reward, the paper's Eq. 2-4, in one place.

    r*_t = s * [goal reached at t] + d*_t - lambda*_t                         (Eq. 2)
    d*_t = sum_{i=0..t} (d_t - d_{t-1}) / (1 + i * lambda_d)                  (Eq. 3, as printed)
    lambda*_t = lambda_h * (1 - c_t) * h_t / (h_t + a_t)  if help requested   (Eq. 4)
              = 0                                         otherwise

Reading of Eq. 3. As printed, with d the distance to the goal, d_t - d_{t-1} is
negative when the robot gets closer, so the term would reward moving away; askhelp
flips the sign so that progress is rewarded. The summand does not depend on the
summation index i, so the printed sum is the step's progress times a weight that
accumulates hyperbolically discounted terms over the episode so far:

    d*_t = (d_{t-1} - d_t) * W_t,   W_t = sum_{i=0..t} 1 / (1 + i * lambda_d),   lambda_d = 0.9

(W_1 = 1.53, W_10 = 3.5, W_100 = 6.0: the weight grows like log t, so progress late in
an episode, where the frozen policy tends to get lost, is worth more.) This is
``distance_mode="cumulative"``, the default. Two other readings are kept as switches:

- ``"per_step"``, the non-cumulative ablation: d*_t = d_{t-1} - d_t (Habitat's
  PointNav distance reward).
- ``"progress_sum"``: d*_t = sum_{i=1..t} (d_{i-1} - d_i) / (1 + i * lambda_d), the
  *accumulated* discounted progress paid again at every step. It was the first
  reading tried and is not the default: because it keeps paying for past progress
  each step, a longer episode earns more, so ending an episode early (by asking
  the expert, who finishes fast) is penalised, the opposite of the paper's intent.

h_t and a_t are the human and agent action counts up to and including step t, and c_t
the certainty of the gate's own distribution when it acted (computed at collection).

Help a person gives (sustained takeovers, :mod:`app.roles.takeover`) also costs a context
switch each time control passes to them, which Eq. 4 does not see: a gate that asks
for 30 one-step takeovers pays the same as one that asks for three of ten steps. The
extension charges a per-handover cost lambda_s at the step a takeover opens:

    r*_t = s * [goal reached at t] + d*_t - lambda*_t - lambda_s * o_t        (Eq. 2, extended)
    o_t  = 1 if the helper drives at t and did not at t-1, else 0

(lambda_s = 0 is the paper's reward.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RewardConfig:
    success_reward: float = 2.5
    """s; Habitat's PointNav success reward."""
    lambda_d: float = 0.9
    """Hyperbolic discount of the distance reward (the paper's 0.9)."""
    lambda_h: float = 0.5
    """Weight of the interaction penalty (the paper's Table I: 0, 0.5, 1)."""
    distance_mode: str = "cumulative"
    """"cumulative" (Eq. 3 as read above), "per_step" (the ablation) or "progress_sum"."""
    lambda_s: float = 0.0
    """Cost of each handover (a takeover opening), the extension above; 0: the paper's reward."""


def interaction_rewards(progress: np.ndarray, asked: np.ndarray, certainty: np.ndarray, success: bool,
                        cfg: RewardConfig) -> np.ndarray:
    """Per-step rewards r*_t of one episode.

    progress[t] = d_{t-1} - d_t (geodesic metres gained at step t, t = 1..T, index 0 = step 1);
    asked[t] = whether help was requested at step t; certainty[t] = c_t.
    """
    T = len(progress)
    progress = np.asarray(progress, dtype=np.float64)
    i = np.arange(1, T + 1, dtype=np.float64)
    if cfg.distance_mode == "cumulative":
        weight = np.cumsum(1.0 / (1.0 + np.arange(0, T + 1) * cfg.lambda_d))[1:]  # W_t, t = 1..T
        d_star = progress * weight
    elif cfg.distance_mode == "per_step":
        d_star = progress
    elif cfg.distance_mode == "progress_sum":
        d_star = np.cumsum(progress / (1.0 + i * cfg.lambda_d))
    else:
        raise ValueError(f"unknown distance_mode {cfg.distance_mode!r}")
    asked = np.asarray(asked, dtype=bool)
    h = np.cumsum(asked)  # human actions so far, this step included
    ratio = h / i  # h_t / (h_t + a_t)
    penalty = np.where(asked, cfg.lambda_h * (1.0 - np.asarray(certainty, dtype=np.float64)) * ratio, 0.0)
    reward = d_star - penalty
    if cfg.lambda_s:
        opened = asked & ~np.concatenate([[False], asked[:-1]])  # o_t
        reward = reward - cfg.lambda_s * opened
    if success and T:
        reward[-1] += cfg.success_reward
    return reward
