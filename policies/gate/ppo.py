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

def train_gate(cfg: GatePPOConfig, resume: bool = True, command: str | None = None) -> dict:
    refuse_sealed(cfg.split, "training (askhelp train gate)")
    torch.set_num_threads(1)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    work = Path(cfg.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    takeover = TakeoverConfig.parse(cfg.takeover)
    nav_hidden = load_checkpoint(cfg.nav_checkpoint).cfg.hidden_dim if cfg.read_nav_hidden else 0
    gate = GatePolicy(cfg.net_config(nav_hidden))
    if cfg.init_from:
        start = load_gate(cfg.init_from)
        if start.config_dict() != gate.config_dict():
            raise ValueError(f"{cfg.init_from}: its network {start.config_dict()} is not this run's "
                             f"{gate.config_dict()}")
        gate.load_state_dict(start.state_dict())
    opt = torch.optim.Adam(gate.parameters(), lr=cfg.lr, eps=1e-5)
    state = {"steps": 0, "episodes": 0, "iteration": 0, "history": [], "wall_s": 0.0}
    ckpt = work / "last.pt"
    if resume and ckpt.exists():
        saved = torch.load(ckpt, weights_only=False)
        gate.load_state_dict(saved["gate"])
        opt.load_state_dict(saved["opt"])
        rng.bit_generator.state = saved["rng"]
        state = saved["state"]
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
            # -- advantages
            theta = torch.from_numpy(np.concatenate([e.theta for e in eps]))
            with torch.no_grad():
                values = gate(theta)[1].numpy().astype(np.float64)
            advs, rets, k = [], [], 0
            for e in eps:
                a, r = episode_returns(e, values[k:k + len(e)], cfg)
                advs.append(a)
                rets.append(r)
                k += len(e)
            b_adv = torch.from_numpy(np.concatenate(advs)).float()
            b_ret = torch.from_numpy(np.concatenate(rets)).float()
            b_act = torch.from_numpy(np.concatenate([e.action for e in eps]))
            b_logp = torch.from_numpy(np.concatenate([e.logprob for e in eps]))
            # Steps forced on the helper (a takeover's minimum, the stop check) are no decision of the gate's:
            # they shape the values and advantages but not the policy.
            b_mask = torch.from_numpy(np.concatenate([e.decision_mask() for e in eps])).float() \
                if takeover.sustained or cfg.stop_check else None
            # -- PPO update
            n = len(b_act)
            clipfracs, pg_losses, v_losses, entropies = [], [], [], []
            for _ in range(cfg.update_epochs):
                # Nearly equal chunks rather than fixed slices: a remainder of one sample would
                # make the per-minibatch advantage std NaN and poison the weights.
                perm = torch.from_numpy(rng.permutation(n))
                for mb in torch.tensor_split(perm, max(1, round(n / cfg.minibatch_size))):
                    logits, v = gate(theta[mb])
                    dist = Categorical(logits=logits)
                    logp = dist.log_prob(b_act[mb])
                    ratio = torch.exp(logp - b_logp[mb])
                    adv = b_adv[mb]
                    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                    pg_terms = torch.max(-adv * ratio, -adv * ratio.clamp(1 - cfg.clip_coef, 1 + cfg.clip_coef))
                    if b_mask is None:
                        pg_loss, ent = pg_terms.mean(), dist.entropy().mean()
                    else:
                        m = b_mask[mb]
                        denom = m.sum().clamp(min=1.0)
                        pg_loss, ent = (pg_terms * m).sum() / denom, (dist.entropy() * m).sum() / denom
                    v_loss = 0.5 * ((v - b_ret[mb]) ** 2).mean()
                    loss = pg_loss - cfg.ent_coef * ent + cfg.vf_coef * v_loss
                    opt.zero_grad()
                    loss.backward()
                    torch.nn.utils.clip_grad_norm_(gate.parameters(), cfg.max_grad_norm)
                    opt.step()
                    clipfracs.append(float(((ratio - 1).abs() > cfg.clip_coef).float().mean()))
                    pg_losses.append(pg_loss.item())
                    v_losses.append(v_loss.item())
                    entropies.append(ent.item())
            # -- bookkeeping
            state["steps"] += n
            state["episodes"] += len(eps)
            state["iteration"] += 1
            state["wall_s"] = time.time() - t0
            log = {"iteration": state["iteration"], "steps": state["steps"], "episodes": state["episodes"],
                   "success": float(np.mean([e.success for e in eps])),
                   "interaction_rate": float(np.mean([e.interaction_rate for e in eps])),
                   "mean_return": float(np.mean([r[0] for r in rets])), "pg_loss": float(np.mean(pg_losses)),
                   "v_loss": float(np.mean(v_losses)), "entropy": float(np.mean(entropies)),
                   "clipfrac": float(np.mean(clipfracs)), "lr": opt.param_groups[0]["lr"],
                   "wall_s": round(state["wall_s"], 1)}
            if takeover.sustained or cfg.lambda_s:
                log["handovers_per_episode"] = float(np.mean([e.handovers for e in eps]))
                # How readily it opens a takeover: handovers per step the robot drove.
                robot_steps = sum(int((e.action != 1).sum()) for e in eps)
                log["open_rate"] = sum(e.handovers for e in eps) / max(1, robot_steps)
            state["history"].append(log)
            print(json.dumps(log), flush=True)
            bar.update(n)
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



def tiny_gate_config(lambda_h: float, work_dir: str, out: str, nav_checkpoint: str) -> GatePPOConfig:
    return replace(GatePPOConfig(), lambda_h=lambda_h, work_dir=work_dir, out=out, nav_checkpoint=nav_checkpoint,
                   total_steps=3000, workers=1, num_envs=8, episodes_per_iteration=8, minibatch_size=256,
                   update_epochs=4, lr=1e-3, sim=replace(SimConfig(), max_episode_steps=120))
