"""Episodes played by the frozen nav policy under an interaction policy being trained.

Rollout workers each step ``num_envs`` environments in lock-step through the same
:class:`app.episode.loop.EpisodeRun` loop the runner uses: the nav policy proposes (one
batched forward), the gate decides (one batched forward, sampled), the shortest-path
expert acts when help was asked. Each episode comes back with what PPO needs: the
gate's inputs theta_t, its action and log-probability, its probabilities (for the
certainty c_t in the reward) and the progress made at every step.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import torch

from app import executors
from app.episode.loop import EpisodeRun
from app.executors.files import recording
from app.measures import metrics
from app.roles.gates import DecidedGate, stops_short
from app.roles.helpers import ExpertHelper
from app.roles.takeover import TakeoverConfig
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.tools.seeds import LEARNED_GATE_SALT, draw_seed
from policies.gate.network import ASK, GateNetConfig, GatePolicy, theta_for
from policies.nav.batched import BatchedNav
from policies.nav.checkpoint import load_checkpoint


@dataclass
class GateEpisode:
    episode_id: str
    theta: np.ndarray  # (T, D) float32
    action: np.ndarray  # (T,) int64: 1 = asked
    logprob: np.ndarray  # (T,) float32
    probs: np.ndarray  # (T, 2) float32
    progress: np.ndarray  # (T,) float32: geodesic metres gained at each step
    success: bool
    spl: float
    decided: np.ndarray | None = None
    """(T,) bool: steps whose action the gate chose (None: all). Under sustained takeovers
    the first ``min_steps`` of a takeover are the helper's, whatever the gate says, so
    they carry no gate decision to learn from."""

    def decision_mask(self) -> np.ndarray:
        return np.ones(len(self), dtype=bool) if self.decided is None else self.decided

    def __len__(self) -> int:
        return len(self.action)

    @property
    def handovers(self) -> int:
        """Times control passed to the helper (a step asked after one that did not)."""
        asked = self.action == ASK
        return int(asked[0]) + int((asked[1:] & ~asked[:-1]).sum()) if len(asked) else 0

    @property
    def interaction_rate(self) -> float:
        return metrics.interaction_rate(int((self.action == ASK).sum()), len(self))


def play_chunk(nav: torch.nn.Module, slots: Callable[[int, Episode], list[PointNavEnv]],
               jobs: list[tuple[Episode, int]], gate_state: bytes, gate_cfg: dict, sim_cfg: SimConfig, num_envs: int,
               greedy_gate: bool, takeover: TakeoverConfig, stop_check: bool = False) -> list[GateEpisode]:
    """Play (episode, seed) jobs to the end in ``slots(n, first_episode)`` environments;
    pure in its arguments (every episode resets its environment: scene, pose, seeds).
    ``stop_check``: a step where the nav policy would stop short of the goal is the
    helper's, as :class:`app.roles.gates.StopCheck` makes it when the gate is run."""
    gate = GatePolicy(GateNetConfig(**gate_cfg))
    gate.load_state_dict(torch.load(io.BytesIO(gate_state), weights_only=True))
    gate.eval()
    n = max(1, min(num_envs, len(jobs)))
    batch = BatchedNav(nav, n)
    envs = slots(n, jobs[0][0])
    helpers = [ExpertHelper(sim_cfg) for _ in range(n)]
    gates = [DecidedGate("learned") for _ in range(n)]  # each slot's decision comes from the batched forward
    pending = list(jobs)
    runs: list[EpisodeRun | None] = [None] * n
    logs: list[dict] = [{} for _ in range(n)]
    rngs = [np.random.default_rng(0) for _ in range(n)]
    out: list[GateEpisode] = []

    def start(i: int) -> None:
        if not pending:
            runs[i] = None
            return
        ep, seed = pending.pop(0)
        helpers[i].reset(ep, seed)
        runs[i] = EpisodeRun(envs[i], ep, seed, batch.agent(i), gates[i], helper_name="expert", takeover=takeover,
                             scripted_helper=False)  # ask and release are the gate's to learn
        rngs[i] = np.random.default_rng(draw_seed(seed, LEARNED_GATE_SALT))
        logs[i] = {"theta": [], "action": [], "logprob": [], "probs": [], "decided": [],
                   "dist": [runs[i].record.geodesic_distance]}

    for i in range(n):
        start(i)
    while any(r is not None for r in runs):
        active = [i for i, r in enumerate(runs) if r is not None]
        obs = [runs[i].observation for i in active]
        batch.forward(active, obs)
        feats = torch.from_numpy(np.stack([batch.pending[i].features for i in active]))
        pg = torch.from_numpy(np.stack([o["pointgoal_with_gps_compass"] for o in obs]).astype(np.float32))
        recent = torch.from_numpy(np.stack([runs[i].recent.features() for i in active])) if gate.cfg.recent else None
        hidden = torch.from_numpy(np.stack([batch.pending[i].extras["hidden"] for i in active])) \
            if gate.cfg.nav_hidden_dim else None
        take_steps = [runs[i].open_takeover.steps if runs[i].open_takeover else 0 for i in active]
        theta = theta_for(gate.cfg, feats, pg, recent, hidden, torch.tensor(take_steps))
        with torch.inference_mode():
            probs = gate.probs(theta).numpy().astype(np.float64)
        for k, i in enumerate(active):
            p = probs[k] / probs[k].sum()
            a = int(np.argmax(p)) if greedy_gate else int(rngs[i].random() < p[ASK])
            run = runs[i]
            forced = run.open_takeover is not None and not run.open_takeover.may_release(takeover)
            forced = forced or (stop_check and stops_short(run.observation, batch.pending[i], sim_cfg))
            if forced:
                a = ASK
            gates[i].decision = a == ASK
            decision = run.decide()
            step = run.execute(helpers[i].act(run.observation, run.context()) if decision.help_requested else None)
            log = logs[i]
            log["theta"].append(theta[k].numpy())
            log["action"].append(a)
            log["logprob"].append(float(np.log(max(p[a], 1e-12))))
            log["probs"].append(p.astype(np.float32))
            log["decided"].append(not forced)
            log["dist"].append(step.distance_to_goal)
            if run.done:
                d = np.array(log["dist"], dtype=np.float64)
                d[~np.isfinite(d)] = np.nan
                progress = np.nan_to_num(d[:-1] - d[1:], nan=0.0)
                out.append(GateEpisode(run.episode.episode_id, np.stack(log["theta"]).astype(np.float32),
                                       np.array(log["action"], dtype=np.int64),
                                       np.array(log["logprob"], dtype=np.float32), np.stack(log["probs"]),
                                       progress.astype(np.float32), run.record.success, run.record.spl,
                                       None if not (takeover.sustained or stop_check) else
                                       np.array(log["decided"], dtype=bool)))
                start(i)
    return out


