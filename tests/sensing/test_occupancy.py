"""The robot's own map: every cell it marks comes from a depth ray the robot cast, placed by
its odometry; and the walls it marks are where the scene's walls are (the test reads the
true map to check that; the map never does)."""

from __future__ import annotations

import math

import numpy as np

from app.expert import ShortestPathExpert
from app.scenarios.bundled import pooled_episodes, split_path
from app.scenarios.geometry import scene_footprints
from app.scenarios.navgrid import navgrid_for
from app.sensing.occupancy import FREE, WALL, OccupancyMap, ray_cells, scan_rays
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv

ROW_W, ROW_H = 64, 48


def _odometry(start: tuple[float, float, float], x: float, y: float, heading: float) -> tuple[float, float, float]:
    """The pose GPS + compass give: in the frame of the episode's start."""
    c, s = math.cos(-start[2]), math.sin(-start[2])
    dx, dy = x - start[0], y - start[1]
    return (c * dx - s * dy, s * dx + c * dy, heading - start[2])


def _play(max_steps: int = 60):
    cfg = SimConfig()
    ep = pooled_episodes(split_path("val"))[3]
    env = PointNavEnv([ep], cfg)
    obs, _ = env.reset(seed=0, options={"episode": ep})
    grid = navgrid_for(ep.scene, ep.scene_key, cfg.agent_radius_m, cfg.grid_resolution_m)
    expert = ShortestPathExpert(grid, ep.goal, cfg)
    start = (*env.sim.position, env.sim.heading)
    m = OccupancyMap()
    cast = []
    for _ in range(max_steps):
        pose = _odometry(start, *env.sim.position, env.sim.heading)
        row = env.sim.render_depth(ROW_W, ROW_H)[ROW_H // 2]
        goal = tuple(float(v) for v in obs["pointgoal_with_gps_compass"])
        m.observe(pose, row, cfg.hfov_deg, goal)
        cast.append((pose, row.copy()))
        action = expert.act(env.sim.position, env.sim.heading)
        obs, _, done, _, _ = env.step(int(action))
        if done:
            break
    env.close()
    return ep, start, m, cast, cfg


def test_every_cell_the_map_marks_comes_from_a_ray_the_robot_cast():
    ep, start, m, cast, cfg = _play()
    # the rays the map kept are exactly those of the depth rows the robot saw, at its odometry pose
    expected_rays = [r for pose, row in cast for r in scan_rays(row, cfg.hfov_deg, pose, m.max_range)]
    assert m.rays == expected_rays and len(m.rays) == ROW_W * len(cast)
    # and every free or wall cell is one those rays passed through or ended in
    explained: dict[tuple[int, int], set[int]] = {}
    for r in m.rays:
        for c in ray_cells(r, m.resolution, include_end=not r.hit):
            explained.setdefault(c, set()).add(FREE)
        if r.hit:
            explained.setdefault(m.cell(*r.end()), set()).add(WALL)
    assert set(m.cells) == set(explained)
    assert all(v in explained[c] for c, v in m.cells.items())
    counts = m.counts()
    assert counts["free"] > 100 and counts["wall"] > 20 and counts["frontier"] > 0
    assert m.goal is not None and len(m.trail) == len(cast)


def test_the_walls_it_marks_are_where_the_scene_has_them():
    ep, start, m, _, _ = _play()
    shapes = scene_footprints(ep.scene)
    c, s = math.cos(start[2]), math.sin(start[2])
    walls = [cell for cell, v in m.cells.items() if v == WALL]
    near = 0
    for i, j in walls:
        lx, ly = (i + 0.5) * m.resolution, (j + 0.5) * m.resolution  # the cell's centre, start frame
        wx, wy = start[0] + c * lx - s * ly, start[1] + s * lx + c * ly
        sx, sy = ep.scene.size
        edge = min(wx, wy, sx - wx, sy - wy)  # the floor's edge blocks too
        d = min([float(f.signed_distance(np.array(wx), np.array(wy))) for f in shapes] + [edge])
        near += d <= m.resolution * 1.5
    assert near / len(walls) >= 0.9, f"{near} of {len(walls)} wall cells lie on a wall"
    # the goal placed from the goal vector is the episode's goal, in the start frame
    gx, gy = ep.goal[0] - start[0], ep.goal[1] - start[1]
    assert math.isclose(m.goal[0], c * gx + s * gy, abs_tol=0.05) and math.isclose(m.goal[1], -s * gx + c * gy,
                                                                                     abs_tol=0.05)
