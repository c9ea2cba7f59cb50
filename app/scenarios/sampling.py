"""Which episodes a run plays, and the seed each one gets.

A run is a seeded shuffle of a split's pooled episodes, and each episode's seed is
derived from (run seed, its position in the run), never from the episode itself: the
headless runner, the console, study protocols and the novelty fit all draw through
here, so the same ``--seed`` means the same episodes and the same random draws in all
of them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from app.scenarios.loader import Episode, ScenarioError


def select_episodes(episodes: Sequence[Episode], n: int, seed: int) -> list[tuple[Episode, int]]:
    """``n`` (episode, episode seed) pairs: a seeded shuffle, cycled if ``n`` exceeds the pool."""
    if not episodes:
        raise ScenarioError("no episodes to run")
    rng = np.random.default_rng(seed)
    out: list[tuple[Episode, int]] = []
    while len(out) < n:
        for idx in rng.permutation(len(episodes)):
            if len(out) == n:
                break
            out.append((episodes[idx], len(out)))
    return [(ep, episode_seed(seed, i)) for ep, i in out]


def episode_seed(run_seed: int, index: int) -> int:
    return int(np.random.SeedSequence([run_seed, index]).generate_state(1)[0])
