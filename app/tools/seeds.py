"""Salts that give each stochastic role its own random stream from one episode seed.

Every episode has a single seed, and the agent, the gate and anything else that draws
random numbers during it seed their generators from it. Mixed with the same number
they would draw the same stream, so a random gate's coin flips would move in step with
a sampling agent's action draws and the two could not be varied independently. Each
role mixes in its own salt (``default_rng([seed, SALT])``) instead; the random agent
alone draws from the bare seed. The values are what earlier runs used: changing one
changes every result that role has produced.
"""

from __future__ import annotations

NAV_AGENT_SALT = 0x4E41
"""The nav policy's sampled actions (``nav:sample``), in the runner and in batched rollouts."""

RANDOM_GATE_SALT = 0x9A7E
"""The random gate's per-step coin flips (``random:P``)."""

LEARNED_GATE_SALT = 0x6A7E
"""The learned gate's sampled decisions, at evaluation (``learned``) and in PPO rollouts."""


HELPER_SLIP_SALT = 0x5117
"""A slipping helper's wrong keys (``expert:wrong=P``)."""


def draw_seed(seed: int, salt: int, draw: int = 0) -> list[int]:
    """The seed of one role's stream in one episode. ``draw`` K > 0 picks an independent
    stream over the same episodes (``random:P:draw=K``, ``learned:...:draw=K``); draw 0
    keeps the two-part seed every earlier run used."""
    return [seed, salt] if draw == 0 else [seed, salt, draw]
