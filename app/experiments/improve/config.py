"""The settings of ``askhelp improve`` (one dataclass, each field's why beside it) and
the tiny budgets its smoke run and tests use."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from app.sim.config import SimConfig


@dataclass
class ImproveConfig:
    """Every setting of ``askhelp improve``."""

    rounds: int = 3
    split: str = "deploy"
    gate: str = "default"
    """The gate deployed in round 1 (``default``: the console's, with its takeovers)."""
    takeover: str | None = None
    """How help lasts once asked; None: the default gate's (per-step for any other gate)."""
    nav: str = ""
    """The nav checkpoint of round 0 (empty: the shipped one)."""
    episodes_per_round: int = 200
    """Deploy episodes per round, each used once until the split is spent (600: 3 rounds)."""
    seed: int = 0
    eval_split: str = "val"
    eval_episodes: int = 200
    eval_seed: int = 0
    train_eval_episodes: int = 100
    refit_steps: int = 100_000
    """PPO steps re-fitting the gate each round (the shipped gates had 250k from scratch)."""
    refit_lambda_h: float | None = None
    """λ_h of the re-fit's reward (Eq. 4); None: the one on the gate's card. A re-fit at
    the card's λ_h = 1 learns to spend the better nav policy on asking (its sampled
    decisions asked 0.29 to 0.58 of the steps on deploy, round 0's 0.22), because a
    confident ask costs almost nothing at λ_h of order 1 (README, the λ_h sweep)."""
    stop_check: bool = False
    """Every round's gate, round 0's included, is run with :class:`app.roles.gates.StopCheck`
    (it also asks when the nav policy would stop short of the goal), and re-fitted with
    it on, so that PPO learns the rest of the asking."""
    stop_check_thresholds: tuple[float, ...] = (0.95, 0.97)
    """With the stop check, the greedy thresholds tried beyond ``operating_points`` (the
    check catches the failures that held the cheap points back, so the cheapest point
    still reaching the target can lie beyond 0.9). The default is the grid the first
    stop-check run used, so that its command still reproduces it."""
    finetune_from: str = "previous"
    """The weights each round's fine-tune starts from: ``previous`` (the last round's nav
    policy) or ``round0`` (what shipped, as DAgger retrains on the aggregate: every round
    then learns from the train data and every intervention so far in one go, instead of
    adding epochs on top of the last round's)."""
    nav_selection_episodes: int = 0
    """When > 0, a round's fine-tuned nav policy replaces the last round's only if, alone,
    it succeeds at least as often on this many deploy episodes (seed ``seed + 2000``, the
    same episodes every round); otherwise the round keeps the last round's nav policy and
    re-fits the gate to it. One round of cloning can move the policy down as well as up
    (the λ_h = 2 run's round 3 fell from 0.59 to 0.35 alone on val, and from 0.84 to 0.73
    on train, with its fine-tune's losses like round 2's), and a gate re-fitted to a worse
    policy asks more. 0: every round keeps its fine-tune, as the earlier runs did."""
    target_success: float = 0.92
    """The success a gate's operating point must reach on deploy's calibration episodes
    (a margin above the 0.90 it is judged at on val)."""
    operating_points: tuple[str, ...] = ("", ":greedy:ask=0.3", ":greedy:ask=0.5", ":greedy:ask=0.6",
                                         ":greedy:ask=0.7", ":greedy:ask=0.8", ":greedy:ask=0.9")
    """How the gate may be run, as learned-gate spec suffixes ("": its sampled decisions;
    greedy, asking above P(ask) = P, handing back below it)."""
    calibration_episodes: int = 100
    workers: int = 2
    max_steps: int = SimConfig.max_episode_steps
    work_dir: str = "runs/improve"
    out: str = "results"
    finetune: dict = field(default_factory=dict)
    """Overrides of policies.nav.finetune.FinetuneConfig (tests shrink it)."""
    gate_overrides: dict = field(default_factory=dict)
    """Overrides of the gate's PPO settings for the re-fit (tests shrink it)."""


FINETUNE_FROM = ("previous", "round0")
"""Where each round's fine-tune may start (``ImproveConfig.finetune_from``)."""


def tiny_improve_config(cfg: ImproveConfig) -> ImproveConfig:
    """Budgets for a smoke run and the tests: a few short episodes per stage."""
    return replace(cfg, episodes_per_round=min(cfg.episodes_per_round, 4), eval_episodes=3, train_eval_episodes=2,
                   nav_selection_episodes=min(cfg.nav_selection_episodes, 2),
                   calibration_episodes=2, operating_points=("", ":greedy:ask=0.5"),
                   refit_steps=400, workers=1, max_steps=60,
                   finetune={"train_episodes": 2, "epochs": 1, "max_rollout_steps": 40, "num_envs": 2,
                             "frames_per_batch": 256, "lr": 1e-3, "threads": 1},
                   gate_overrides={"num_envs": 4, "episodes_per_iteration": 4, "minibatch_size": 128,
                                   "update_epochs": 2})
