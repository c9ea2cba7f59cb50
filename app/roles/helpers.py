"""Helpers: who acts when the gate asks for help.

Headless, the helper is the shortest-path expert (the paper's simulated human), which
knows the building, or the explorer (:mod:`app.roles.explorer`), which knows only what
the robot has sensed, as a person new to the building does. In the console a person is
the helper; the console's operator desk routes their actions
to the robot asking, which feeds them into the same step loop.
"""

from __future__ import annotations

import math

from app.expert import ShortestPathExpert
from app.roles.explorer import ExplorerHelper
from app.roles.protocols import Helper, Observation, StepContext
from app.roles.slips import Slips
from app.scenarios.loader import Episode
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig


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

    def observe(self, observation: Observation, ctx: StepContext) -> None:
        """Nothing to sense: the expert plans on the true map."""


class SlippingHelper(ExpertHelper):
    """The expert, pressing a wrong driving key with probability ``wrong`` at each action
    (:class:`app.roles.slips.Slips`): a person in a hurry. Seeded from the episode's seed,
    so every gate meets the same slips where it asks at the same steps. A gate that asks
    at the right moments should lose less to a clumsy helper than one that asks at random."""

    def __init__(self, config: SimConfig, wrong: float) -> None:
        self.slips = Slips(wrong)
        super().__init__(config)
        self.wrong = wrong
        self.name = f"expert:wrong={wrong:g}"

    def reset(self, episode: Episode, seed: int) -> None:
        super().reset(episode, seed)
        self.slips.reset(seed)

    def act(self, observation: Observation, ctx: StepContext) -> Action:
        return self.slips.apply(super().act(observation, ctx))


def build_helper(spec: str, config: SimConfig) -> Helper:
    """``expert`` (the shortest-path expert), ``expert:wrong=P`` (:class:`SlippingHelper`),
    or ``explorer`` with options ``settle=S``, ``resettle=S``, ``wrong=P``, comma-separated
    (:class:`app.roles.explorer.ExplorerHelper`: plans only on the robot's own map)."""
    name, _, arg = spec.partition(":")
    if name not in ("expert", "explorer"):
        raise ValueError(f"unknown helper {spec!r}: expected expert, expert:wrong=P or explorer[:settle=S,resettle=S,wrong=P]")
    allowed = ("wrong",) if name == "expert" else ("settle", "resettle", "wrong")
    options: dict[str, float] = {}
    for part in filter(None, arg.replace(":", ",").split(",")):
        key, _, value = part.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if key not in allowed or key in options or not math.isfinite(number):
            raise ValueError(f"helper {spec!r}: expected {name} options {', '.join(k + '=NUMBER' for k in allowed)}, "
                             f"each at most once")
        options[key] = number
    if name == "explorer":
        return ExplorerHelper(config, settle_s=options.get("settle", 10.0), resettle_s=options.get("resettle"),
                              wrong=options.get("wrong", 0.0))
    if "wrong" not in options:
        return ExpertHelper(config)
    return SlippingHelper(config, options["wrong"])
