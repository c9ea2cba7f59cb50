"""Helpers: who acts when the gate asks for help.

Headless, the helper is the shortest-path expert (the paper's simulated human). In
the console a person is the helper; the console's operator desk routes their actions
to the robot asking, which feeds them into the same step loop.
"""

from __future__ import annotations

from app.expert import ShortestPathExpert
from app.policy_api import Observation, StepContext
from app.scenarios.loader import Episode
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig


class ExpertHelper:
    """The scripted expert: greedy shortest-path actions from privileged pose."""

    name = "expert"

    def __init__(self, config: SimConfig) -> None:
        self.config = config
        self._expert: ShortestPathExpert | None = None
        self._episode_id: str | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        if self._episode_id == episode.episode_id and self._expert is not None:
            return  # same goal, same scene: reuse the cost field
        grid = navgrid_for(episode.scene, episode.scene_key, self.config.agent_radius_m, self.config.grid_resolution_m)
        self._expert = ShortestPathExpert(grid, episode.goal, self.config)
        self._episode_id = episode.episode_id

    def act(self, observation: Observation, ctx: StepContext) -> Action:
        assert self._expert is not None, "reset() first"
        return self._expert.act(ctx.position, ctx.heading)
