"""Gates that read the navigation policy: the learned interaction policy and two
uncertainty baselines from the paper's related work: the ``askhelp.gates`` entry points
this package declares (pyproject.toml), which :mod:`app.roles.gates` builds by name.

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

import io
import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from app.executors import files
from app.measures import metrics
from app.roles.gates import split_draw
from app.roles.protocols import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from app.tools.atomic import save_atomic, write_text_atomic
from app.tools.seeds import LEARNED_GATE_SALT, draw_seed
from policies.gate.checkpoint import default_gate_path, load_gate
from policies.gate.network import ASK, certainty, theta_for
from policies.inference import by_network
from policies.resources import CHECKPOINTS, shipped_or_given

NOVELTY_STATS = CHECKPOINTS / "novelty-stats.npz"


def _need_features(proposal: Proposal, gate: str) -> np.ndarray:
    if proposal.features is None:
        raise ValueError(f"the {gate} gate reads the nav policy's features: use it with --agent nav")
    return proposal.features


class LearnedGate:
    """Draws each decision from the policy's distribution, seeded by the episode seed:
    PPO trains a stochastic policy and this is the policy it trained. ``greedy`` asks
    when P(ask) > ``ask_above`` (0.5: P(ask) > P(proceed)) instead; measured on val the
    paper's gate then asks a little less and succeeds far less (README, "The
    interaction policy").

    Under sustained takeovers a gate trained for them (its net reads the takeover state)
    decides the release as it was trained to: each step of a takeover it draws whether
    the helper keeps driving. Greedy, ``release_below`` adds hysteresis: a takeover
    opened above ``ask_above`` ends once P(ask) falls below it, for a gate trained under
    takeovers too (its greedy release is otherwise P(ask) <= ``ask_above``: at a high ask
    threshold it hands back at the first step it is less than that sure). A gate with
    neither leaves the release to the helper."""

    def __init__(self, path: Path, sample: bool = True, draw: int = 0, ask_above: float = 0.5,
                 release_below: float | None = None) -> None:
        self.policy = _shared_gate(path)
        self.path = path
        self.sample = sample
        self.draw = draw
        self.ask_above, self.release_below = ask_above, release_below
        if release_below is not None and (sample or release_below > ask_above):
            raise ValueError("release=P needs greedy decisions and P at most the ask threshold")
        knobs = ("" if ask_above == 0.5 else f":ask={ask_above:g}") + \
            ("" if release_below is None else f":release={release_below:g}")
        self.name = f"learned:{path.name}" + ("" if sample else ":greedy") + knobs + (f":draw={draw}" if draw else "")
        self.last_certainty = float("nan")
        self.last_p_ask = float("nan")
        self._rng = np.random.default_rng(0)
        self._ready: tuple[Proposal, int, torch.Tensor] | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        self._rng = np.random.default_rng(draw_seed(seed, LEARNED_GATE_SALT, self.draw))
        self._ready = None

    def _theta(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> torch.Tensor:
        cfg = self.policy.cfg
        feats = torch.from_numpy(np.asarray(_need_features(proposal, "learned"), dtype=np.float32))[None]
        pg = torch.from_numpy(np.asarray(observation["pointgoal_with_gps_compass"], dtype=np.float32))[None]
        recent = torch.from_numpy(ctx.recent.features())[None] if cfg.recent and ctx.recent else None
        hidden = proposal.extras.get("hidden")
        hidden = torch.from_numpy(np.asarray(hidden, dtype=np.float32))[None] if hidden is not None else None
        steps = torch.tensor([ctx.takeover_steps])
        return theta_for(cfg, feats, pg, recent, hidden, steps)

    @staticmethod
    def prepare_many(gates: Sequence[LearnedGate], observations: Sequence[Observation],
                     proposals: Sequence[Proposal], contexts: Sequence[StepContext]) -> None:
        """One forward pass for every gate's current step; each gate's next :meth:`p_help`
        of that proposal reads its row. The pass is batch-invariant
        (:mod:`policies.inference`), so a gate decides as it would alone."""
        for members in by_network(gates, "policy"):
            theta = torch.cat([gates[k]._theta(observations[k], proposals[k], contexts[k]) for k in members])
            with torch.inference_mode():
                probs = gates[members[0]].policy.probs(theta)
            for row, k in enumerate(members):
                gates[k]._ready = (proposals[k], contexts[k].takeover_steps, probs[row])

    def p_help(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> float:
        """P(the helper drives this step | theta_t), with the memory inputs the net reads."""
        ready, self._ready = self._ready, None
        if ready is not None and ready[0] is proposal and ready[1] == ctx.takeover_steps:
            probs = ready[2]
        else:
            with torch.inference_mode():
                probs = self.policy.probs(self._theta(observation, proposal, ctx))[0]
        self.last_certainty = float(certainty(probs))
        self.last_p_ask = float(probs[ASK])
        return self.last_p_ask

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        p = self.p_help(observation, proposal, ctx)
        if self.sample:
            return bool(self._rng.random() < p)
        return bool(p > self.ask_above)

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        if self.release_below is not None:
            return self.p_help(observation, proposal, ctx) < self.release_below
        if self.policy.cfg.takeover:
            return not self.ask(observation, proposal, ctx)
        return False


class EntropyGate:
    """Asks when the nav policy's action entropy exceeds ``threshold`` nats. With
    ``release`` (hysteresis, for sustained takeovers) a takeover ends once the entropy
    falls below that lower threshold; without it the helper decides when to hand back."""

    def __init__(self, threshold: float, release: float | None = None) -> None:
        if release is not None and release > threshold:
            raise ValueError(f"entropy release threshold {release:g} must not exceed the ask threshold {threshold:g}")
        self.threshold, self.release_threshold = threshold, release
        self.name = f"entropy:{threshold:g}" + ("" if release is None else f":{release:g}")

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def _entropy(self, proposal: Proposal) -> float:
        if proposal.action_probs is None:
            raise ValueError("the entropy gate reads the agent's action distribution: use it with --agent nav")
        return metrics.action_entropy(proposal.action_probs)

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return bool(self._entropy(proposal) > self.threshold)

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return self.release_threshold is not None and self._entropy(proposal) < self.release_threshold


class NoveltyGate:
    def __init__(self, threshold: float, stats_path: Path = NOVELTY_STATS) -> None:
        if not files.exists(stats_path):
            raise ValueError(f"{stats_path}: no novelty statistics; make them with 'askhelp train novelty'")
        stats = np.load(io.BytesIO(files.read_bytes(stats_path)))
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


_GATES: dict[str, object] = {}


def _shared_gate(path: Path):
    """The gate network in ``path``, loaded once per content: the gates of many slots
    share it (and so forward as one batch); a file rewritten in place is loaded anew."""
    key = files.fingerprint(path) or str(path)
    if key not in _GATES:
        _GATES[key] = load_gate(path)
    return _GATES[key]


def _number(arg: str | None, gate: str) -> float:
    if arg is None:
        raise ValueError(f"the {gate} gate needs a threshold, e.g. {gate}:0.8")
    try:
        return float(arg)
    except ValueError:
        raise ValueError(f"{gate} gate threshold must be a number, got {arg!r}") from None


def build_learned_gate(arg: str | None, config: SimConfig) -> LearnedGate:
    """``learned``, ``learned:CKPT``, ``learned:greedy`` or ``learned:CKPT:greedy``, greedy
    optionally with ``:ask=P`` (ask above P) and ``:release=Q`` (hand back below Q); a
    trailing ``:draw=K`` picks an independent stream of the sampled decisions."""
    arg, draw = split_draw(arg)
    parts = [p for p in (arg or "").split(":") if p]
    knobs = {k: float(v) for k, _, v in (p.partition("=") for p in parts if p.startswith(("ask=", "release=")))}
    parts = [p for p in parts if not p.startswith(("ask=", "release="))]
    greedy = "greedy" in parts
    paths = [p for p in parts if p != "greedy"]
    if len(paths) > 1:
        raise ValueError(f"learned gate: expected learned[:CKPT][:greedy[:ask=P][:release=Q]], got learned:{arg}")
    if knobs and not greedy:
        raise ValueError("learned gate: ask= and release= thresholds need :greedy")
    path = shipped_or_given(paths[0]) if paths else default_gate_path(0.5)
    return LearnedGate(path, sample=not greedy, draw=draw, ask_above=knobs.get("ask", 0.5),
                       release_below=knobs.get("release"))


def build_entropy_gate(arg: str | None, config: SimConfig) -> EntropyGate:
    """``entropy:T`` or ``entropy:T:R`` (ask above T nats, hand back below R)."""
    head, _, release = (arg or "").partition(":")
    return EntropyGate(_number(head or None, "entropy"), _number(release, "entropy") if release else None)


def build_novelty_gate(arg: str | None, config: SimConfig) -> NoveltyGate:
    """``novelty:T``."""
    return NoveltyGate(_number(arg, "novelty"))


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
