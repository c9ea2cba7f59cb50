"""Helpers: who acts when the gate asks for help.

Headless, the helper is the shortest-path expert (the paper's simulated human). In
the console a person is the helper; the console's operator desk routes their actions
to the robot asking, which feeds them into the same step loop.
"""

from __future__ import annotations

import math

import numpy as np

from app.expert import ShortestPathExpert
from app.roles.protocols import Observation, StepContext
from app.scenarios.loader import Episode
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig
from app.tools.seeds import HELPER_SLIP_SALT, draw_seed


class ExpertHelper:
    """The scripted expert: greedy shortest-path actions from privileged pose."""

    name = "expert"

    def __init__(self, config: SimConfig) -> None:
        self.config = config
        self._expert: ShortestPathExpert | None = None
        self._episode: Episode | None = None
        self._episode_id: str | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        if self._episode_id == episode.episode_id and self._expert is not None:
            return  # same goal, same scene: reuse the cost field
        self._episode, self._episode_id, self._expert = episode, episode.episode_id, None

    def act(self, observation: Observation, ctx: StepContext) -> Action:
        if self._expert is None:  # planned at the first request: many episodes never ask
            ep = self._episode
            if ep is None:
                raise RuntimeError("reset() first")
            grid = navgrid_for(ep.scene, ep.scene_key, self.config.agent_radius_m, self.config.grid_resolution_m)
            self._expert = ShortestPathExpert(grid, ep.goal, self.config)
        return self._expert.act(ctx.position, ctx.heading)


WRONG_KEYS = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
"""The keys a slip lands on: the three driving keys. A slip never presses stop, which a
person gives deliberately (and which would end the episode outright)."""


class SlippingHelper(ExpertHelper):
    """The expert, pressing a wrong driving key with probability ``wrong`` at each action
    (uniformly one of the other two, or a driving key instead of stop): a person in a
    hurry. Seeded from the episode's seed, so every gate meets the same slips where it
    asks at the same steps. A gate that asks at the right moments should lose less to a
    clumsy helper than one that asks at random (issue: robustness of Table III)."""

    def __init__(self, config: SimConfig, wrong: float) -> None:
        if not 0.0 <= wrong <= 1.0:
            raise ValueError(f"a helper's wrong-key probability must be in [0, 1], got {wrong}")
        super().__init__(config)
        self.wrong = wrong
        self.name = f"expert:wrong={wrong:g}"
        self._rng = np.random.default_rng(0)

    def reset(self, episode: Episode, seed: int) -> None:
        super().reset(episode, seed)
        self._rng = np.random.default_rng(draw_seed(seed, HELPER_SLIP_SALT))

    def act(self, observation: Observation, ctx: StepContext) -> Action:
        right = super().act(observation, ctx)
        if self._rng.random() >= self.wrong:
            return right
        others = [a for a in WRONG_KEYS if a != right]
        return others[int(self._rng.integers(len(others)))]


def build_helper(spec: str, config: SimConfig) -> ExpertHelper:
    """``expert`` (the shortest-path expert) or ``expert:wrong=P`` (:class:`SlippingHelper`)."""
    name, _, arg = spec.partition(":")
    if name != "expert":
        raise ValueError(f"unknown helper {spec!r}: expected expert or expert:wrong=P")
    if not arg:
        return ExpertHelper(config)
    key, _, value = arg.partition("=")
    try:
        wrong = float(value) if key == "wrong" else math.nan
    except ValueError:
        wrong = math.nan
    if math.isnan(wrong):
        raise ValueError(f"helper {spec!r}: expected expert:wrong=P with P a number in [0, 1]")
    return SlippingHelper(config, wrong)
