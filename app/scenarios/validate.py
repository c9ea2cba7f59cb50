"""Semantic checks of scenario files beyond their schema.

The schema catches missing and mistyped fields; this module catches what only the
geometry can tell: a start or goal inside (or too close to) a wall or obstacle, and
a goal that cannot be reached from its start. Navigability is judged for the agent
radius and grid resolution the caller passes (the simulator's, ``SimConfig``).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from app.scenarios.geometry import scene_footprints
from app.scenarios.loader import Scenario, ScenarioError, load_scenario, scenario_files
from app.scenarios.navgrid import NavGrid


def _blocker(scenario: Scenario, point: tuple[float, float]) -> str:
    """Name the wall or obstacle nearest to ``point``, for an error message."""
    scene = scenario.scene
    fps = scene_footprints(scene)
    n_walls = len(scene.walls)
    x, y = np.array([point[0]]), np.array([point[1]])
    dists = [float(fp.signed_distance(x, y)[0]) for fp in fps]
    edge = min(point[0], scene.size[0] - point[0], point[1], scene.size[1] - point[1])
    if not fps or edge < min(dists):
        return f"the floor's edge ({edge:.2f} m away)"
    k = int(np.argmin(dists))
    name = f"walls[{k}]" if k < n_walls else f"obstacles[{k - n_walls}] ({scene.obstacles[k - n_walls].shape})"
    if dists[k] <= 0:
        return f"inside {name}"
    return f"{dists[k]:.2f} m from {name}"


def check_scenario(scenario: Scenario, *, agent_radius: float, resolution: float) -> list[str]:
    """Every geometric problem of one scenario, as messages naming file and episode."""
    src = scenario.path or scenario.name
    grid = NavGrid(scenario.scene, agent_radius, resolution)
    problems: list[str] = []
    fields: dict[tuple[float, float], object] = {}
    for i, ep in enumerate(scenario.episodes):
        where = f"{src}: episodes[{i}] ({ep.episode_id})"
        bad = False
        for label, pt in (("start", ep.start), ("goal", ep.goal)):
            if not grid.is_navigable(*pt):
                problems.append(f"{where}: {label} {list(pt)} is not navigable for an agent of radius "
                                f"{agent_radius} m: {_blocker(scenario, pt)}")
                bad = True
        if bad:
            continue
        if ep.goal not in fields:
            fields[ep.goal] = grid.distance_field(ep.goal)
        d = float(fields[ep.goal].at(*ep.start))  # type: ignore[attr-defined]
        if not math.isfinite(d) or d >= 1e3:
            problems.append(f"{where}: goal {list(ep.goal)} is unreachable from start {list(ep.start)}")
    return problems


def validate_path(path: str | Path, *, agent_radius: float, resolution: float) -> tuple[list[str], int, int]:
    """(problems, files checked, episodes checked) for a file or folder."""
    problems: list[str] = []
    try:
        files = scenario_files(path)
    except ScenarioError as exc:
        return [str(exc)], 0, 0
    names: dict[str, Path] = {}
    n_eps = 0
    for f in files:
        try:
            sc = load_scenario(f)
        except ScenarioError as exc:
            problems.append(str(exc))
            continue
        if sc.name in names:
            problems.append(f"{f}: name {sc.name!r} is already used by {names[sc.name]}")
        names[sc.name] = f
        n_eps += len(sc.episodes)
        problems.extend(check_scenario(sc, agent_radius=agent_radius, resolution=resolution))
    return problems, len(files), n_eps
