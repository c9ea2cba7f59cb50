"""Autonomous agents for the headless runner, and the registry that builds them by name.

The learned navigation policy registers itself here from :mod:`policies.nav` when
it is available, so ``askhelp run --agent nav`` needs no special case.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from app.helpers import ExpertHelper
from app.policy_api import Agent, Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig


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


AgentFactory = Callable[[str | None, SimConfig], Agent]
_AGENTS: dict[str, AgentFactory] = {
    "random": lambda arg, cfg: RandomAgent(cfg),
    "expert": lambda arg, cfg: ExpertAgent(cfg),
}


def register_agent(name: str, factory: AgentFactory) -> None:
    _AGENTS[name] = factory


def agent_names() -> list[str]:
    _load_plugins()
    return sorted(_AGENTS)


def _load_plugins() -> None:
    try:  # the learned navigation policy, when the policies package provides it
        import policies.nav.agent  # noqa: F401
    except ImportError:
        pass


def build_agent(spec: str, config: SimConfig) -> Agent:
    """Build an agent from ``NAME`` or ``NAME:ARG`` (e.g. ``nav:path/to/ckpt.pt``)."""
    name, _, arg = spec.partition(":")
    if name not in _AGENTS:
        _load_plugins()
    if name not in _AGENTS:
        raise ValueError(f"unknown agent {spec!r}; choose from {', '.join(agent_names())}")
    return _AGENTS[name](arg or None, config)
