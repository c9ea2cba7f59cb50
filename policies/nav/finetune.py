"""Fine-tuning the nav policy on the help it got (HG-DAgger): the train split's expert
data plus every intervention so far, each helped step labelled with the helper's action.

An intervention episode is replayed whole, so that the policy's memory at each helped
step is the one it had when it asked; the loss is taken on the helped steps only (the
steps the robot drove carry no label: nobody said what it should have done there). The
train data stays in the mix so that what the policy could do before is not forgotten.
"""

from __future__ import annotations

import hashlib
import json
import pickle
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import torch

from app.episode.interventions import InterventionSet
from app.scenarios.bundled import split_episodes
from app.sim.config import SimConfig
from app.tools.atomic import save_atomic
from app.tools.sealed import refuse_sealed_episodes
from app.tools.setting_field import setting
from policies.checkpoint_io import jsonable
from policies.nav.checkpoint import load_checkpoint, save_checkpoint
from policies.nav.imitation import train_epochs
from policies.nav.imitation_config import ImitationConfig
from policies.nav.rollouts import Trajectory, collect
from policies.resources import shown_path


@dataclass
class FinetuneConfig:
    """The settings of a fine-tune (``askhelp improve`` and its tests)."""

    train_episodes: int = setting(300, "expert-driven train episodes kept in the mix (a third of the train split)",
                                  min=0)
    epochs: int = setting(3, "epochs over train data plus interventions", min=1)
    intervention_repeats: int = setting(2, "times each intervention episode is seen per epoch: the help is a "
                                           "few thousand steps next to tens of thousands of train frames", min=1)
    lr: float = setting(1e-4, "AdamW step size (a third of training's: the weights are already good)", min=0.0)
    weight_decay: float = 1e-5
    inflection_weight: float = 3.0
    augment: float = 1.0
    frames_per_batch: int = 2048
    max_rollout_steps: int = 300
    seed: int = setting(0, "seed of the train draws, the batches and the augmentation")
    workers: int = setting(2, "processes that collect the train data", min=1)
    num_envs: int = 8
    threads: int = 2
    sim: SimConfig = SimConfig()

    def imitation(self) -> ImitationConfig:
        """The training loop's settings (it is the imitation loop, on other data)."""
        return replace(ImitationConfig(), lr=self.lr, weight_decay=self.weight_decay,
                       inflection_weight=self.inflection_weight, augment=self.augment,
                       frames_per_batch=self.frames_per_batch, threads=self.threads, sim=self.sim)


def intervention_trajectories(folders: Sequence[str | Path]) -> list[Trajectory]:
    """Every stored episode of the folders, labelled on its helped steps."""
    out = []
    for ep in InterventionSet.open(folders).episodes():
        helped = ep.helped
        labels = np.where(helped, ep.helper_action, 0).astype(np.int64)
        out.append(Trajectory(f"{ep.origin}:{ep.episode_id}", np.ascontiguousarray(ep.rgb),
                              ep.pointgoal.astype(np.float32), ep.prev_action.astype(np.int64), labels,
                              ep.success, helped.astype(np.float32)))
    return out


def train_data(cfg: FinetuneConfig, cache: Path) -> list[Trajectory]:
    """Expert-driven train episodes (behaviour cloning data), collected once per settings
    and kept in ``cache`` (a working file, not a result)."""
    if cfg.train_episodes == 0:
        return []
    key = hashlib.sha1(json.dumps([cfg.train_episodes, cfg.seed, cfg.max_rollout_steps, asdict(cfg.sim)],
                                  default=str).encode()).hexdigest()[:12]
    path = cache / f"train-data-{key}.pkl"
    if path.exists():
        with path.open("rb") as f:
            return pickle.load(f)
    rng = np.random.default_rng([cfg.seed, 7])
    episodes = split_episodes("train")
    refuse_sealed_episodes(episodes, "fine-tuning the nav policy")  # by label: a copy of the files too
    pool = [episodes[i] for i in rng.permutation(len(episodes))[: cfg.train_episodes]]
    seeds = [int(s) for s in rng.integers(0, 2**31 - 1, len(pool))]
    data = collect(pool, seeds, None, 1.0, cfg.sim, cfg.max_rollout_steps, cfg.workers, cfg.num_envs)
    cache.mkdir(parents=True, exist_ok=True)
    save_atomic(path, lambda f: pickle.dump(data, f, protocol=pickle.HIGHEST_PROTOCOL))
    return data


def finetune(base: str | Path, interventions: Sequence[str | Path], out: str | Path, cfg: FinetuneConfig,
             cache: Path, command: str | None = None, extra: dict | None = None) -> dict:
    """Fine-tune checkpoint ``base`` on the train data plus ``interventions``; write ``out``
    and its card. Returns the training record."""
    t0 = time.time()
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    helped = intervention_trajectories(interventions)
    if not helped:
        raise ValueError("no interventions to learn from: no step in these folders was helped")
    data = train_data(cfg, cache) + helped * cfg.intervention_repeats
    policy = load_checkpoint(base)
    opt = torch.optim.AdamW(policy.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    history = train_epochs(policy, opt, data, cfg.epochs, cfg.imitation(), rng, "finetune")
    policy.eval()
    record = {
        "command": command, "base": shown_path(base), "config": jsonable(asdict(cfg)),
        "interventions": {"folders": [str(f) for f in interventions], "episodes": len(helped),
                          "helped_steps": int(sum(t.label_mask.sum() for t in helped)),
                          "stored_steps": int(sum(len(t) for t in helped))},
        "train_episodes": cfg.train_episodes, "history": history, "wall_time_s": round(time.time() - t0, 1),
        **(extra or {}),
    }
    save_checkpoint(policy, out, record)
    return record


def tiny_finetune_config() -> FinetuneConfig:
    """Seconds, for tests: a few train episodes, one epoch."""
    return FinetuneConfig(train_episodes=2, epochs=1, max_rollout_steps=40, workers=1, num_envs=2,
                          frames_per_batch=256, lr=1e-3, threads=1)
