"""Fitting the novelty gate: embeddings the nav policy produces on the train split."""

from __future__ import annotations

import json

import numpy as np

from app import executors
from app.episode.loop import EpisodeRun
from app.executors.files import recording
from app.roles.gates import DecidedGate
from app.roles.protocols import Proposal
from app.scenarios.bundled import split_episodes
from app.scenarios.loader import Episode
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.tools.atomic import write_text_atomic
from app.tools.progress import progress_bar
from app.tools.sealed import refuse_sealed_episodes
from policies.gate.gates import NOVELTY_STATS, fit_novelty_stats
from policies.nav.agent import build_nav_agent

_FITTER: dict = {}
"""One nav agent and one environment per process, reused across its episodes."""


def episode_embeddings(nav: str | None, planned: tuple[Episode, int]) -> list[np.ndarray | None]:
    """The nav policy's embedding at every step of one autonomous episode (None where a
    proposal had none), in step order; pure in (nav, episode, seed)."""
    if _FITTER.get("nav", ()) != nav:
        cfg = SimConfig()
        _FITTER.update(nav=nav, agent=build_nav_agent(nav, cfg), env=PointNavEnv(split_episodes("train")[:1], cfg))
    seen: list[np.ndarray | None] = []

    def keep(proposal: Proposal) -> None:
        seen.append(proposal.features)

    episode, seed = planned
    run = EpisodeRun(_FITTER["env"], episode, seed, _FITTER["agent"], DecidedGate(record=keep))
    while not run.done:
        run.decide()
        run.execute(None)
    return seen


def fit_from_train_split(episodes: int = 150, seed: int = 0, stride: int = 3, nav: str | None = None,
                         workers: int = 1) -> dict:
    """Fit on every ``stride``-th embedding the nav policy produces while it drives
    train-split episodes on its own. The stride runs over the steps of all episodes in
    their planned order, so the embeddings kept are the same however many workers, or
    machines, drove the episodes."""
    executor = executors.current(workers)
    sent = None
    if executor.remote:
        with recording() as sent:
            build_nav_agent(nav, SimConfig())
    pool = split_episodes("train")
    refuse_sealed_episodes(pool, "fitting the novelty gate (askhelp train novelty)")  # by label: a copy too
    plan = select_episodes(pool, episodes, seed)
    features: list[np.ndarray] = []
    step = 0  # over all episodes' steps, in plan order
    with progress_bar(total=episodes, desc="novelty: train-split episodes") as bar:
        for seen in executor.map(episode_embeddings, nav, plan, chunk_size=4, files=sent):
            features += [np.asarray(f, dtype=np.float64) for f in seen[-step % stride::stride] if f is not None]
            step += len(seen)
            bar.update(1)
            bar.set_postfix(embeddings=len(features), refresh=False)
    meta = fit_novelty_stats(np.stack(features), NOVELTY_STATS)
    meta.update({"episodes": episodes, "seed": seed, "stride": stride,
                 "command": f"askhelp train novelty --episodes {episodes} --seed {seed}"})
    write_text_atomic(NOVELTY_STATS.with_suffix(".json"), json.dumps(meta, indent=2) + "\n")
    return meta
