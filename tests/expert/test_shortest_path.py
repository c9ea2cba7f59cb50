"""The shortest-path expert: near-perfect where it knows the building, and its greedy rule
(forward when the heading is as good as the best, else turn toward the best, stop inside
the success radius)."""

from __future__ import annotations

import math

import pytest

from app.expert import ShortestPathExpert
from app.runner import RunSpec, run_many
from app.scenarios.bundled import pooled_episodes, split_path
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig


@pytest.mark.parametrize("split", ["train", "val", "transfer"])
def test_expert_is_near_perfect_on_each_split(split):
    pool = pooled_episodes(split_path(split))
    records, summary = run_many(pool, 6, seed=3, spec=RunSpec("random", "always"), out=None)
    assert summary["success"] == 1.0
    assert summary["spl"] >= 0.9
    assert summary["interaction_rate"] == 1.0
    for r in records:
        assert r.path_length >= r.geodesic_distance * 0.97, "no path can beat the geodesic by much"


def test_it_stops_inside_the_success_radius_and_turns_toward_a_goal_behind_it():
    cfg = SimConfig()
    ep = pooled_episodes(split_path("val"))[0]
    grid = navgrid_for(ep.scene, ep.scene_key, cfg.agent_radius_m, cfg.grid_resolution_m)
    expert = ShortestPathExpert(grid, ep.goal, cfg)
    assert expert.act(ep.goal, 0.0) == Action.STOP
    assert expert.stop_radius < cfg.success_distance_m
    # beside the goal, facing straight away from it: it turns (either way), never steps away
    gx, gy = ep.goal
    for heading in (0.0, math.pi / 2, math.pi, -math.pi / 2):
        x, y = gx - 0.6 * math.cos(heading), gy - 0.6 * math.sin(heading)
        if grid.is_navigable(x, y) and grid.clearance_at(x, y) > cfg.agent_radius_m + 0.3:
            assert expert.act((x, y), heading + math.pi) in (Action.TURN_LEFT, Action.TURN_RIGHT)
            assert expert.act((x, y), heading) == Action.MOVE_FORWARD
            break
    else:
        pytest.skip("no open cell 0.6 m from this goal")
