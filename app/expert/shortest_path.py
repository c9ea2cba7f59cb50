"""The shortest-path expert: the paper's simulated human.

At each step it looks at every heading it can reach by turning (the agent's
heading plus a multiple of the turn angle), scores one forward step along each
with the goal's travel-cost field, and either moves forward (when the current
heading is as good as the best) or turns toward the best. This is Habitat's
greedy geodesic follower, made exact for the discrete action set.
"""

from __future__ import annotations

import math

import numpy as np

from app.scenarios.navgrid import GeodesicField, NavGrid
from app.sim.config import Action, SimConfig

_FORWARD_TOLERANCE = 0.01  # prefer going straight unless turning wins by more than this (cost units ~ metres)


class ShortestPathExpert:
    """Greedy follower of a goal's cost field; near-perfect on the scene's navigable area."""

    def __init__(self, grid: NavGrid, goal: tuple[float, float], config: SimConfig) -> None:
        self.grid = grid
        self.goal = goal
        self.config = config
        self.cost: GeodesicField = grid.cost_field(goal)
        n = int(round(180.0 / config.turn_angle_deg))
        self._turns = np.arange(-n, n + 1)
        # Stop a little inside the success radius so rounding never turns a success into a miss.
        self.stop_radius = 0.8 * config.success_distance_m

    def act(self, position: tuple[float, float], heading: float) -> Action:
        x, y = position
        if math.hypot(self.goal[0] - x, self.goal[1] - y) <= self.stop_radius:
            return Action.STOP
        step = self.config.forward_step_m
        headings = heading + np.radians(self._turns * self.config.turn_angle_deg)
        # Score the end point and the midpoint of the step, so a step that grazes a corner scores badly.
        ex = x + step * np.cos(headings)
        ey = y + step * np.sin(headings)
        mx = x + 0.5 * step * np.cos(headings)
        my = y + 0.5 * step * np.sin(headings)
        cost = np.asarray(self.cost.at(ex, ey), dtype=np.float64)
        blocked = (np.asarray(self.grid.clearance_at(ex, ey)) < self.grid.agent_radius) | (
            np.asarray(self.grid.clearance_at(mx, my)) < self.grid.agent_radius
        )
        cost = np.where(blocked, np.inf, cost) + 1e-4 * np.abs(self._turns)
        straight = int(np.nonzero(self._turns == 0)[0][0])
        best = int(np.argmin(cost))
        if not np.isfinite(cost[best]):
            # Nowhere to go (should not happen on a validated episode): turn to look for a way.
            return Action.TURN_LEFT
        if cost[straight] <= cost[best] + _FORWARD_TOLERANCE and np.isfinite(cost[straight]):
            return Action.MOVE_FORWARD
        return Action.TURN_LEFT if self._turns[best] > 0 else Action.TURN_RIGHT
