"""Procedural scenes in the ``askhelp-scenario/1`` form, with Habitat-style episodes.

A layout is a set of rectangular *cells* (rooms and corridors) tiling the floor.
Doors are cut between adjacent cells along a random spanning tree of their
adjacency graph (so every cell is reachable and leaf cells are dead ends), plus
extra doors that make loops. Furniture is placed by rejection sampling, kept out
of doorways, and a scene is re-furnished if clutter cut off part of it.

Episodes are sampled like Habitat's PointNav datasets: start and goal on the same
navigable island, geodesic distance in the style's range (>= 1 m), and pairs whose
geodesic/Euclidean ratio is under 1.1 mostly rejected, so most episodes need more
than walking straight.

Navigability is judged for the agent radius and grid resolution the caller passes: the
simulator's (``SimConfig``), which this layer, below the simulator, does not import.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from scipy.ndimage import label

from app.scenarios.geometry import Circle, Rect, obstacle_footprint
from app.scenarios.loader import parse_scenario
from app.scenarios.navgrid import NavGrid
from app.scenarios.schema import FORMAT_ID, SceneSpec
from app.scenarios.styles import STYLES, Style

_POINT_MARGIN_M = 0.05  # starts and goals keep this much clearance beyond the agent's radius
_DOOR_MARGIN = 0.3  # door edge to the nearest wall corner
_DOOR_CLEARANCE = 0.8  # no furniture this close to a door's centre
_FURNITURE_GAP = 0.5  # free space between pieces of furniture (>= agent diameter)


@dataclass
class Cell:
    x0: float
    y0: float
    x1: float
    y1: float
    kind: str = "room"  # "room" or "corridor"

    @property
    def w(self) -> float:
        return self.x1 - self.x0

    @property
    def h(self) -> float:
        return self.y1 - self.y0


@dataclass(frozen=True)
class Door:
    vertical: bool  # the wall it is in runs along y (fixed x)
    fixed: float
    lo: float
    hi: float

    @property
    def center(self) -> tuple[float, float]:
        mid = (self.lo + self.hi) / 2
        return (self.fixed, mid) if self.vertical else (mid, self.fixed)


@dataclass
class Layout:
    width: float
    depth: float
    cells: list[Cell]
    doors: list[Door] = field(default_factory=list)


# -- layouts -----------------------------------------------------------------------------

def _house_cells(rng: np.random.Generator, style: Style, w: float, d: float) -> list[Cell]:
    """Binary space partition into rooms, with the occasional corridor strip."""
    out: list[Cell] = []
    stack = [Cell(0.0, 0.0, w, d)]
    m = style.min_room
    while stack:
        c = stack.pop()
        area = c.w * c.h
        can_x, can_y = c.w >= 2 * m, c.h >= 2 * m
        if not (can_x or can_y) or (area <= style.max_room_area and rng.random() < 0.7) or area <= 0.6 * style.max_room_area:
            out.append(c)
            continue
        along_x = can_x and (not can_y or c.w > c.h * 1.15 or (abs(c.w - c.h) <= 0.15 * c.h and rng.random() < 0.5))
        size = c.w if along_x else c.h
        cw = rng.uniform(*style.corridor_width)
        if rng.random() < style.corridor_prob and size >= 2 * m + cw:
            a = rng.uniform(m, size - m - cw)
            parts = [(0.0, a), (a, a + cw), (a + cw, size)]
            kinds = ["room", "corridor", "room"]
        else:
            a = float(np.round(rng.uniform(m, size - m), 2))
            parts, kinds = [(0.0, a), (a, size)], ["room", "room"]
        for (lo, hi), kind in zip(parts, kinds):
            lo, hi = round(lo, 2), round(hi, 2)
            if along_x:
                child = Cell(c.x0 + lo, c.y0, c.x0 + hi, c.y1, kind)
            else:
                child = Cell(c.x0, c.y0 + lo, c.x1, c.y0 + hi, kind)
            (out if kind == "corridor" else stack).append(child)
    return out


def _strip(rng: np.random.Generator, x0: float, x1: float, y0: float, y1: float, style: Style,
           inner_split_prob: float) -> list[Cell]:
    """A band of offices side by side; some split in depth (inner offices are dead ends)."""
    cells: list[Cell] = []
    x = x0
    while x1 - x > 0.1:
        wid = rng.uniform(3.0, 5.5)
        if x1 - (x + wid) < 3.0:
            wid = x1 - x
        nx = round(x + wid, 2)
        if (y1 - y0) >= 2 * style.min_room + 0.5 and rng.random() < inner_split_prob:
            ym = round(rng.uniform(y0 + style.min_room, y1 - style.min_room), 2)
            cells += [Cell(x, y0, nx, ym), Cell(x, ym, nx, y1)]
        else:
            cells.append(Cell(x, y0, nx, y1))
        x = nx
    return cells


def _office_cells(rng: np.random.Generator, style: Style, w: float, d: float) -> list[Cell]:
    """A long main corridor, offices on both sides, a cross corridor and an atrium."""
    cw = round(rng.uniform(*style.corridor_width), 2)
    yc = round(rng.uniform(0.45, 0.55) * d - cw / 2, 2)
    cells = [Cell(0.0, yc, w, yc + cw, "corridor")]
    cells += _strip(rng, 0.0, w, yc + cw, d, style, inner_split_prob=0.45)
    # South side: offices, a cross corridor down to the wall, and an atrium.
    xc = round(rng.uniform(0.35, 0.5) * w, 2)
    ccw = round(rng.uniform(*style.corridor_width), 2)
    atrium_w = round(rng.uniform(7.0, 10.0), 2)
    cells.append(Cell(xc, 0.0, xc + ccw, yc, "corridor"))
    cells += _strip(rng, 0.0, xc, 0.0, yc, style, inner_split_prob=0.3)
    ax1 = min(w, xc + ccw + atrium_w)
    cells.append(Cell(xc + ccw, 0.0, ax1, yc, "room"))  # the atrium
    if w - ax1 > 2.9:
        cells += _strip(rng, ax1, w, 0.0, yc, style, inner_split_prob=0.3)
    else:
        cells[-1].x1 = w
    return cells


# -- doors ------------------------------------------------------------------------------

def _shared_edges(cells: list[Cell], min_len: float) -> list[tuple[int, int, bool, float, float, float]]:
    """Pairs of cells that share a wall long enough for a door: (i, j, vertical, fixed, lo, hi)."""
    out = []
    eps = 1e-6
    for i, a in enumerate(cells):
        for j in range(i + 1, len(cells)):
            b = cells[j]
            for fixed_a, fixed_b, vertical in ((a.x1, b.x0, True), (a.x0, b.x1, True), (a.y1, b.y0, False), (a.y0, b.y1, False)):
                if abs(fixed_a - fixed_b) > eps:
                    continue
                lo = max(a.y0, b.y0) if vertical else max(a.x0, b.x0)
                hi = min(a.y1, b.y1) if vertical else min(a.x1, b.x1)
                if hi - lo >= min_len:
                    out.append((i, j, vertical, fixed_a, lo, hi))
    return out


def _place_doors(rng: np.random.Generator, style: Style, layout: Layout) -> None:
    cells = layout.cells
    dmin, dmax = style.door_width
    edges = _shared_edges(cells, dmin + 2 * _DOOR_MARGIN)
    # Random Kruskal; corridor edges first, so corridors become the spines they are in buildings.
    weights = [rng.random() - (1.0 if "corridor" in (cells[i].kind, cells[j].kind) else 0.0) for i, j, *_ in edges]
    parent = list(range(len(cells)))

    def find(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for idx in np.argsort(weights):
        i, j, vertical, fixed, lo, hi = edges[idx]
        corridor = "corridor" in (cells[i].kind, cells[j].kind)
        ri, rj = find(i), find(j)
        if ri != rj:
            parent[ri] = rj
        elif rng.random() >= (style.loop_prob * (2.5 if corridor else 1.0)):
            continue
        span = hi - lo
        if rng.random() < style.open_prob and span > 2.0:
            dw = rng.uniform(0.5, 0.8) * span
        else:
            dw = rng.uniform(dmin, dmax)
        dw = min(dw, span - 2 * _DOOR_MARGIN)
        c = rng.uniform(lo + _DOOR_MARGIN + dw / 2, hi - _DOOR_MARGIN - dw / 2)
        layout.doors.append(Door(vertical, fixed, round(c - dw / 2, 2), round(c + dw / 2, 2)))


def _wall_segments(layout: Layout) -> list[list[list[float]]]:
    """All cell edges merged per line, minus door gaps, as [[x1, y1], [x2, y2]] segments."""
    lines: dict[tuple[bool, float], list[tuple[float, float]]] = {}
    for c in layout.cells:
        for vertical, fixed, lo, hi in ((True, c.x0, c.y0, c.y1), (True, c.x1, c.y0, c.y1),
                                        (False, c.y0, c.x0, c.x1), (False, c.y1, c.x0, c.x1)):
            lines.setdefault((vertical, round(fixed, 3)), []).append((lo, hi))
    segments = []
    for (vertical, fixed), ivs in sorted(lines.items()):
        ivs.sort()
        merged: list[list[float]] = []
        for lo, hi in ivs:
            if merged and lo <= merged[-1][1] + 1e-6:
                merged[-1][1] = max(merged[-1][1], hi)
            else:
                merged.append([lo, hi])
        gaps = sorted((d.lo, d.hi) for d in layout.doors if d.vertical == vertical and abs(d.fixed - fixed) < 1e-3)
        for lo, hi in merged:
            pieces = [[lo, hi]]
            for glo, ghi in gaps:
                nxt = []
                for plo, phi in pieces:
                    if ghi <= plo or glo >= phi:
                        nxt.append([plo, phi])
                        continue
                    if glo - plo > 0.05:
                        nxt.append([plo, glo])
                    if phi - ghi > 0.05:
                        nxt.append([ghi, phi])
                pieces = nxt
            for plo, phi in pieces:
                a, b = ([fixed, plo], [fixed, phi]) if vertical else ([plo, fixed], [phi, fixed])
                segments.append([[round(a[0], 3), round(a[1], 3)], [round(b[0], 3), round(b[1], 3)]])
    return segments


# -- furniture ------------------------------------------------------------------------------

_KINDS = {
    # kind: (shape, size ranges (x, y, z) or (radius, height), against a wall?)
    "table": ("box", ((0.8, 1.6), (0.6, 1.0), (0.72, 0.78)), False),
    "sofa": ("box", ((1.6, 2.2), (0.8, 0.95), (0.75, 0.9)), True),
    "bed": ("box", ((1.9, 2.1), (1.0, 1.6), (0.5, 0.65)), True),
    "shelf": ("box", ((0.8, 1.8), (0.3, 0.45), (1.2, 2.0)), True),
    "cabinet": ("box", ((0.6, 1.2), (0.45, 0.6), (0.9, 1.4)), True),
    "chair": ("box", ((0.45, 0.55), (0.45, 0.55), (0.85, 1.0)), False),
    "desk": ("box", ((1.2, 1.6), (0.6, 0.8), (0.72, 0.76)), True),
    "plant": ("cylinder", ((0.15, 0.3), (0.5, 1.3)), False),
    "bin": ("cylinder", ((0.15, 0.25), (0.4, 0.7)), False),
    "column": ("cylinder", ((0.22, 0.35), (3.2, 3.2)), False),
}


def _boundary_points(fp: Rect | Circle, n: int = 16) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0, 2 * math.pi, n, endpoint=False)
    if isinstance(fp, Circle):
        return fp.cx + fp.r * np.cos(t), fp.cy + fp.r * np.sin(t)
    u = np.concatenate([np.linspace(-fp.hx, fp.hx, n // 4), np.full(n // 4, fp.hx),
                        np.linspace(fp.hx, -fp.hx, n // 4), np.full(n // 4, -fp.hx)])
    v = np.concatenate([np.full(n // 4, -fp.hy), np.linspace(-fp.hy, fp.hy, n // 4),
                        np.full(n // 4, fp.hy), np.linspace(fp.hy, -fp.hy, n // 4)])
    c, s = math.cos(fp.yaw), math.sin(fp.yaw)
    return fp.cx + c * u - s * v, fp.cy + s * u + c * v


def _random_piece(rng: np.random.Generator, style: Style, cell: Cell, kind: str, colors: list[str]) -> dict:
    shape, ranges, against_wall = _KINDS[kind]
    color = colors[int(rng.integers(len(colors)))]
    inset = style.wall_thickness / 2 + 0.03
    if shape == "cylinder":
        r = round(rng.uniform(*ranges[0]), 2)
        h = round(rng.uniform(*ranges[1]), 2) if kind != "column" else style.wall_height
        if cell.w < 2 * (r + inset) or cell.h < 2 * (r + inset):
            return {}
        cx = rng.uniform(cell.x0 + inset + r, cell.x1 - inset - r)
        cy = rng.uniform(cell.y0 + inset + r, cell.y1 - inset - r)
        return {"shape": "cylinder", "center": [round(cx, 2), round(cy, 2)], "radius": r, "height": h, "color": color}
    sx, sy, sz = (round(rng.uniform(*r), 2) for r in ranges)
    if against_wall:
        side = int(rng.integers(4))  # 0: south wall, 1: north, 2: west, 3: east
        yaw = 0.0 if side < 2 else 90.0
        along = cell.w if side < 2 else cell.h
        if along < sx + 2 * inset:
            return {}
        t = rng.uniform(inset + sx / 2, along - inset - sx / 2)
        if side == 0:
            cx, cy = cell.x0 + t, cell.y0 + inset + sy / 2
        elif side == 1:
            cx, cy = cell.x0 + t, cell.y1 - inset - sy / 2
        elif side == 2:
            cx, cy = cell.x0 + inset + sy / 2, cell.y0 + t
        else:
            cx, cy = cell.x1 - inset - sy / 2, cell.y0 + t
        yaw += rng.uniform(-3, 3)
    else:
        yaw = float(rng.uniform(0, 180))
        half = math.hypot(sx, sy) / 2
        if cell.w < 2 * (half + inset) or cell.h < 2 * (half + inset):
            return {}
        cx = rng.uniform(cell.x0 + inset + half, cell.x1 - inset - half)
        cy = rng.uniform(cell.y0 + inset + half, cell.y1 - inset - half)
    return {"shape": "box", "center": [round(cx, 2), round(cy, 2)], "size": [sx, sy, sz],
            "yaw_deg": round(yaw, 1), "color": color}


def _furnish(rng: np.random.Generator, style: Style, layout: Layout, density_scale: float) -> list[dict]:
    from app.scenarios.schema import BoxObstacle, CylinderObstacle

    door_centers = np.array([d.center for d in layout.doors]) if layout.doors else np.zeros((0, 2))
    colors = list(style.furniture_colors)
    pieces: list[dict] = []
    footprints: list[Rect | Circle] = []
    for cell in layout.cells:
        area = cell.w * cell.h
        lam = area * style.clutter_per_m2 * density_scale * (0.3 if cell.kind == "corridor" else 1.0)
        kinds = ("plant", "bin", "column") if cell.kind == "corridor" else style.furniture_kinds
        kinds = tuple(k for k in kinds if k in style.furniture_kinds) or ("plant",)
        for _ in range(int(rng.poisson(lam))):
            for _attempt in range(12):
                piece = _random_piece(rng, style, cell, kinds[int(rng.integers(len(kinds)))], colors)
                if not piece:
                    continue
                model = (BoxObstacle if piece["shape"] == "box" else CylinderObstacle).model_validate(piece)
                fp = obstacle_footprint(model)
                bx, by = _boundary_points(fp)
                if len(door_centers):
                    dd = np.min(np.hypot(bx[:, None] - door_centers[None, :, 0], by[:, None] - door_centers[None, :, 1]))
                    if dd < _DOOR_CLEARANCE or fp.contains(door_centers[:, 0], door_centers[:, 1]).any():
                        continue
                if any(float(np.min(o.signed_distance(bx, by))) < _FURNITURE_GAP for o in footprints):
                    continue
                pieces.append(piece)
                footprints.append(fp)
                break
    return pieces


# -- scenes -----------------------------------------------------------------------------------

def _tex(rng: np.random.Generator, kinds: tuple[str, ...], base: str, contrast: float, scale: float) -> dict | None:
    kind = kinds[int(rng.integers(len(kinds)))]
    if not kind:
        return None
    r, g, b = (int(base[i:i + 2], 16) for i in (1, 3, 5))
    f = 1.0 - contrast if (r + g + b) > 300 else 1.0 + contrast
    c2 = "#%02x%02x%02x" % tuple(int(max(0, min(255, v * f))) for v in (r, g, b))
    return {"kind": kind, "color2": c2, "scale": scale}


def _main_island(grid: NavGrid) -> np.ndarray:
    labels, n = label(grid.navigable)
    if n == 0:
        return np.zeros_like(grid.navigable)
    counts = np.bincount(labels.ravel())
    counts[0] = 0
    return labels == int(np.argmax(counts))


def generate_scene(style: Style, rng: np.random.Generator, *, agent_radius: float,
                   resolution: float) -> tuple[dict, NavGrid, np.ndarray]:
    """A scene dict (the file's ``scene:`` block), its grid and its main navigable island."""
    for _attempt in range(20):
        w = round(rng.uniform(*style.width_range), 1)
        d = round(rng.uniform(*style.depth_range), 1)
        cells = _office_cells(rng, style, w, d) if style.layout == "office" else _house_cells(rng, style, w, d)
        layout = Layout(w, d, cells)
        _place_doors(rng, style, layout)
        walls = _wall_segments(layout)
        pick = lambda xs: xs[int(rng.integers(len(xs)))]  # noqa: E731
        wall_color, floor_color = pick(style.wall_colors), pick(style.floor_colors)
        scene = {
            "size": [w, d], "wall_height": style.wall_height, "wall_thickness": style.wall_thickness,
            "floor_color": floor_color, "wall_color": wall_color, "ceiling_color": pick(style.ceiling_colors),
        }
        ft = _tex(rng, style.floor_textures, floor_color, style.texture_contrast, 1.0)
        wt = _tex(rng, style.wall_textures, wall_color, style.texture_contrast, 1.5)
        if ft:
            scene["floor_texture"] = ft
        if wt:
            scene["wall_texture"] = wt
        scene["walls"] = walls
        for density in (1.0, 0.7, 0.4, 0.0):
            scene["obstacles"] = _furnish(rng, style, layout, density)
            grid = NavGrid(SceneSpec.model_validate(scene), agent_radius, resolution)
            island = _main_island(grid)
            # Every door must stay passable and the island must hold nearly all free space.
            doors_ok = all(island[grid.cell(*door.center)] for door in layout.doors)
            if doors_ok and island.sum() >= 0.9 * grid.navigable.sum():
                return scene, grid, island
    raise RuntimeError(f"could not generate a connected {style.name} scene")


def sample_episodes(grid: NavGrid, island: np.ndarray, n: int, rng: np.random.Generator, style: Style,
                    prefix: str) -> list[dict]:
    """Habitat-style PointNav episodes on one island of the grid."""
    i, j = np.nonzero(island & (grid.clearance >= grid.agent_radius + _POINT_MARGIN_M))
    pts = np.stack([(j + 0.5) * grid.resolution, (i + 0.5) * grid.resolution], axis=1)
    lo, hi = style.geodesic_range
    episodes: list[dict] = []
    tries = 0
    while len(episodes) < n and tries < 200 * n:
        tries += 1
        goal = pts[int(rng.integers(len(pts)))]
        goal = (round(float(goal[0]), 2), round(float(goal[1]), 2))
        if not grid.is_navigable(*goal):
            continue
        fieldg = grid.distance_field(goal)
        for _ in range(30):
            start = pts[int(rng.integers(len(pts)))]
            start = (round(float(start[0]), 2), round(float(start[1]), 2))
            geo = float(fieldg.at(*start))
            euc = math.dist(start, goal)
            if not (lo <= geo <= hi) or not grid.is_navigable(*start) or euc < 0.5:
                continue
            if geo / euc < 1.1 and rng.random() > 0.02:  # Habitat's near-straight-line rejection
                continue
            episodes.append({"id": f"{prefix}/{len(episodes):03d}", "start": list(start),
                             "start_heading_deg": round(float(rng.uniform(-180, 180)), 1), "goal": list(goal)})
            break
    if len(episodes) < n:
        raise RuntimeError(f"{prefix}: sampled only {len(episodes)} of {n} episodes")
    return episodes


def scenario_document(name: str, split: str, scene: dict, episodes: list[dict], header: str) -> str:
    doc = {"format": FORMAT_ID, "name": name, "split": split, "scene": scene, "episodes": episodes}
    body = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120)
    text = f"# {header}\n{body}"
    parse_scenario(text, name)  # never write a file the loader would reject
    return text


