"""A top-down occupancy map from the robot's depth rays and odometry.

Why: a person at the console who sees a building for the first time knows only what the
robot has seen. This map is that knowledge: each step, the middle row of the depth image
gives one ray per column (at camera height, the walls' height is irrelevant), placed by
the robot's pose from its GPS + compass (in the frame of the episode's start: the start is
the origin, its heading the x axis). Cells a ray passed through are free, the cell it ended
in is a wall (unless the ray reached the sensor's range without a hit), the rest unknown;
the goal is placed from the goal vector; the trail is where the robot has been; the
frontier is each free cell beside an unknown one.

Every ray is kept (:attr:`OccupancyMap.rays`), so what the map says can be checked against
what the robot cast (tests/sensing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

FREE, WALL = 1, 2
"""A cell's state once a ray has spoken of it (unknown cells are absent)."""


@dataclass(frozen=True)
class Ray:
    """One depth ray in the map's frame: from ``origin`` at ``angle`` (radians), ``length``
    metres long; ``hit``: it ended on a surface (else it reached the range, seeing nothing)."""

    origin: tuple[float, float]
    angle: float
    length: float
    hit: bool

    def end(self) -> tuple[float, float]:
        return (self.origin[0] + self.length * math.cos(self.angle),
                self.origin[1] + self.length * math.sin(self.angle))


def scan_rays(depth_row: np.ndarray, hfov_deg: float, pose: tuple[float, float, float],
              max_range: float) -> list[Ray]:
    """The rays of one depth row (metres along the optical axis, one per column, left to
    right) from ``pose`` (x, y, heading) with a horizontal field of view of ``hfov_deg``."""
    x, y, heading = pose
    w = len(depth_row)
    half = math.tan(math.radians(hfov_deg) / 2)
    out = []
    for c, z in enumerate(np.asarray(depth_row, dtype=float)):
        u = (1.0 - 2.0 * (c + 0.5) / w) * half  # left of the axis is positive: counter-clockwise
        off = math.atan(u)
        r = float(z) * math.sqrt(1.0 + u * u)  # along the ray, not the optical axis
        hit = r < max_range
        out.append(Ray((x, y), heading + off, min(r, max_range), hit))
    return out


@dataclass
class OccupancyMap:
    """The robot's own map; :meth:`observe` once a step."""

    resolution: float = 0.1
    """Metres per cell."""
    max_range: float = 5.0
    """Rays longer than this see nothing: the depth camera's useful range."""
    cells: dict[tuple[int, int], int] = field(default_factory=dict)
    rays: list[Ray] = field(default_factory=list)
    trail: list[tuple[float, float]] = field(default_factory=list)
    goal: tuple[float, float] | None = None

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (math.floor(x / self.resolution), math.floor(y / self.resolution))

    def observe(self, pose: tuple[float, float, float], depth_row: np.ndarray, hfov_deg: float,
                pointgoal: tuple[float, float] | None = None) -> None:
        """One step's sensing: the pose (odometry), the depth row, and the goal vector
        (distance, angle in the robot's frame) that places the goal."""
        self.trail.append((pose[0], pose[1]))
        if pointgoal is not None:
            dist, ang = pointgoal
            self.goal = (pose[0] + dist * math.cos(pose[2] + ang), pose[1] + dist * math.sin(pose[2] + ang))
        for ray in scan_rays(depth_row, hfov_deg, pose, self.max_range):
            self.add(ray)

    def add(self, ray: Ray) -> None:
        """Mark the cells ``ray`` passed through free and, if it hit, its end a wall. A wall
        stays a wall: a later ray grazing its corner does not clear it."""
        self.rays.append(ray)
        for c in ray_cells(ray, self.resolution, include_end=not ray.hit):
            if self.cells.get(c) != WALL:
                self.cells[c] = FREE
        if ray.hit:
            self.cells[self.cell(*ray.end())] = WALL

    def frontier(self) -> set[tuple[int, int]]:
        """Free cells with an unknown 4-neighbour: where exploring goes on."""
        out = set()
        for (i, j), v in self.cells.items():
            if v == FREE and any((i + di, j + dj) not in self.cells for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))):
                out.add((i, j))
        return out

    def counts(self) -> dict[str, int]:
        vals = list(self.cells.values())
        return {"free": vals.count(FREE), "wall": vals.count(WALL), "frontier": len(self.frontier())}


def ray_cells(ray: Ray, resolution: float, include_end: bool = True) -> list[tuple[int, int]]:
    """The cells a ray passes through, in order (sampled every quarter cell), its end cell
    last when ``include_end``."""
    n = max(1, int(math.ceil(ray.length / (resolution / 4))))
    seen: list[tuple[int, int]] = []
    ex, ey = ray.end()
    end = (math.floor(ex / resolution), math.floor(ey / resolution))
    for k in range(n + 1):
        t = k / n
        px = ray.origin[0] + t * (ex - ray.origin[0])
        py = ray.origin[1] + t * (ey - ray.origin[1])
        c = (math.floor(px / resolution), math.floor(py / resolution))
        if c == end and not include_end:
            break
        if not seen or seen[-1] != c:
            seen.append(c)
    return seen
