"""The 2-D footprints of a scene's walls and obstacles.

The simulator (3-D bodies) and the occupancy grid (planning) are both built from
these footprints, so what the planner believes is free is what the physics lets
the agent enter.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from app.scenarios.schema import BoxObstacle, CylinderObstacle, SceneSpec


class _Footprint:
    """A shape known by its signed distance (each shape defines ``signed_distance``);
    being inside is a distance of at most 0, so the grid and the physics agree on the
    boundary."""

    signed_distance: Callable[[np.ndarray, np.ndarray], np.ndarray]

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return self.signed_distance(x, y) <= 0


@dataclass(frozen=True)
class Rect(_Footprint):
    """An oriented rectangle: centre, half extents along its own axes, yaw (radians)."""

    cx: float
    cy: float
    hx: float
    hy: float
    yaw: float
    height: float

    def signed_distance(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Distance to the rectangle's boundary: positive outside, negative inside."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.cx, y - self.cy
        du = np.abs(c * dx + s * dy) - self.hx
        dv = np.abs(-s * dx + c * dy) - self.hy
        outside = np.hypot(np.maximum(du, 0.0), np.maximum(dv, 0.0))
        inside = np.minimum(np.maximum(du, dv), 0.0)
        return outside + inside


@dataclass(frozen=True)
class Circle(_Footprint):
    cx: float
    cy: float
    r: float
    height: float

    def signed_distance(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.hypot(x - self.cx, y - self.cy) - self.r


Footprint = Rect | Circle


def wall_rect(a: tuple[float, float], b: tuple[float, float], thickness: float, height: float) -> Rect:
    """A wall segment as a rectangle, extended by half the thickness at each end so
    that walls meeting at a corner close it (no gap the agent could squeeze through)."""
    (x1, y1), (x2, y2) = a, b
    length = math.hypot(x2 - x1, y2 - y1)
    yaw = math.atan2(y2 - y1, x2 - x1)
    return Rect((x1 + x2) / 2, (y1 + y2) / 2, length / 2 + thickness / 2, thickness / 2, yaw, height)


def obstacle_footprint(ob: BoxObstacle | CylinderObstacle) -> Footprint:
    if isinstance(ob, BoxObstacle):
        return Rect(ob.center[0], ob.center[1], ob.size[0] / 2, ob.size[1] / 2, math.radians(ob.yaw_deg), ob.size[2])
    return Circle(ob.center[0], ob.center[1], ob.radius, ob.height)


def scene_footprints(scene: SceneSpec) -> list[Footprint]:
    walls = [wall_rect(a, b, scene.wall_thickness, scene.wall_height) for a, b in scene.walls]
    return walls + [obstacle_footprint(o) for o in scene.obstacles]
