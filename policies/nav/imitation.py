"""Imitation learning of the navigation policy, as PIRLNav does before any RL:
behaviour cloning on shortest-path expert episodes, then DAgger rounds in which the
learner drives and the expert labels the states it reaches.

Read top to bottom: data, loss, the training loop in running order (the config,
``ImitationConfig``, is in policies.nav.imitation_config).
Every stage writes a checkpoint into ``work_dir``; ``resume=True`` skips stages that
are already done, so an interrupted run continues where it stopped.
"""

from __future__ import annotations

import json
import pickle
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

from app.scenarios.bundled import split_episodes
from app.tools.atomic import save_atomic, write_text_atomic
from app.tools.progress import progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.checkpoint_io import jsonable
from policies.nav.checkpoint import save_checkpoint
from policies.nav.imitation_config import ImitationConfig
from policies.nav.network import NavPolicy
from policies.nav.rollouts import Trajectory, collect

# -- data -------------------------------------------------------------------------------

def _batches(trajs: list[Trajectory], frames_per_batch: int, rng: np.random.Generator) -> list[list[int]]:
    """Episodes of similar length grouped into batches (little padding), in random order."""
    order = np.argsort([len(t) for t in trajs])
    batches, cur = [], []
    for idx in order:
        T = len(trajs[idx])  # ascending, so T is the padded length if idx joins
        if cur and (len(cur) + 1) * T > frames_per_batch:
            batches.append(cur)
            cur = []
        cur.append(int(idx))
    if cur:
        batches.append(cur)
    rng.shuffle(batches)
    return batches


def _pad(trajs: list[Trajectory]):
    T = max(len(t) for t in trajs)
    B = len(trajs)
    h, w = trajs[0].rgb.shape[1:3]
    rgb = np.zeros((T, B, h, w, 3), np.uint8)
    pg = np.zeros((T, B, 2), np.float32)
    pa = np.zeros((T, B), np.int64)
    ea = np.zeros((T, B), np.int64)
    mask = np.zeros((T, B), np.float32)
    for b, t in enumerate(trajs):
        n = len(t)
        rgb[:n, b], pg[:n, b], pa[:n, b], ea[:n, b] = t.rgb, t.pointgoal, t.prev_action, t.expert_action
        mask[:n, b] = 1 if t.label_mask is None else t.label_mask
    lengths = torch.tensor([len(t) for t in trajs])
    return (torch.from_numpy(rgb), torch.from_numpy(pg), torch.from_numpy(pa), torch.from_numpy(ea),
            torch.from_numpy(mask), lengths)


# -- augmentation ------------------------------------------------------------------------

def photometric_augment(rgb: torch.Tensor, rng: np.random.Generator, strength: float) -> torch.Tensor:
    """Per-episode colour jitter of padded frames (T, B, H, W, 3) uint8: a random channel
    order, per-channel gains, brightness and contrast. Unseen buildings differ in paint
    and floors far more than in geometry; the jitter makes the encoder rely on the latter."""
    if strength <= 0:
        return rgb
    x = rgb.float()
    B = x.shape[1]
    for b in range(B):
        xb = x[:, b]
        if rng.random() < 0.5:
            xb = xb[..., torch.from_numpy(rng.permutation(3))]
        gain = torch.from_numpy(rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength, 3)).float()
        mean = xb.mean()
        contrast = float(rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength))
        bright = float(rng.uniform(-25, 25) * strength)
        x[:, b] = ((xb * gain - mean) * contrast + mean + bright)
    return x.clamp_(0, 255).to(torch.uint8)


# -- loss -------------------------------------------------------------------------------

def imitation_loss(policy: NavPolicy, batch, inflection_weight: float) -> tuple[torch.Tensor, float]:
    rgb, pg, pa, ea, mask, lengths = batch
    logits, _, _ = policy.sequence(rgb, pg, pa, lengths)
    ce = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), ea.reshape(-1), reduction="none").view_as(mask)
    changed = torch.ones_like(mask)
    changed[1:] = (ea[1:] != ea[:-1]).float()
    weight = mask * (1.0 + (inflection_weight - 1.0) * changed)
    loss = (ce * weight).sum() / weight.sum()
    acc = ((logits.argmax(-1) == ea).float() * mask).sum() / mask.sum().clamp(min=1.0)
    return loss, float(acc)


def train_epochs(policy: NavPolicy, opt: torch.optim.Optimizer, data: list[Trajectory], epochs: int,
                 cfg: ImitationConfig, rng: np.random.Generator, label: str) -> list[dict]:
    history = []
    policy.train()
    for epoch in range(epochs):
        batches = _batches(data, cfg.frames_per_batch, rng)
        losses, accs = [], []
        bar = progress_bar(batches, desc=f"{label} epoch {epoch + 1}/{epochs}", unit="batch", mininterval=2)
        for idx in bar:
            batch = _pad([data[i] for i in idx])
            batch = (photometric_augment(batch[0], rng, cfg.augment),) + batch[1:]
            loss, acc = imitation_loss(policy, batch, cfg.inflection_weight)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(policy.parameters(), 1.0)
            opt.step()
            losses.append(loss.item())
            accs.append(acc)
            bar.set_postfix(loss=f"{np.mean(losses[-20:]):.3f}", acc=f"{np.mean(accs[-20:]):.3f}", refresh=False)
        history.append({"stage": label, "epoch": epoch + 1, "loss": float(np.mean(losses)),
                        "accuracy": float(np.mean(accs)), "frames": int(sum(len(t) for t in data)),
                        "labelled": int(sum(len(t) if t.label_mask is None else t.label_mask.sum() for t in data))})
        print(json.dumps(history[-1]), flush=True)
    return history