class GateRolloutWorker:
    """One rollout worker: it holds the frozen nav policy and its environment slots from
    one PPO iteration to the next, and is handed the gate's current weights each time."""

    def __init__(self, nav_path: str, sim_cfg: SimConfig, num_envs: int) -> None:
        torch.set_num_threads(1)
        self.nav = load_checkpoint(nav_path or None)
        self.sim_cfg, self.num_envs = sim_cfg, num_envs
        self.envs: list[PointNavEnv] = []

    def _slots(self, n: int, first: Episode) -> list[PointNavEnv]:
        while len(self.envs) < n:
            self.envs.append(PointNavEnv([first], self.sim_cfg))
        return self.envs[:n]

    def play(self, gate_args: tuple[bytes, dict, bool, TakeoverConfig, bool], jobs: list[tuple[Episode, int]]
             ) -> list[GateEpisode]:
        """Play the jobs with the gate whose weights and architecture ``gate_args`` carry
        (with whether to take its arg-max instead of sampling, the takeover rules and
        whether short STOPs are the helper's)."""
        gate_state, gate_cfg, greedy_gate, takeover, stop_check = gate_args
        return play_chunk(self.nav, self._slots, jobs, gate_state, gate_cfg, self.sim_cfg, self.num_envs, greedy_gate,
                          takeover, stop_check)

    def close(self) -> None:
        for env in self.envs:
            env.close()
        self.envs = []


class GateRolloutPool:
    """``workers`` persistent rollout workers (processes here, or actors on a Ray
    cluster), so each keeps its nav policy, environments and scene caches warm.

    Each iteration's episodes are cut into one chunk per worker, the same cut whatever
    runs them: a chunk's slots step in lock-step through one batched nav forward, so
    the cut shapes the numbers, and the same worker count gives the same training."""

    def __init__(self, workers: int, nav_path: str, sim_cfg: SimConfig, num_envs: int) -> None:
        self.workers = workers
        executor = executors.current(workers)
        sent = None
        if executor.remote:
            with recording() as sent:  # the nav checkpoint's bytes, for workers without this disk
                load_checkpoint(nav_path or None)
        self._group = executor.start_workers(GateRolloutWorker, workers, nav_path, sim_cfg, num_envs, files=sent)

    def play(self, episodes: Sequence[Episode], seeds: Sequence[int], gate: GatePolicy, greedy_gate: bool = False,
             takeover: TakeoverConfig | None = None, stop_check: bool = False) -> list[GateEpisode]:
        buf = io.BytesIO()
        torch.save(gate.state_dict(), buf)
        jobs = list(zip(episodes, seeds))
        per = max(1, -(-len(jobs) // max(1, self.workers)))
        chunks = [jobs[i:i + per] for i in range(0, len(jobs), per)]
        gate_args = (buf.getvalue(), gate.config_dict(), greedy_gate, takeover or TakeoverConfig(), stop_check)
        return [e for res in self._group.each("play", gate_args, chunks) for e in res]

    def close(self) -> None:
        self._group.close()
