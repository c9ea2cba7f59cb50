"""Vectorised expert-labelled rollouts for imitation learning.

Each worker process steps ``num_envs`` environments in lock-step, runs the learner
(when there is one) on all of them as one batch, and labels every visited state
with the shortest-path expert's action. With ``beta`` = 1 the expert drives
(behaviour cloning data); with ``beta`` < 1 the learner drives part of the time and
the expert only labels (DAgger: the learner sees the states its own mistakes lead to).
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from app import executors
from app.expert import ShortestPathExpert
from app.scenarios.loader import Episode
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from policies.nav.network import NUM_ACTIONS, NavNetConfig, NavPolicy

START_ACTION = NUM_ACTIONS  # the "previous action" fed at an episode's first step


@dataclass
class Trajectory:
    """One episode's states and labels, in step order."""

    episode_id: str
    rgb: np.ndarray  # (T, H, W, 3) uint8
    pointgoal: np.ndarray  # (T, 2) float32
    prev_action: np.ndarray  # (T,) int64, START_ACTION at t = 0
    expert_action: np.ndarray  # (T,) int64: the label
    success: bool
    label_mask: np.ndarray | None = None
    """(T,) float32: which steps carry a label. None: every step (the expert labels all);
    interventions label only the steps a helper drove (policies.nav.finetune)."""

    def __len__(self) -> int:
        return len(self.expert_action)


def _state_bytes(policy: NavPolicy | None) -> bytes | None:
    if policy is None:
        return None
    buf = io.BytesIO()
    torch.save(policy.state_dict(), buf)
    return buf.getvalue()


def _collect_chunk(shared, jobs: list[tuple[Episode, int]]) -> list[Trajectory]:
    state, net_cfg, beta, sim_cfg, max_steps, num_envs, greedy = shared
    torch.set_num_threads(1)
    policy = None
    if state is not None:
        policy = NavPolicy(NavNetConfig(**net_cfg))
        policy.load_state_dict(torch.load(io.BytesIO(state), weights_only=True))
        policy.eval()
    num_envs = max(1, min(num_envs, len(jobs)))
    envs = [PointNavEnv([jobs[0][0]], sim_cfg) for _ in range(num_envs)]
    pending = list(jobs)
    slots: list[dict | None] = [None] * num_envs
    hidden = torch.zeros(1, num_envs, NavNetConfig(**net_cfg).hidden_dim)
    out: list[Trajectory] = []

    def start(i: int) -> None:
        if not pending:
            slots[i] = None
            return
        ep, seed = pending.pop(0)
        obs, _ = envs[i].reset(seed=seed, options={"episode": ep})
        grid = navgrid_for(ep.scene, ep.scene_key, sim_cfg.agent_radius_m, sim_cfg.grid_resolution_m)
        slots[i] = {"ep": ep, "obs": obs, "expert": ShortestPathExpert(grid, ep.goal, sim_cfg),
                    "rng": np.random.default_rng(seed), "prev": START_ACTION,
                    "rgb": [], "pg": [], "pa": [], "ea": []}
        hidden[:, i] = 0.0

    for i in range(num_envs):
        start(i)
    while any(s is not None for s in slots):
        active = [i for i, s in enumerate(slots) if s is not None]
        learner_actions = {}
        if policy is not None:
            rgb = torch.from_numpy(np.stack([slots[i]["obs"]["rgb"] for i in active]))
            pg = torch.from_numpy(np.stack([slots[i]["obs"]["pointgoal_with_gps_compass"] for i in active]))
            pa = torch.tensor([slots[i]["prev"] for i in active])
            with torch.inference_mode():
                o = policy.step(rgb, pg, pa, hidden[:, active])
            hidden[:, active] = o.hidden
            probs = o.probs.numpy()
            for k, i in enumerate(active):
                p = probs[k] / probs[k].sum()
                learner_actions[i] = int(np.argmax(p)) if greedy else int(slots[i]["rng"].choice(NUM_ACTIONS, p=p))
        for i in active:
            s = slots[i]
            env = envs[i]
            label = int(s["expert"].act(env.sim.position, env.sim.heading))
            s["rgb"].append(s["obs"]["rgb"])
            s["pg"].append(s["obs"]["pointgoal_with_gps_compass"])
            s["pa"].append(s["prev"])
            s["ea"].append(label)
            use_expert = policy is None or s["rng"].random() < beta
            action = label if use_expert else learner_actions[i]
            obs, _, terminated, truncated, info = env.step(action)
            s["obs"], s["prev"] = obs, action
            if terminated or truncated or len(s["ea"]) >= max_steps:
                out.append(Trajectory(s["ep"].episode_id, np.stack(s["rgb"]), np.stack(s["pg"]).astype(np.float32),
                                      np.array(s["pa"], dtype=np.int64), np.array(s["ea"], dtype=np.int64),
                                      bool(info["success"])))
                start(i)
    for env in envs:
        env.close()
    return out


def collect(episodes: Sequence[Episode], seeds: Sequence[int], policy: NavPolicy | None, beta: float,
            sim_cfg: SimConfig, max_steps: int, workers: int = 2, num_envs: int = 8, greedy: bool = False,
            progress=None) -> list[Trajectory]:
    """Roll out every (episode, seed) once; returns one :class:`Trajectory` each."""
    jobs = list(zip(episodes, seeds))
    state = _state_bytes(policy)
    net_cfg = policy.config_dict() if policy is not None else NavNetConfig().__dict__
    # Small chunks keep both workers busy to the end and let the progress bar move.
    chunk = max(1, min(num_envs * 2, len(jobs) // max(1, workers * 4) or 1))
    chunks = [jobs[i:i + chunk] for i in range(0, len(jobs), chunk)]
    # The learner's weights travel once with the shared settings (a cluster's object store);
    # each chunk steps its slots in one batched forward, so the chunks, not who runs them,
    # shape the data: cut the same way for the same worker count on any executor.
    shared = (state, net_cfg, beta, sim_cfg, max_steps, num_envs, greedy)
    out: list[Trajectory] = []
    for res, c in zip(executors.current(workers).map(_collect_chunk, shared, chunks), chunks):
        out += res
        if progress:
            progress(len(c))
    return out


__all__ = ["Action", "START_ACTION", "Trajectory", "collect"]
