"""``PointNavEnv``: the Habitat PointNav task as a Gymnasium environment.

Observations follow Habitat's sensor names: ``rgb`` (egocentric camera) and
``pointgoal_with_gps_compass`` (distance to the goal and its angle in the agent's
frame, positive to the left). The episode ends when the agent calls ``stop``
(success if within ``success_distance_m`` of the goal) or after
``max_episode_steps`` actions. The reward is Habitat's PointNav reward.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from app.measures import metrics
from app.scenarios.loader import Episode, ScenarioError
from app.scenarios.navgrid import GeodesicField, NavGrid, navgrid_for
from app.sim.config import Action, SimConfig
from app.sim.simulator import Simulator


@dataclass
class EpisodeState:
    """What the task tracks during one episode; read by the step loop for metrics."""

    episode: Episode
    grid: NavGrid
    distance_field: GeodesicField
    geodesic_start: float
    steps: int = 0
    collisions: int = 0
    path_length: float = 0.0
    distance_to_goal: float = math.inf
    called_stop: bool = False
    success: bool = False
    done: bool = False


@dataclass(frozen=True)
class EnvSnapshot:
    """A moment of an episode (:meth:`PointNavEnv.snapshot`): the task state and the pose."""

    state: EpisodeState
    x: float
    y: float
    heading: float


class PointNavEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        episodes: Sequence[Episode],
        config: SimConfig | None = None,
        render_mode: str | None = None,
        simulator: Simulator | None = None,
    ) -> None:
        if not episodes:
            raise ValueError("PointNavEnv needs at least one episode")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"unsupported render_mode {render_mode!r}")
        self.config = config or SimConfig()
        self.episodes = list(episodes)
        self.render_mode = render_mode
        self.sim = simulator or Simulator(self.config)
        self._owns_sim = simulator is None
        c = self.config
        self.observation_space = spaces.Dict(
            {
                "rgb": spaces.Box(0, 255, (c.rgb_height, c.rgb_width, 3), dtype=np.uint8),
                "pointgoal_with_gps_compass": spaces.Box(
                    np.array([0.0, -math.pi], dtype=np.float32),
                    np.array([np.finfo(np.float32).max, math.pi], dtype=np.float32),
                    dtype=np.float32,
                ),
            }
        )
        self.action_space = spaces.Discrete(len(Action))
        self.state: EpisodeState | None = None
        self._next_index = 0

    # -- gymnasium API ----------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode: ``options={"episode": Episode}`` or ``{"episode_index": i}``;
        otherwise one drawn with the env's seeded generator (Habitat's shuffled iterator)."""
        super().reset(seed=seed)
        options = options or {}
        if "episode" in options:
            episode = options["episode"]
        elif "episode_index" in options:
            episode = self.episodes[int(options["episode_index"]) % len(self.episodes)]
        else:
            episode = self.episodes[int(self.np_random.integers(len(self.episodes)))]
        self._begin(episode)
        return self._observation(), self._info(collided=False)

    def step(self, action):
        if self.state is None or self.state.done:
            raise RuntimeError("step() called on a finished or unstarted episode; call reset()")
        st = self.state
        act = Action(int(action))
        before = st.distance_to_goal
        collided = False
        if act == Action.STOP:
            st.called_stop = True
        else:
            prev = self.sim.position
            moved = self.sim.step(act)
            collided = moved.collided
            st.collisions += int(collided)
            st.path_length += math.dist(prev, self.sim.position)
        st.steps += 1
        st.distance_to_goal = self._geodesic_to_goal()
        st.success = metrics.success(st.called_stop, self._euclidean_to_goal(), self.config.success_distance_m)
        terminated = st.called_stop
        truncated = not terminated and st.steps >= self.config.max_episode_steps
        st.done = terminated or truncated
        reward = self.config.slack_reward
        if math.isfinite(before) and math.isfinite(st.distance_to_goal):
            reward += before - st.distance_to_goal
        if st.success:
            reward += self.config.success_reward
        return self._observation(), float(reward), terminated, truncated, self._info(collided=collided)

    def render(self):
        if self.render_mode == "rgb_array":
            return self.sim.render_display()
        return None

    def close(self) -> None:
        if self._owns_sim:
            self.sim.close()

    # -- counterfactuals ----------------------------------------------------------------------
    def snapshot(self) -> EnvSnapshot:
        """Everything the rest of the episode depends on: the task's counters and the
        agent's pose. The world is otherwise static, so restoring a snapshot and stepping
        replays exactly what stepping from the original moment would have done: what lets
        a simulator answer what a person never can (would the robot have made it alone?)."""
        if self.state is None:
            raise RuntimeError("snapshot() before reset(): no episode to snapshot")
        x, y = self.sim.position
        return EnvSnapshot(replace(self.state), x, y, self.sim.heading)

    def restore(self, snap: EnvSnapshot) -> dict[str, np.ndarray]:
        """Return to ``snap`` (taken in this env, on the episode it is playing) and give the
        observation there again."""
        st = snap.state
        self.sim.load_scene(st.episode.scene, st.episode.scene_key)  # a no-op on the same scene
        self.sim.set_pose(snap.x, snap.y, snap.heading)
        self.state = replace(st)
        return self._observation()

    # -- internals --------------------------------------------------------------------------
    def _begin(self, episode: Episode) -> None:
        grid = navgrid_for(episode.scene, episode.scene_key, self.config.agent_radius_m, self.config.grid_resolution_m)
        if not grid.is_navigable(*episode.start):
            raise ScenarioError(f"episode {episode.episode_id}: start {list(episode.start)} is not navigable "
                                f"(inside or too close to a wall/obstacle for an agent of radius "
                                f"{self.config.agent_radius_m} m)")
        field = grid.distance_field(episode.goal)
        geodesic = float(field.at(*episode.start))
        if not math.isfinite(geodesic) or geodesic >= 1e3:
            raise ScenarioError(f"episode {episode.episode_id}: goal {list(episode.goal)} is not reachable "
                                f"from start {list(episode.start)}")
        self.sim.load_scene(episode.scene, episode.scene_key)
        self.sim.set_pose(episode.start[0], episode.start[1], math.radians(episode.start_heading_deg))
        self.state = EpisodeState(episode, grid, field, geodesic, distance_to_goal=geodesic)

    def _euclidean_to_goal(self) -> float:
        x, y = self.sim.position
        gx, gy = self.state.episode.goal  # type: ignore[union-attr]
        return math.hypot(gx - x, gy - y)

    def _geodesic_to_goal(self) -> float:
        return self.state.distance_field.distance(*self.sim.position)  # type: ignore[union-attr]

    def pointgoal(self) -> np.ndarray:
        x, y = self.sim.position
        gx, gy = self.state.episode.goal  # type: ignore[union-attr]
        rho = math.hypot(gx - x, gy - y)
        phi = math.atan2(gy - y, gx - x) - self.sim.heading
        phi = math.atan2(math.sin(phi), math.cos(phi))
        return np.array([rho, phi], dtype=np.float32)

    def _observation(self) -> dict[str, np.ndarray]:
        return {"rgb": self.sim.render(), "pointgoal_with_gps_compass": self.pointgoal()}

    def _info(self, collided: bool) -> dict[str, Any]:
        st = self.state
        assert st is not None
        x, y = self.sim.position
        return {
            "episode_id": st.episode.episode_id,
            "position": (x, y),
            "heading": self.sim.heading,
            "distance_to_goal": st.distance_to_goal,
            "collided": collided,
            "collisions": st.collisions,
            "steps": st.steps,
            "success": st.success,
        }


def make_split_env(split: str = "train", config: SimConfig | None = None, render_mode: str | None = None) -> PointNavEnv:
    """Entry point for ``gymnasium.make("askhelp/PointNav-v0", split=...)``."""
    from app.scenarios.bundled import split_episodes

    return PointNavEnv(split_episodes(split), config, render_mode=render_mode)
