"""The three roles in askhelp's step loop, as small protocols.

- An :class:`Agent` proposes an action each step (the autonomous robot).
- A :class:`HelpGate` looks at the observation and the agent's proposal and decides
  whether to ask for help (the paper's interaction policy, or a baseline rule).
- A :class:`Helper` supplies the action when help is asked: the shortest-path expert
  headless, a person in the console.

The loop in :mod:`app.episode.loop` knows only these protocols, which is what lets a
learned gate, a scripted expert and a human plug in without special cases.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, runtime_checkable

import numpy as np

from app.roles.recent_progress import RecentProgress
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig

Observation = dict[str, np.ndarray]


@dataclass(frozen=True)
class StepContext:
    """What the loop knows about the current step, beyond the observation.

    ``position``/``heading`` are privileged (not in the agent's sensors); only the
    scripted expert and the coordinator's map may use them.
    """

    episode: Episode
    config: SimConfig
    step: int
    position: tuple[float, float]
    heading: float
    recent: RecentProgress | None = None
    """The robot's sensed recent progress (GPS distance trend, bumps), kept by the loop."""
    takeover_steps: int = 0
    """Helper steps so far in the open takeover (0: the robot is driving)."""
    depth_camera: Callable[[int, int], np.ndarray] | None = None
    """The robot's depth camera, read on demand at (width, height): metres along the
    optical axis. On demand, so only a role that maps what the robot sees pays for the
    render; None where there is no live world (a replay)."""


@dataclass(frozen=True)
class Proposal:
    """An agent's action for this step, with what a gate may read to judge it."""

    action: Action
    action_probs: np.ndarray | None = None  # (4,) distribution, when the agent has one
    features: np.ndarray | None = None  # the policy's visual embedding (the paper's theta_t part)
    extras: dict[str, Any] = field(default_factory=dict)


@runtime_checkable
class Agent(Protocol):
    name: str

    def reset(self, episode: Episode, seed: int) -> None: ...

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal: ...

    def observe(self, action: Action, by_helper: bool) -> None:
        """Told which action was actually executed (a recurrent policy conditions on it)."""


@runtime_checkable
class HelpGate(Protocol):
    name: str

    def reset(self, episode: Episode, seed: int) -> None: ...

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool: ...


@runtime_checkable
class Helper(Protocol):
    name: str

    def reset(self, episode: Episode, seed: int) -> None: ...

    def act(self, observation: Observation, ctx: StepContext) -> Action: ...

    def observe(self, observation: Observation, ctx: StepContext) -> None:
        """Called at every step, whoever drives, before the gate decides: a helper who
        builds its picture from the robot's sensing (the explorer) needs every step, not
        only those it is asked at."""
