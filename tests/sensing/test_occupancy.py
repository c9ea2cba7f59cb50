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
from app.sensing.mapper import odometry
from app.sensing.occupancy import FREE, WALL, OccupancyMap, ray_cells, scan_rays
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv

ROW_W, ROW_H = 64, 48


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
        pose = odometry(start, env.sim.position, env.sim.heading)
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


def test_the_operators_map_is_drawn_from_the_robots_map_alone():
    """The console's aid: what it paints free, wall or unknown is what the map says, at
    the robot's pose, and a window the robot has not seen is all unknown."""
    from app.console.drawing.sensed_map import FREE_RGB, FRONTIER_RGB, UNKNOWN_RGB, WALL_RGB, draw_sensed_map

    _, _, m, cast, _ = _play(max_steps=30)
    pose = cast[-1][0]
    img = draw_sensed_map(m, pose, size_px=240, window_m=12.0)
    assert img.shape == (240, 240, 3) and img.dtype == np.uint8
    colours = {tuple(c) for c in img.reshape(-1, 3)}
    assert {FREE_RGB, WALL_RGB, UNKNOWN_RGB} <= colours
    # a cell's pixel shows the cell's state (sampled at cell centres away from the drawn marks)
    px_per_cell = 240 / 120
    i0, j0 = math.floor((pose[0] - 6.0) / m.resolution), math.floor((pose[1] - 6.0) / m.resolution)
    checked, frontier = 0, m.frontier()
    for (i, j), v in list(m.cells.items())[::3]:
        cx, cy = (i + 0.5) * m.resolution, (j + 0.5) * m.resolution
        if math.hypot(cx - pose[0], cy - pose[1]) > 4.5 or any(math.hypot(cx - x, cy - y) < 0.3 for x, y in m.trail) \
                or math.hypot(cx - m.goal[0], cy - m.goal[1]) < 0.8 or math.hypot(cx - pose[0], cy - pose[1]) < 0.8:
            continue
        col = int((i - i0 + 0.5) * px_per_cell)
        row = int(240 - (j - j0 + 0.5) * px_per_cell)
        if 2 <= col < 238 and 2 <= row < 238:
            want = WALL_RGB if v == WALL else FRONTIER_RGB if (i, j) in frontier else FREE_RGB
            assert tuple(int(c) for c in img[row, col]) == want
            checked += 1
    assert checked > 20
    far = draw_sensed_map(m, (pose[0] + 100.0, pose[1], pose[2]), size_px=120)
    inner = far[10:-10, 10:-10].reshape(-1, 3)
    seen = {tuple(int(v) for v in c) for c in inner}
    assert UNKNOWN_RGB in seen and FREE_RGB not in seen and WALL_RGB not in seen  # nothing known out there


def test_a_scan_traced_at_once_marks_the_cells_ray_by_ray_tracing_marks():
    """The map traces a step's rays in one array pass (scan_cells); the cells must be those
    ray_cells gives one ray at a time, rays that hit and rays that reach the range alike."""
    from app.sensing.occupancy import Ray, scan_cells

    rng = np.random.default_rng(7)
    for _ in range(40):
        rays = [Ray((float(rng.uniform(-20, 20)), float(rng.uniform(-20, 20))), float(rng.uniform(-4, 4)),
                    float(rng.choice([rng.uniform(0.0, 5.0), 5.0, 0.0, 0.049])), bool(rng.random() < 0.7))
                for _ in range(int(rng.integers(1, 70)))]
        free, walls = scan_cells(rays, 0.1)
        want_free = {c for r in rays for c in ray_cells(r, 0.1, include_end=not r.hit)}
        want_walls = {(math.floor(r.end()[0] / 0.1), math.floor(r.end()[1] / 0.1)) for r in rays if r.hit}
        assert set(free) == want_free and len(free) == len(want_free)
        assert set(walls) == want_walls and len(walls) == len(want_walls)