# -- the run, in order ------------------------------------------------------------------------

def _rollouts(policy, episodes, beta, cfg: ImitationConfig, rng, label: str) -> list[Trajectory]:
    seeds = [int(s) for s in rng.integers(0, 2**31 - 1, len(episodes))]
    bar = progress_bar(total=len(episodes), desc=label, unit="ep", mininterval=2)
    trajs = collect(episodes, seeds, policy, beta, cfg.sim, cfg.max_rollout_steps, cfg.workers, cfg.num_envs,
                    progress=bar.update)
    bar.close()
    sr = float(np.mean([t.success for t in trajs]))
    print(json.dumps({"stage": label, "episodes": len(trajs), "frames": int(sum(len(t) for t in trajs)),
                      "rollout_success": sr}), flush=True)
    return trajs


def run_imitation(cfg: ImitationConfig, resume: bool = True, stage: str = "all", command: str | None = None) -> dict:
    """Behaviour cloning then DAgger; returns the training record written to the card."""
    refuse_sealed(cfg.split, "training (askhelp train nav)")
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    work = Path(cfg.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    state_path = work / "state.json"
    state = json.loads(state_path.read_text()) if (resume and state_path.exists()) else {"done": [], "history": []}
    policy = NavPolicy(cfg.net)
    opt = torch.optim.AdamW(policy.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    episodes = split_episodes(cfg.split)
    refuse_sealed_episodes(episodes, "training (askhelp train nav)")  # by label: a copy elsewhere too
    t_start = time.time()
    wall_before = state.get("wall_s", 0.0)

    def save_stage(name: str, data: list[Trajectory]) -> None:
        # Each file is replaced atomically and state.json last: a run killed while saving
        # resumes from the previous stage's complete files.
        stage_ck = {"policy": policy.state_dict(), "opt": opt.state_dict(), "rng": rng.bit_generator.state}
        save_atomic(work / f"{name}.pt", lambda f: torch.save(stage_ck, f))
        save_atomic(work / "dataset.pkl", lambda f: pickle.dump(data, f, protocol=pickle.HIGHEST_PROTOCOL))
        state["done"].append(name)
        state["wall_s"] = wall_before + time.time() - t_start
        write_text_atomic(state_path, json.dumps(state, indent=2))

    def load_stage(name: str) -> list[Trajectory]:
        ck = torch.load(work / f"{name}.pt", weights_only=False)
        policy.load_state_dict(ck["policy"])
        opt.load_state_dict(ck["opt"])
        rng.bit_generator.state = ck["rng"]
        with (work / "dataset.pkl").open("rb") as f:
            return pickle.load(f)

    stages = ["bc_data", "bc"] + [f"dagger{k + 1}" for k in range(cfg.dagger_rounds)]
    if stage == "bc":
        stages = stages[:2]
    data: list[Trajectory] = []
    for name in stages:
        if name in state["done"]:
            continue
        previous = stages[stages.index(name) - 1] if name != "bc_data" else None
        if previous and not data:
            data = load_stage(previous)
        if name == "bc_data":
            pool = [episodes[i] for i in rng.permutation(len(episodes))[: cfg.bc_episodes]]
            data = _rollouts(None, pool, 1.0, cfg, rng, "bc rollouts (expert drives)")
        elif name == "bc":
            state["history"] += train_epochs(policy, opt, data, cfg.bc_epochs, cfg, rng, "bc")
        else:
            k = int(name.removeprefix("dagger")) - 1
            beta = cfg.dagger_betas[min(k, len(cfg.dagger_betas) - 1)]
            pool = [episodes[i] for i in rng.choice(len(episodes), cfg.dagger_episodes, replace=False)] \
                if cfg.dagger_episodes <= len(episodes) else list(rng.choice(episodes, cfg.dagger_episodes))
            new = _rollouts(policy, pool, beta, cfg, rng, f"{name} rollouts (learner drives, beta={beta})")
            state["history"].append({"stage": name, "rollout_success": float(np.mean([t.success for t in new])),
                                     "beta": beta, "new_frames": int(sum(len(t) for t in new))})
            data = data + new
            state["history"] += train_epochs(policy, opt, data, cfg.dagger_epochs, cfg, rng, name)
        save_stage(name, data)
    if not data and state["done"]:
        load_stage(state["done"][-1])
    record = {
        "command": command,
        "config": jsonable(asdict(cfg)),
        "stages": state["done"],
        "history": state["history"],
        "dataset_frames": int(sum(len(t) for t in data)) if data else None,
        "dataset_episodes": len(data) if data else None,
        "wall_time_s": round(state.get("wall_s", time.time() - t_start), 1),
    }
    save_checkpoint(policy, cfg.out, record)
    return record



def tiny_config(work_dir: str, out: str) -> ImitationConfig:
    """A budget small enough for a test: a few episodes, one short DAgger round."""
    return replace(ImitationConfig(), work_dir=work_dir, out=out, workers=1, num_envs=4, bc_episodes=6, bc_epochs=3,
                   dagger_rounds=1, dagger_episodes=4, dagger_epochs=1, max_rollout_steps=60, frames_per_batch=256,
                   lr=1e-3)
