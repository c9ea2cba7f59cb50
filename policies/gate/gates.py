"""Gates that read the navigation policy: the learned interaction policy and two
uncertainty baselines from the paper's related work. Registered into app.gates.

- ``learned[:CKPT][:greedy]``: the PPO-trained MLP; asks with probability P(a_h | theta_t),
  drawn per step as in training (``greedy``: asks when P(a_h) > P(a_r)).
- ``entropy:T``: explicit uncertainty; asks when the nav policy's action distribution
  has entropy above T nats (max ln 4 = 1.386).
- ``novelty:T``: a novelty criterion in the manner of robot-gated interactive imitation
  (SafeDAgger/ThriftyDAgger's "is this state unlike the training data"): asks when the
  visual embedding's Mahalanobis distance to the train split's embeddings, divided by
  sqrt(dim), exceeds T. The statistics come from ``askhelp train novelty``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch

from app.atomic import save_atomic, write_text_atomic
from app.gates import draw_seed, register_gate, split_draw
from app.policy_api import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from policies.gate.checkpoint import default_gate_path, load_gate
from policies.gate.network import ASK, certainty, gate_inputs
from policies.resources import CHECKPOINTS

NOVELTY_STATS = CHECKPOINTS / "novelty-stats.npz"


def _need_features(proposal: Proposal, gate: str) -> np.ndarray:
    if proposal.features is None:
        raise ValueError(f"the {gate} gate reads the nav policy's features: use it with --agent nav")
    return proposal.features


class LearnedGate:
    """Draws each decision from the policy's distribution, seeded by the episode seed:
    PPO trains a stochastic policy and this is the policy it trained. ``greedy`` asks
    when P(ask) > P(proceed) instead; measured on val it asks a little less and succeeds
    far less (README, "The interaction policy")."""

    def __init__(self, path: Path, sample: bool = True, draw: int = 0) -> None:
        self.policy = load_gate(path)
        self.sample = sample
        self.draw = draw
        self.name = f"learned:{path.name}" + ("" if sample else ":greedy") + (f":draw={draw}" if draw else "")
        self.last_certainty = float("nan")
        self._rng = np.random.default_rng(0)

    def reset(self, episode: Episode, seed: int) -> None:
        self._rng = np.random.default_rng(draw_seed(seed, 0x6A7E, self.draw))

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        feats = torch.from_numpy(np.asarray(_need_features(proposal, "learned"), dtype=np.float32))[None]
        pg = torch.from_numpy(np.asarray(observation["pointgoal_with_gps_compass"], dtype=np.float32))[None]
        with torch.inference_mode():
            probs = self.policy.probs(gate_inputs(feats, pg))[0]
        self.last_certainty = float(certainty(probs))
        if self.sample:
            return bool(self._rng.random() < float(probs[ASK]))
        return bool(probs[ASK] > 0.5)


class EntropyGate:
    def __init__(self, threshold: float) -> None:
        self.threshold = threshold
        self.name = f"entropy:{threshold:g}"

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        if proposal.action_probs is None:
            raise ValueError("the entropy gate reads the agent's action distribution: use it with --agent nav")
        p = np.clip(np.asarray(proposal.action_probs, dtype=np.float64), 1e-12, 1.0)
        return bool(-(p * np.log(p)).sum() > self.threshold)


class NoveltyGate:
    def __init__(self, threshold: float, stats_path: Path = NOVELTY_STATS) -> None:
        if not stats_path.exists():
            raise ValueError(f"{stats_path}: no novelty statistics; make them with 'askhelp train novelty'")
        stats = np.load(stats_path)
        self.mean = stats["mean"]
        self.precision = stats["precision"]
        self.threshold = threshold
        self.name = f"novelty:{threshold:g}"

    def score(self, features: np.ndarray) -> float:
        d = np.asarray(features, dtype=np.float64) - self.mean
        return float(np.sqrt(max(d @ self.precision @ d, 0.0) / len(d)))

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return self.score(_need_features(proposal, "novelty")) > self.threshold


def _number(arg: str | None, gate: str) -> float:
    if arg is None:
        raise ValueError(f"the {gate} gate needs a threshold, e.g. {gate}:0.8")
    try:
        return float(arg)
    except ValueError:
        raise ValueError(f"{gate} gate threshold must be a number, got {arg!r}") from None


def _learned(arg: str | None, config: SimConfig) -> LearnedGate:
    """``learned``, ``learned:CKPT``, ``learned:greedy`` or ``learned:CKPT:greedy``; a
    trailing ``:draw=K`` picks an independent stream of the sampled decisions."""
    arg, draw = split_draw(arg)
    greedy = False
    if arg and (arg == "greedy" or arg.endswith(":greedy")):
        greedy, arg = True, arg[: -len("greedy")].rstrip(":")
    return LearnedGate(Path(arg) if arg else default_gate_path(0.5), sample=not greedy, draw=draw)


register_gate("learned", _learned)
register_gate("entropy", lambda arg, cfg: EntropyGate(_number(arg, "entropy")))
register_gate("novelty", lambda arg, cfg: NoveltyGate(_number(arg, "novelty")))


def fit_novelty_stats(features: np.ndarray, out: Path = NOVELTY_STATS, shrinkage: float = 0.1) -> dict:
    """Gaussian statistics of train-split embeddings; the covariance is shrunk toward its
    diagonal so the precision matrix stays well conditioned with a few thousand samples."""
    mean = features.mean(0)
    cov = np.cov(features, rowvar=False)
    cov = (1 - shrinkage) * cov + shrinkage * np.diag(np.diag(cov)) + 1e-6 * np.eye(cov.shape[0])
    precision = np.linalg.inv(cov)
    save_atomic(out, lambda f: np.savez_compressed(f, mean=mean.astype(np.float64),
                                                   precision=precision.astype(np.float64)))
    meta = {"samples": int(len(features)), "dim": int(features.shape[1]), "shrinkage": shrinkage}
    write_text_atomic(out.with_suffix(".json"), json.dumps(meta, indent=2) + "\n")
    return meta
