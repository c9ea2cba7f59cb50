"""PPO for the interaction policy (CleanRL-style, one file, in running order).

Each iteration plays whole episodes on the train split with the current gate
(sampling its decisions), turns them into the paper's rewards (policies.gate.reward),
computes GAE advantages per episode, and takes a few epochs of clipped-objective
minibatch updates. A checkpoint is written every iteration; ``resume`` continues from
the last one. The settings, ``GatePPOConfig``, are in policies.gate.ppo_config.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch
from torch.distributions import Categorical

from app.roles.takeover import TakeoverConfig
from app.scenarios.bundled import split_episodes
from app.sim.config import SimConfig
from app.tools.atomic import save_atomic
from app.tools.progress import progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.checkpoint_io import jsonable
from policies.gate.checkpoint import load_gate, save_gate
from policies.gate.network import GatePolicy
from policies.gate.ppo_config import GatePPOConfig
from policies.gate.reward import interaction_rewards
from policies.gate.rollouts import GateEpisode, GateRolloutPool
from policies.nav.checkpoint import load_checkpoint

# -- advantages ----------------------------------------------------------------------------

def episode_returns(ep: GateEpisode, values: np.ndarray, cfg: GatePPOConfig) -> tuple[np.ndarray, np.ndarray]:
    """GAE(gamma, lambda) advantages and returns of one finished episode (terminal at its end)."""
    certainty = np.abs(ep.probs[:, 1] - ep.probs[:, 0])
    rewards = interaction_rewards(ep.progress, ep.action.astype(bool), certainty, ep.success, cfg.reward())
    T = len(rewards)
    adv = np.zeros(T, dtype=np.float64)
    last = 0.0
    for t in reversed(range(T)):
        next_v = values[t + 1] if t + 1 < T else 0.0
        delta = rewards[t] + cfg.gamma * next_v - values[t]
        last = delta + cfg.gamma * cfg.gae_lambda * last
        adv[t] = last
    return adv, adv + values


# -- the run, in order -------------------------------------------------------------------------

class Batch(NamedTuple):
    """One iteration's steps, flattened over its episodes, as the PPO update reads them."""

    theta: torch.Tensor
    advantages: torch.Tensor
    returns: torch.Tensor
    actions: torch.Tensor
    logprobs: torch.Tensor
    mask: torch.Tensor | None
    """1 where the gate chose the step (None: it chose them all)."""
    first_returns: list[float]
    """Each episode's return from its first step, the figure the log reports."""


