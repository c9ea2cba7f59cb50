"""Fitting the novelty gate: embeddings the nav policy produces on the train split."""

from __future__ import annotations

import itertools
import json

import numpy as np

from app.atomic import write_text_atomic
from app.episode import EpisodeRun
from app.gates import DecidedGate
from app.policy_api import Proposal
from app.progress import progress_bar
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from policies.gate.gates import NOVELTY_STATS, fit_novelty_stats
from policies.nav.agent import build_nav_agent


def fit_from_train_split(episodes: int = 150, seed: int = 0, stride: int = 3, nav: str | None = None) -> dict:
    """Fit on every ``stride``-th embedding the nav policy produces while it drives
    train-split episodes on its own."""
    cfg = SimConfig()
    agent = build_nav_agent(nav, cfg)
    features: list[np.ndarray] = []
    steps = itertools.count()

    def keep(proposal: Proposal) -> None:
        if next(steps) % stride == 0 and proposal.features is not None:
            features.append(np.asarray(proposal.features, dtype=np.float64))

    gate = DecidedGate(record=keep)
    env = PointNavEnv(split_episodes("train")[:1], cfg)
    with progress_bar(select_episodes(split_episodes("train"), episodes, seed), total=episodes,
                      desc="novelty: train-split episodes") as bar:
        for ep, s in bar:
            run = EpisodeRun(env, ep, s, agent, gate)
            while not run.done:
                run.decide()
                run.execute(None)
            bar.set_postfix(embeddings=len(features), refresh=False)
    env.close()
    meta = fit_novelty_stats(np.stack(features), NOVELTY_STATS)
    meta.update({"episodes": episodes, "seed": seed, "stride": stride,
                 "command": f"askhelp train novelty --episodes {episodes} --seed {seed}"})
    write_text_atomic(NOVELTY_STATS.with_suffix(".json"), json.dumps(meta, indent=2) + "\n")
    return meta
