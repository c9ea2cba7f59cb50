"""The robot's mapping over one episode: odometry from GPS + compass, one depth row a step.

Why a class of its own: the explorer helper (app.roles.explorer) and the console's map
aid build the same map from the same sensing, and a map that differed between them would
make the simulated helper and the person at the console know different things.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from app.sensing.occupancy import OccupancyMap

DEPTH_W, DEPTH_H = 64, 1
"""The depth image read each step: one row, the rays at camera height, one per 1.4
degrees across a 90-degree field of view, enough to see a doorway at 5 m. Only that row
is used, and a one-row image gives the same depths as the middle row of a 64x48 one
(the camera keeps its horizontal field of view) at a sixth of the render time."""


def odometry(start: tuple[float, float, float], position: tuple[float, float],
             heading: float) -> tuple[float, float, float]:
    """The pose GPS + compass give: the offset from the episode's start, in the frame of
    the start's heading (x ahead, y to the left), and the heading relative to it."""
    c, s = math.cos(-start[2]), math.sin(-start[2])
    dx, dy = position[0] - start[0], position[1] - start[1]
    return (c * dx - s * dy, s * dx + c * dy, heading - start[2])


class Mapper:
    """One episode's map: :meth:`observe` once a step, whoever drives."""

    def __init__(self, hfov_deg: float) -> None:
        self.hfov_deg = hfov_deg
        self.map = OccupancyMap()
        self.pose = (0.0, 0.0, 0.0)
        """The robot's pose in the map's frame at the last observation."""
        self._start: tuple[float, float, float] | None = None

    def observe(self, position: tuple[float, float], heading: float,
                depth_camera: Callable[[int, int], np.ndarray], pointgoal: np.ndarray) -> None:
        """Add this step's depth row at the odometry pose; ``pointgoal`` (distance, angle
        in the robot's frame) places the goal. The first observation is the start."""
        if self._start is None:
            self._start = (position[0], position[1], heading)
        self.pose = odometry(self._start, position, heading)
        row = np.asarray(depth_camera(DEPTH_W, DEPTH_H))[DEPTH_H // 2]
        self.map.observe(self.pose, row, self.hfov_deg, (float(pointgoal[0]), float(pointgoal[1])))
