"""Simulator and task settings, with Habitat PointNav's values as defaults."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum


class Action(IntEnum):
    """The four discrete PointNav actions, numbered as in Habitat."""

    STOP = 0
    MOVE_FORWARD = 1
    TURN_LEFT = 2
    TURN_RIGHT = 3

    @classmethod
    def parse(cls, name: "str | int | Action") -> "Action":
        if isinstance(name, (int, Action)):
            return cls(int(name))
        try:
            return cls[name.strip().upper()]
        except KeyError:
            raise ValueError(
                f"unknown action {name!r}; expected one of {', '.join(a.name.lower() for a in cls)}"
            ) from None


@dataclass(frozen=True)
class SimConfig:
    """Every number the world and the task depend on (Habitat PointNav defaults).

    Frozen so that a config can key caches and travel to worker processes unchanged.
    """

    forward_step_m: float = 0.25
    turn_angle_deg: float = 10.0
    agent_radius_m: float = 0.18
    camera_height_m: float = 1.25
    hfov_deg: float = 90.0
    rgb_width: int = 64
    rgb_height: int = 64
    display_width: int = 640
    display_height: int = 480
    success_distance_m: float = 0.25
    max_episode_steps: int = 500
    allow_sliding: bool = True
    grid_resolution_m: float = 0.05
    # Habitat PointNav reward: success bonus, per-step slack, plus the change in geodesic distance.
    success_reward: float = 2.5
    slack_reward: float = -0.01
    light_direction: tuple[float, float, float] = field(default=(0.4, 0.6, 1.0))

    def navigability(self) -> dict[str, float]:
        """The agent radius and grid resolution as the scenario layer's checks take them
        (``validate_path``, the generator): that layer sits below the simulator, so it is
        handed them instead of reading this config."""
        return {"agent_radius": self.agent_radius_m, "resolution": self.grid_resolution_m}
