"""Autonomous agents for the headless runner, and the registry that builds them by name.

The built-ins (``random``, ``expert``) register here; the learned navigation policy is an
``askhelp.agents`` entry point declared by :mod:`policies` (``nav``), so
``askhelp run --agent nav`` needs no special case and this module never imports it.
"""

from __future__ import annotations

import numpy as np

from app.roles.helpers import ExpertHelper
from app.roles.protocols import Agent, Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.tools.registry import Registry


class RandomAgent:
    """Uniform over the four actions, ``stop`` included (Habitat's random baseline)."""

    name = "random"

    def __init__(self, config: SimConfig) -> None:
        self._rng = np.random.default_rng(0)
        self._uniform = np.full(len(Action), 1.0 / len(Action))

    def reset(self, episode: Episode, seed: int) -> None:
        self._rng = np.random.default_rng(seed)

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal:
        return Proposal(Action(int(self._rng.integers(len(Action)))), action_probs=self._uniform)

    def observe(self, action: Action, by_helper: bool) -> None:
        pass


class ExpertAgent:
    """The shortest-path expert driving as the agent: an upper bound for any policy."""

    name = "expert"

    def __init__(self, config: SimConfig) -> None:
        self._expert = ExpertHelper(config)

    def reset(self, episode: Episode, seed: int) -> None:
        self._expert.reset(episode, seed)

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal:
        return Proposal(self._expert.act(observation, ctx))

    def observe(self, action: Action, by_helper: bool) -> None:
        pass


AGENTS: Registry[SimConfig, Agent] = Registry("agent", "askhelp.agents")
AGENTS.register("random", lambda arg, cfg: RandomAgent(cfg))
AGENTS.register("expert", lambda arg, cfg: ExpertAgent(cfg))


def agent_names() -> list[str]:
    return AGENTS.names()


def build_agent(spec: str, config: SimConfig) -> Agent:
    """Build an agent from ``NAME`` or ``NAME:ARG`` (e.g. ``nav:path/to/ckpt.pt``)."""
    return AGENTS.build(spec, config)
