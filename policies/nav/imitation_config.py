"""The settings of ``askhelp train nav`` (imitation learning of the navigation policy).

Kept apart from the training code, and free of torch, so that the command line can
read these fields (defaults, help, limits) for its options without importing torch.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from app.sim.config import SimConfig
from app.tools.setting_field import setting

if TYPE_CHECKING:
    from policies.nav.network import NavNetConfig


def _nav_net_config() -> NavNetConfig:
    from policies.nav.network import NavNetConfig

    return NavNetConfig()


@dataclass
class ImitationConfig:
    """Every setting of ``askhelp train nav``."""

    split: str = "train"
    """Scenes to learn from. Only the train split: val and transfer stay unseen (and so it
    is no command-line option)."""
    out: str = setting("policies/checkpoints/nav.pt", "final checkpoint (card written beside it)")
    work_dir: str = setting("runs/train-nav", "datasets and per-stage checkpoints, for resume")
    seed: int = setting(0, "seed of the episode draws, the rollouts and the weights")
    workers: int = setting(2, "rollout processes", min=1)
    num_envs: int = setting(8, "environments stepped in lock-step per rollout process (the learner runs batched)",
                            min=1)
    bc_episodes: int = setting(900, "expert-driven episodes for behaviour cloning (900: every train episode once)",
                               min=1)
    bc_epochs: int = setting(8, "epochs of behaviour cloning", min=1)
    dagger_rounds: int = setting(2, "DAgger rounds after behaviour cloning", min=0)
    dagger_episodes: int = setting(450, "learner-driven, expert-labelled episodes per DAgger round", min=1)
    dagger_betas: tuple[float, ...] = setting((0.3, 0.1, 0.0), "per DAgger round, the chance that the expert's "
                                              "action is executed instead of the learner's (repeat per round; "
                                              "the last one holds for later rounds)", min=0.0, max=1.0)
    dagger_epochs: int = setting(2, "epochs over the aggregated dataset after each DAgger round", min=1)
    max_rollout_steps: int = setting(300, "rollouts are cut here so that a lost learner does not flood the data",
                                     min=1)
    frames_per_batch: int = setting(2048, "whole episodes are packed into a batch up to about this many frames",
                                    min=1)
    lr: float = setting(3e-4, "AdamW step size", min=0.0)
    weight_decay: float = setting(1e-5, "AdamW weight decay", min=0.0)
    inflection_weight: float = setting(3.0, "loss weight on steps where the expert's action changes", min=0.0)
    """Wijmans et al. (EmbodiedQA): rare turns and stops are not drowned out by long runs
    of move_forward."""
    augment: float = setting(1.0, "strength of the per-episode colour jitter (0 turns it off)", min=0.0)
    threads: int = setting(2, "torch threads", min=1)
    net: NavNetConfig = field(default_factory=_nav_net_config)
    sim: SimConfig = field(default_factory=SimConfig)
