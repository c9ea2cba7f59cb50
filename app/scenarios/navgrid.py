"""An occupancy grid of a scene and geodesic distance fields on it.

Habitat measures geodesic distance on its navmesh; askhelp's equivalent is a
grid at ``resolution`` metres in which a cell is navigable when a disc of the
agent's radius centred there touches no wall or obstacle and stays on the floor.
Distances are solved with the fast marching method (scikit-fmm), which gives
Euclidean-accurate shortest paths rather than the 8-connected grid's 8 % overestimate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import skfmm

from app.scenarios.geometry import scene_footprints
from app.scenarios.schema import SceneSpec

UNREACHABLE = math.inf


@dataclass(frozen=True)
class GeodesicField:
    """Shortest-path distance (or travel cost) from every grid cell to one goal.

    Unreachable and non-navigable cells hold ``inf``.
    """

    values: np.ndarray  # (ny, nx) float64
    resolution: float
    goal: tuple[float, float]

    def at(self, x: float | np.ndarray, y: float | np.ndarray) -> np.ndarray | float:
        """Bilinear interpolation at metric coordinates. An ``inf`` corner counts as very
        far (so the field repels from walls smoothly); the result is ``inf`` only when
        every corner is."""
        return _bilinear(self.values, self.resolution, x, y, inf_as=1e4)

    def distance(self, x: float, y: float) -> float:
        """Geodesic distance to the goal at a point, for metrics and rewards: the
        bilinear mix of the *finite* corners only. Unlike :meth:`at`, whose wall
        repulsion turns a point beside a wall into thousands of metres, this stays
        continuous as the agent slides along a wall, so per-step differences are
        bounded by the distance actually moved."""
        xs = float(x) / self.resolution - 0.5
        ys = float(y) / self.resolution - 0.5
        ny, nx = self.values.shape
        x0 = min(max(int(math.floor(xs)), 0), nx - 2)
        y0 = min(max(int(math.floor(ys)), 0), ny - 2)
        fx = min(max(xs - x0, 0.0), 1.0)
        fy = min(max(ys - y0, 0.0), 1.0)
        corners = self.values[[y0, y0, y0 + 1, y0 + 1], [x0, x0 + 1, x0, x0 + 1]]
        weights = np.array([(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy])
        finite = np.isfinite(corners)
        if not finite.any():
            return math.inf
        w = weights * finite
        if w.sum() <= 1e-12:  # only zero-weight corners are finite: take the nearest of them
            return float(corners[finite].min())
        return float(np.dot(w[finite], corners[finite]) / w.sum())


def _bilinear(grid: np.ndarray, resolution: float, x, y, inf_as: float | None = None):
    xs = np.asarray(x, dtype=np.float64) / resolution - 0.5
    ys = np.asarray(y, dtype=np.float64) / resolution - 0.5
    ny, nx = grid.shape
    x0 = np.clip(np.floor(xs).astype(int), 0, nx - 2)
    y0 = np.clip(np.floor(ys).astype(int), 0, ny - 2)
    fx = np.clip(xs - x0, 0.0, 1.0)
    fy = np.clip(ys - y0, 0.0, 1.0)
    corners = np.stack([grid[y0, x0], grid[y0, x0 + 1], grid[y0 + 1, x0], grid[y0 + 1, x0 + 1]])
    all_inf = None
    if inf_as is not None:
        all_inf = np.all(~np.isfinite(corners), axis=0)
        corners = np.where(np.isfinite(corners), corners, inf_as)
    out = (corners[0] * (1 - fx) * (1 - fy) + corners[1] * fx * (1 - fy)
           + corners[2] * (1 - fx) * fy + corners[3] * fx * fy)
    if all_inf is not None:
        out = np.where(all_inf, np.inf, out)
    return float(out) if out.ndim == 0 else out


class NavGrid:
    """Navigability of a scene for an agent of a given radius."""

    def __init__(self, scene: SceneSpec, agent_radius: float, resolution: float) -> None:
        self.scene = scene
        self.agent_radius = agent_radius
        self.resolution = resolution
        sx, sy = scene.size
        self.nx = max(2, int(math.ceil(sx / resolution)))
        self.ny = max(2, int(math.ceil(sy / resolution)))
        xs = (np.arange(self.nx) + 0.5) * resolution
        ys = (np.arange(self.ny) + 0.5) * resolution
        gx, gy = np.meshgrid(xs, ys)
        # Exact clearance (distance to the nearest surface, the floor's edge included) at
        # each cell centre, computed analytically rather than by rasterising, so that the
        # grid never calls free a place where the physics would report contact.
        clearance = np.minimum(np.minimum(gx, sx - gx), np.minimum(gy, sy - gy))
        for fp in scene_footprints(scene):
            clearance = np.minimum(clearance, fp.signed_distance(gx, gy))
        self.solid = clearance <= 0
        self.clearance = clearance
        self.navigable = clearance >= agent_radius

    # -- lookups -----------------------------------------------------------------
    def cell(self, x: float, y: float) -> tuple[int, int]:
        j = min(self.nx - 1, max(0, int(x / self.resolution)))
        i = min(self.ny - 1, max(0, int(y / self.resolution)))
        return i, j

    def is_navigable(self, x: float, y: float) -> bool:
        """Whether the agent fits at this exact point (not just somewhere in its cell)."""
        sx, sy = self.scene.size
        if not (0 <= x <= sx and 0 <= y <= sy):
            return False
        return self.clearance_at(x, y) >= self.agent_radius

    def clearance_at(self, x: float | np.ndarray, y: float | np.ndarray) -> np.ndarray | float:
        """Bilinear clearance; it underestimates near ridges, which errs on the safe side."""
        return _bilinear(self.clearance, self.resolution, x, y)

    def navigable_points(self) -> np.ndarray:
        """Metric centres of all navigable cells, shape (n, 2)."""
        i, j = np.nonzero(self.navigable)
        return np.stack([(j + 0.5) * self.resolution, (i + 0.5) * self.resolution], axis=1)

    # -- fields -------------------------------------------------------------------
    def _goal_phi(self, goal: tuple[float, float]) -> tuple[np.ndarray, float]:
        xs = (np.arange(self.nx) + 0.5) * self.resolution
        ys = (np.arange(self.ny) + 0.5) * self.resolution
        gx, gy = np.meshgrid(xs, ys)
        r0 = 1.5 * self.resolution
        return np.hypot(gx - goal[0], gy - goal[1]) - r0, r0

    def distance_field(self, goal: tuple[float, float]) -> GeodesicField:
        """Geodesic distance in metres from each navigable cell to ``goal``."""
        phi, r0 = self._goal_phi(goal)
        masked = np.ma.MaskedArray(phi, ~self.navigable)
        try:
            d = skfmm.distance(masked, dx=self.resolution)
        except ValueError:  # the goal's neighbourhood is entirely blocked
            return GeodesicField(np.full(phi.shape, np.inf), self.resolution, goal)
        values = np.ma.filled(d.astype(np.float64), np.inf) + r0
        # Inside the seed disc FMM gives a signed distance; the Euclidean one is exact there.
        inside = (phi < 0) & self.navigable
        values[inside] = phi[inside] + r0
        return GeodesicField(values, self.resolution, goal)

    def cost_field(self, goal: tuple[float, float], comfort_margin: float = 0.15) -> GeodesicField:
        """Travel cost to ``goal`` where moving close to walls is slower.

        The expert follows this field rather than the raw distance so that it keeps
        a little clearance and does not clip corners; speed falls linearly from 1 at
        ``comfort_margin`` beyond the agent radius to 0.3 at the radius itself.
        """
        phi, r0 = self._goal_phi(goal)
        spare = np.clip((self.clearance - self.agent_radius) / comfort_margin, 0.0, 1.0)
        speed = 0.3 + 0.7 * spare
        masked = np.ma.MaskedArray(phi, ~self.navigable)
        try:
            t = skfmm.travel_time(masked, speed, dx=self.resolution)
        except ValueError:
            return GeodesicField(np.full(phi.shape, np.inf), self.resolution, goal)
        values = np.ma.filled(t.astype(np.float64), np.inf)
        inside = (phi < 0) & self.navigable
        values[inside] = 0.0
        return GeodesicField(values, self.resolution, goal)

    def geodesic_distance(self, start: tuple[float, float], goal: tuple[float, float]) -> float:
        if not (self.is_navigable(*start) and self.is_navigable(*goal)):
            return UNREACHABLE
        return float(self.distance_field(goal).at(*start))


_GRID_CACHE: dict[tuple[str, float, float], NavGrid] = {}
_GRID_CACHE_SIZE = 16


def navgrid_for(scene: SceneSpec, key: str, agent_radius: float, resolution: float) -> NavGrid:
    """A small per-process cache of grids keyed by the scene's content hash, because
    consecutive episodes usually share a scene and rasterising it costs ~50 ms."""
    ck = (key, agent_radius, resolution)
    grid = _GRID_CACHE.get(ck)
    if grid is None:
        if len(_GRID_CACHE) >= _GRID_CACHE_SIZE:
            _GRID_CACHE.pop(next(iter(_GRID_CACHE)))
        grid = _GRID_CACHE[ck] = NavGrid(scene, agent_radius, resolution)
    return grid
