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
    wall_log: list[tuple[int, int]] = field(default_factory=list)
    """Wall cells in the order they became walls, so a plan can ask what appeared since."""
    bounds: tuple[int, int, int, int] | None = None
    """(i0, j0, i1, j1): the smallest box of cells holding every known cell."""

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
        self.add_rays(scan_rays(depth_row, hfov_deg, pose, self.max_range))

    def add(self, ray: Ray) -> None:
        """Mark the cells ``ray`` passed through free and, if it hit, its end a wall. A wall
        stays a wall: a later ray grazing its corner does not clear it."""
        self.add_rays([ray])

    def add_rays(self, rays: list[Ray]) -> None:
        """:meth:`add` for many rays at once, with the same cells: a cell ends a wall if any
        ray ended on it, else free if any passed through, so the order of the rays does not
        matter and their samples are traced together (:func:`scan_cells`)."""
        self.rays.extend(rays)
        free, walls = scan_cells(rays, self.resolution)
        cells = self.cells
        for c in free:
            if cells.get(c) != WALL:
                if c not in cells:
                    self._grow(c)
                cells[c] = FREE
        for c in walls:
            if cells.get(c) != WALL:
                if c not in cells:
                    self._grow(c)
                cells[c] = WALL
                self.wall_log.append(c)

    def _grow(self, c: tuple[int, int]) -> None:
        if self.bounds is None:
            self.bounds = (c[0], c[1], c[0], c[1])
        else:
            i0, j0, i1, j1 = self.bounds
            self.bounds = (min(i0, c[0]), min(j0, c[1]), max(i1, c[0]), max(j1, c[1]))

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


def scan_cells(rays: list[Ray], resolution: float) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """The cells :func:`ray_cells` gives for every ray (free: passed through) and the cells
    the hitting rays ended in (walls), each list without repeats. Why not a loop over
    :func:`ray_cells`: a step's 64 rays are about 10,000 samples, which one array pass
    traces in well under a millisecond; the sampling is the same arithmetic, so the cells
    are the same (tests/sensing check it against :func:`ray_cells`)."""
    if not rays:
        return [], []
    ends = [r.end() for r in rays]
    n = np.array([max(1, int(math.ceil(r.length / (resolution / 4)))) for r in rays], dtype=np.int64)
    ox = np.array([r.origin[0] for r in rays])
    oy = np.array([r.origin[1] for r in rays])
    ex = np.array([e[0] for e in ends])
    ey = np.array([e[1] for e in ends])
    hit = np.array([r.hit for r in rays])
    which = np.repeat(np.arange(len(rays)), n + 1)
    start = np.cumsum(n + 1) - (n + 1)
    k = np.arange(len(which)) - start[which]
    t = k / n[which]
    ci = np.floor((ox[which] + t * (ex - ox)[which]) / resolution).astype(np.int64)
    cj = np.floor((oy[which] + t * (ey - oy)[which]) / resolution).astype(np.int64)
    end_i = np.floor(ex / resolution).astype(np.int64)
    end_j = np.floor(ey / resolution).astype(np.int64)
    # A hitting ray stops before the first sample in its end cell (that cell is its wall).
    at_end = hit[which] & (ci == end_i[which]) & (cj == end_j[which])
    first_end = np.full(len(rays), np.iinfo(np.int64).max)
    np.minimum.at(first_end, which[at_end], k[at_end])
    keep = k < first_end[which]
    free = _unique_cells(ci[keep], cj[keep])
    walls = _unique_cells(end_i[hit], end_j[hit])
    return free, walls


def _unique_cells(i: np.ndarray, j: np.ndarray) -> list[tuple[int, int]]:
    """The distinct (i, j) pairs, through one integer key per cell (a row-wise unique is
    ten times slower); cells lie within 2**20 of the start, 100 km at 0.1 m."""
    if len(i) == 0:
        return []
    key = np.unique((i + _OFFSET) * _SPAN + (j + _OFFSET))
    return list(zip((key // _SPAN - _OFFSET).tolist(), (key % _SPAN - _OFFSET).tolist()))


_OFFSET, _SPAN = 1 << 20, 1 << 21