def train_gate(cfg: GatePPOConfig, resume: bool = True, command: str | None = None) -> dict:
    """Train (or, with ``cfg.init_from``, re-fit) the gate by PPO for ``cfg.total_steps``;
    ``resume`` continues from the work folder's last iteration. Returns the training record
    written on the gate's card. The seeds are set before the network is built, and every
    draw comes from one generator in a fixed order (episodes, their seeds, the minibatch
    permutations), so a seed gives the same run, resumed or not."""
    refuse_sealed(cfg.split, "training (askhelp train gate)")
    torch.set_num_threads(1)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    work = Path(cfg.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    takeover = TakeoverConfig.parse(cfg.takeover)
    gate = build_start_gate(cfg)
    opt = torch.optim.Adam(gate.parameters(), lr=cfg.lr, eps=1e-5)
    ckpt = work / "last.pt"
    state = load_resume_point(ckpt, gate, opt, rng) if resume and ckpt.exists() else \
        {"steps": 0, "episodes": 0, "iteration": 0, "history": [], "wall_s": 0.0}
    episodes = split_episodes(cfg.split)
    refuse_sealed_episodes(episodes, "training (askhelp train gate)")  # by label: a copy elsewhere too
    pool = GateRolloutPool(cfg.workers, cfg.nav_checkpoint, cfg.sim, cfg.num_envs)
    t0 = time.time() - state["wall_s"]
    bar = progress_bar(total=cfg.total_steps, initial=state["steps"], unit="step", desc=f"gate lambda_h={cfg.lambda_h}",
                       mininterval=5)
    try:
        while state["steps"] < cfg.total_steps:
            if cfg.anneal_lr:  # from the steps done, so a resumed run continues the same schedule
                opt.param_groups[0]["lr"] = cfg.lr * (1.0 - state["steps"] / cfg.total_steps)
            # -- rollouts
            idx = rng.integers(len(episodes), size=cfg.episodes_per_iteration)
            seeds = rng.integers(0, 2**31 - 1, size=cfg.episodes_per_iteration)
            eps = pool.play([episodes[i] for i in idx], [int(s) for s in seeds], gate, takeover=takeover,
                            stop_check=cfg.stop_check)
            batch = rollout_batch(eps, gate, cfg, masked=takeover.sustained or cfg.stop_check)
            losses = ppo_update(gate, opt, batch, rng, cfg)
            # -- bookkeeping
            state["steps"] += len(batch.actions)
            state["episodes"] += len(eps)
            state["iteration"] += 1
            state["wall_s"] = time.time() - t0
            log = iteration_log(state, eps, batch, losses, opt.param_groups[0]["lr"],
                                handovers=takeover.sustained or bool(cfg.lambda_s))
            state["history"].append(log)
            print(json.dumps(log), flush=True)
            bar.update(len(batch.actions))
            resume_ck = {"gate": gate.state_dict(), "opt": opt.state_dict(), "rng": rng.bit_generator.state,
                         "state": state}
            save_atomic(ckpt, lambda f, ck=resume_ck: torch.save(ck, f))
    finally:
        bar.close()
        pool.close()
    record = {"command": command, "config": jsonable(asdict(cfg)), "steps": state["steps"],
              "episodes": state["episodes"], "iterations": state["iteration"],
              "wall_time_s": round(state["wall_s"], 1), "history": state["history"]}
    save_gate(gate, cfg.out, record)
    return record


def build_start_gate(cfg: GatePPOConfig) -> GatePolicy:
    """The network the run starts from: fresh (drawn from torch's seed), or the weights of
    ``cfg.init_from``, which must be the same network, since a re-fit continues its training."""
    nav_hidden = load_checkpoint(cfg.nav_checkpoint).cfg.hidden_dim if cfg.read_nav_hidden else 0
    gate = GatePolicy(cfg.net_config(nav_hidden))
    if cfg.init_from:
        start = load_gate(cfg.init_from)
        if start.config_dict() != gate.config_dict():
            raise ValueError(f"{cfg.init_from}: its network {start.config_dict()} is not this run's "
                             f"{gate.config_dict()}")
        gate.load_state_dict(start.state_dict())
    return gate


def load_resume_point(ckpt: Path, gate: GatePolicy, opt: torch.optim.Optimizer, rng: np.random.Generator) -> dict:
    """Put the last iteration's weights, optimiser and generator back in place, and return
    its progress, so that the resumed run draws what the unbroken one would have."""
    saved = torch.load(ckpt, weights_only=False)
    gate.load_state_dict(saved["gate"])
    opt.load_state_dict(saved["opt"])
    rng.bit_generator.state = saved["rng"]
    return saved["state"]


def rollout_batch(eps: list[GateEpisode], gate: GatePolicy, cfg: GatePPOConfig, masked: bool) -> Batch:
    """The iteration's episodes as one batch, with their advantages and returns under the
    current value head; ``masked``: steps forced on the helper (a takeover's minimum, the
    stop check) are no decision of the gate's, so they shape the values and advantages but
    not the policy."""
    theta = torch.from_numpy(np.concatenate([e.theta for e in eps]))
    with torch.no_grad():
        values = gate(theta)[1].numpy().astype(np.float64)
    advs, rets, k = [], [], 0
    for e in eps:
        a, r = episode_returns(e, values[k:k + len(e)], cfg)
        advs.append(a)
        rets.append(r)
        k += len(e)
    mask = torch.from_numpy(np.concatenate([e.decision_mask() for e in eps])).float() if masked else None
    return Batch(theta=theta, advantages=torch.from_numpy(np.concatenate(advs)).float(),
                 returns=torch.from_numpy(np.concatenate(rets)).float(),
                 actions=torch.from_numpy(np.concatenate([e.action for e in eps])),
                 logprobs=torch.from_numpy(np.concatenate([e.logprob for e in eps])), mask=mask,
                 first_returns=[r[0] for r in rets])


def ppo_update(gate: GatePolicy, opt: torch.optim.Optimizer, batch: Batch, rng: np.random.Generator,
               cfg: GatePPOConfig) -> dict[str, list[float]]:
    """``cfg.update_epochs`` epochs of clipped-objective minibatch steps on ``batch``, each
    epoch's minibatches drawn by one permutation from ``rng``. Returns each minibatch's
    losses, entropy and clipped fraction."""
    n = len(batch.actions)
    out: dict[str, list[float]] = {"clipfrac": [], "pg_loss": [], "v_loss": [], "entropy": []}
    for _ in range(cfg.update_epochs):
        # Nearly equal chunks rather than fixed slices: a remainder of one sample would
        # make the per-minibatch advantage std NaN and poison the weights.
        perm = torch.from_numpy(rng.permutation(n))
        for mb in torch.tensor_split(perm, max(1, round(n / cfg.minibatch_size))):
            logits, v = gate(batch.theta[mb])
            dist = Categorical(logits=logits)
            logp = dist.log_prob(batch.actions[mb])
            ratio = torch.exp(logp - batch.logprobs[mb])
            adv = batch.advantages[mb]
            adv = (adv - adv.mean()) / (adv.std() + 1e-8)
            pg_terms = torch.max(-adv * ratio, -adv * ratio.clamp(1 - cfg.clip_coef, 1 + cfg.clip_coef))
            if batch.mask is None:
                pg_loss, ent = pg_terms.mean(), dist.entropy().mean()
            else:
                m = batch.mask[mb]
                denom = m.sum().clamp(min=1.0)
                pg_loss, ent = (pg_terms * m).sum() / denom, (dist.entropy() * m).sum() / denom
            v_loss = 0.5 * ((v - batch.returns[mb]) ** 2).mean()
            loss = pg_loss - cfg.ent_coef * ent + cfg.vf_coef * v_loss
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(gate.parameters(), cfg.max_grad_norm)
            opt.step()
            out["clipfrac"].append(float(((ratio - 1).abs() > cfg.clip_coef).float().mean()))
            out["pg_loss"].append(pg_loss.item())
            out["v_loss"].append(v_loss.item())
            out["entropy"].append(ent.item())
    return out


def iteration_log(state: dict, eps: list[GateEpisode], batch: Batch, losses: dict[str, list[float]], lr: float,
                  handovers: bool) -> dict:
    """One iteration's line of the history (printed, and kept on the gate's card);
    ``handovers``: with the takeover's figures, when the run prices or sustains them."""
    log = {"iteration": state["iteration"], "steps": state["steps"], "episodes": state["episodes"],
           "success": float(np.mean([e.success for e in eps])),
           "interaction_rate": float(np.mean([e.interaction_rate for e in eps])),
           "mean_return": float(np.mean(batch.first_returns)), "pg_loss": float(np.mean(losses["pg_loss"])),
           "v_loss": float(np.mean(losses["v_loss"])), "entropy": float(np.mean(losses["entropy"])),
           "clipfrac": float(np.mean(losses["clipfrac"])), "lr": lr,
           "wall_s": round(state["wall_s"], 1)}
    if handovers:
        log["handovers_per_episode"] = float(np.mean([e.handovers for e in eps]))
        # How readily it opens a takeover: handovers per step the robot drove.
        robot_steps = sum(int((e.action != 1).sum()) for e in eps)
        log["open_rate"] = sum(e.handovers for e in eps) / max(1, robot_steps)
    return log


def tiny_gate_config(lambda_h: float, work_dir: str, out: str, nav_checkpoint: str) -> GatePPOConfig:
    """Budgets for a smoke run and the tests: a few thousand steps of short episodes."""
    return replace(GatePPOConfig(), lambda_h=lambda_h, work_dir=work_dir, out=out, nav_checkpoint=nav_checkpoint,
                   total_steps=3000, workers=1, num_envs=8, episodes_per_iteration=8, minibatch_size=256,
                   update_epochs=4, lr=1e-3, sim=replace(SimConfig(), max_episode_steps=120))
