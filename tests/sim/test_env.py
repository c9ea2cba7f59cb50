"""PointNavEnv: Gymnasium conformance and Habitat PointNav semantics on real pybullet."""

from __future__ import annotations

import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from app.scenarios.loader import parse_scenario
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv

ROOM = """
format: askhelp-scenario/1
name: room
split: test
scene:
  size: [6.0, 4.0]
  walls: [[[0, 0], [6, 0]], [[6, 0], [6, 4]], [[6, 4], [0, 4]], [[0, 4], [0, 0]]]
  obstacles:
    - {shape: box, center: [3.0, 2.0], size: [0.4, 4.0, 1.0]}
episodes:
  - {start: [1.0, 1.0], start_heading_deg: 0, goal: [2.0, 1.0]}
  - {start: [1.0, 2.0], start_heading_deg: 90, goal: [5.0, 2.0]}
"""


@pytest.fixture()
def room_env():
    sc = parse_scenario(ROOM.replace("size: [0.4, 4.0, 1.0]", "size: [0.4, 2.0, 1.0]"), "room.yaml")
    env = PointNavEnv(sc.episodes)
    yield env
    env.close()


def test_check_env_passes(example_scenario):
    env = PointNavEnv(example_scenario.episodes, render_mode="rgb_array")
    check_env(env, skip_render_check=False)
    env.close()


def test_observation_contents(room_env):
    obs, info = room_env.reset(seed=0, options={"episode_index": 0})
    assert obs["rgb"].shape == (64, 64, 3) and obs["rgb"].dtype == np.uint8
    assert obs["rgb"].std() > 1.0, "the camera should see a textured, lit room"
    rho, phi = obs["pointgoal_with_gps_compass"]
    assert rho == pytest.approx(1.0, abs=1e-5) and phi == pytest.approx(0.0, abs=1e-5)
    assert room_env.render() is None  # no render_mode given


def test_actions_move_and_turn_as_configured(room_env):
    room_env.reset(options={"episode_index": 0})
    _, _, _, _, info = room_env.step(int(Action.MOVE_FORWARD))
    assert info["position"][0] == pytest.approx(1.25, abs=1e-6)
    _, _, _, _, info = room_env.step(int(Action.TURN_LEFT))
    assert info["heading"] == pytest.approx(math.radians(10), abs=1e-9)
    obs, _, _, _, info = room_env.step(int(Action.TURN_RIGHT))
    obs, _, _, _, info = room_env.step(int(Action.TURN_RIGHT))
    assert info["heading"] == pytest.approx(math.radians(-10), abs=1e-9)
    # the goal is now 10 degrees to the agent's left
    assert obs["pointgoal_with_gps_compass"][1] == pytest.approx(math.radians(10), abs=1e-3)


def test_configurable_step_and_turn():
    sc = parse_scenario(ROOM, "room.yaml")
    env = PointNavEnv(sc.episodes, SimConfig(forward_step_m=0.1, turn_angle_deg=30, rgb_width=96, rgb_height=80))
    obs, _ = env.reset(options={"episode_index": 0})
    assert obs["rgb"].shape == (80, 96, 3)
    _, _, _, _, info = env.step(int(Action.MOVE_FORWARD))
    assert info["position"][0] == pytest.approx(1.1, abs=1e-6)
    _, _, _, _, info = env.step(int(Action.TURN_LEFT))
    assert info["heading"] == pytest.approx(math.radians(30))
    env.close()


def test_collision_slides_along_wall_and_is_counted(room_env):
    room_env.reset(options={"episode_index": 0})
    sim = room_env.sim
    sim.set_pose(1.0, 0.35, math.radians(-60))  # heading into the south wall at an angle
    collisions = 0
    for _ in range(4):
        _, _, _, _, info = room_env.step(int(Action.MOVE_FORWARD))
        collisions += info["collided"]
    x, y = info["position"]
    assert collisions >= 1 and info["collisions"] == collisions
    assert y >= 0.075 + SimConfig.agent_radius_m - 1e-3, "the agent must never enter the wall"
    assert x > 1.3, "Habitat-style sliding carries the agent along the wall"


def test_blocking_without_sliding():
    sc = parse_scenario(ROOM, "room.yaml")
    env = PointNavEnv(sc.episodes, SimConfig(allow_sliding=False))
    env.reset(options={"episode_index": 0})
    env.sim.set_pose(2.5, 1.0, 0.0)  # facing the partition at x = 2.8
    _, _, _, _, info = env.step(int(Action.MOVE_FORWARD))
    assert info["collided"] and info["position"][0] <= 2.8 - SimConfig.agent_radius_m + 1e-6
    env.close()


def test_stop_near_goal_succeeds_and_far_fails(room_env):
    room_env.reset(options={"episode_index": 0})
    for _ in range(4):
        room_env.step(int(Action.MOVE_FORWARD))
    _, reward, terminated, truncated, info = room_env.step(int(Action.STOP))
    assert terminated and not truncated and info["success"]
    assert reward > 2.0  # Habitat's success bonus (2.5) minus slack
    room_env.reset(options={"episode_index": 0})
    _, _, terminated, _, info = room_env.step(int(Action.STOP))
    assert terminated and not info["success"]


def test_step_limit_truncates():
    sc = parse_scenario(ROOM, "room.yaml")
    env = PointNavEnv(sc.episodes, SimConfig(max_episode_steps=5))
    env.reset(options={"episode_index": 0})
    for k in range(5):
        _, _, terminated, truncated, _ = env.step(int(Action.TURN_LEFT))
    assert truncated and not terminated
    with pytest.raises(RuntimeError):
        env.step(int(Action.TURN_LEFT))
    env.close()


def test_reward_is_progress_minus_slack(room_env):
    room_env.reset(options={"episode_index": 0})
    _, reward, _, _, info = room_env.step(int(Action.MOVE_FORWARD))
    assert reward == pytest.approx(0.25 - 0.01, abs=0.02)


def test_display_render_is_high_resolution(example_scenario):
    env = PointNavEnv(example_scenario.episodes, render_mode="rgb_array")
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (480, 640, 3)
    env.close()


def test_peek_predicts_the_step_without_taking_it(room_env):
    """The console renders the operator's possible next views ahead from peek(): it must
    match what step() then does, sliding along a wall included, and move nothing."""
    room_env.reset(options={"episode_index": 0})
    sim = room_env.sim
    for pose in [(1.0, 1.0, 0.0), (1.0, 0.35, math.radians(-60))]:
        for action in (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT):
            sim.set_pose(*pose)
            before = (*sim.position, sim.heading)
            predicted = sim.peek(action)
            assert (*sim.position, sim.heading) == before
            sim.step(action)
            assert (*sim.position, sim.heading) == predicted
            view_there = sim.render(80, 60)
            sim.set_pose(*before)
            assert np.array_equal(sim.render(80, 60, pose=predicted), view_there)