def generate_split(style_name: str, out: str | Path, scenes: int, episodes_per_scene: int, seed: int,
                   split_label: str | None = None, name_prefix: str | None = None, *, agent_radius: float,
                   resolution: float) -> list[Path]:
    style = STYLES[style_name]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    split = split_label or style_name
    prefix = name_prefix or f"{style_name}"
    written = []
    for k in range(scenes):
        rng = np.random.default_rng([seed, k, sum(map(ord, style_name))])
        scene, grid, island = generate_scene(style, rng, agent_radius=agent_radius, resolution=resolution)
        name = f"{prefix}-{k:03d}"
        eps = sample_episodes(grid, island, episodes_per_scene, rng, style, name)
        path = out / f"{name}.yaml"
        path.write_text(scenario_document(
            name, split, scene, eps,
            f"generated: askhelp scenarios generate --style {style_name} --seed {seed} (scene {k})"))
        written.append(path)
    return written


def build_bundled_splits(root: str | Path, *, agent_radius: float, resolution: float) -> dict[str, list[Path]]:
    """The committed splits, exactly: ``askhelp scenarios bundle`` rewrites them (for
    the simulator's agent radius and grid, which the files depend on)."""
    root = Path(root)
    agent = {"agent_radius": agent_radius, "resolution": resolution}
    out = {
        "train": generate_split("train", root / "train", 36, 25, seed=101, **agent),
        "val": generate_split("val", root / "val", 12, 20, seed=202, **agent),
        # Deploy: where the robot is put to work and helped, and learns from that help
        # (``askhelp improve``). Val's style with other seeds and so other layouts: what it
        # learns there must carry to val, which it never trains on.
        "deploy": generate_split("val", root / "deploy", 24, 25, seed=404, split_label="deploy",
                                 name_prefix="deploy", **agent),
        # Test: sealed, for final reports only (app.tools.sealed). Val's style and size with a seed
        # no other split used; no training, calibration, selection or shipping reads it,
        # and every evaluation on it is entered in results/test-ledger.csv.
        "test": generate_split("val", root / "test", 12, 20, seed=505, split_label="test", name_prefix="test",
                               **agent),
    }
    # Transfer: one office floor carries the 14 fixed test episodes (long routes, like the
    # paper's hand-picked Stata Center set); two more floors carry the larger pool.
    style = STYLES["transfer"]
    rng = np.random.default_rng([303, 0])
    scene, grid, island = generate_scene(style, rng, **agent)
    long_style = Style(**{**style.__dict__, "geodesic_range": (10.0, 35.0)})
    fixed = sample_episodes(grid, island, 14, rng, long_style, "stata-fixed")
    (root / "transfer").mkdir(parents=True, exist_ok=True)
    p = root / "transfer" / "stata-fixed.yaml"
    p.write_text(scenario_document("stata-fixed", "transfer", scene, fixed,
                                   "the 14 fixed transfer episodes (askhelp scenarios bundle)"))
    out["transfer"] = [p] + generate_split("transfer", root / "transfer", 2, 55, seed=303, name_prefix="stata-floor",
                                        **agent)
    return out
