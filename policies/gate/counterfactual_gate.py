"""The counterfactual gate, and its threshold set by a success target or a help budget.

- ``counterfactual[:CKPT][:ask=T][:release=R]``: asks when the predicted value of help now
  (P(success helped) - P(success alone), :mod:`policies.gate.risk_model`) per
  operator-second of that help is above ``T``; during a takeover it hands back once the
  predicted risk of failing alone is below ``R`` (the takeover rules hold too).
- ``calibrated:TARGET[:CKPT]``: ``T`` chosen on deploy by conformal risk control so that
  success on exchangeable episodes is at least TARGET (:mod:`policies.gate.conformal`).
- ``budget:MIN_PER_100[:CKPT]``: ``T`` the most help within that many operator-minutes per
  100 episodes on the same deploy calibration.

The thresholds come from the checkpoint's calibration file (``<ckpt>-calibration.json``,
made by ``askhelp calibrate``), which names the checkpoint it was run with by its SHA-1:
a retrained model is never thresholded by another model's calibration.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from app.executors import files
from app.measures import metrics
from app.roles.protocols import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from policies.gate.conformal import budget_threshold, crc_threshold
from policies.gate.network import theta_for
from policies.gate.risk_model import ALONE, HELPED, RiskNet, load_risk
from policies.inference import by_network
from policies.resources import CHECKPOINTS, shipped_or_given

COUNTERFACTUAL_GATE = "gate-cf.pt"
"""The shipped counterfactual model (``askhelp train counterfactual``)."""
RELEASE_RISK = 0.25
"""Hand back once the predicted risk of failing alone is below this: fixed before any
run (a robot three times likelier to make it than not drives on), not tuned."""


_NETS: dict[str, RiskNet] = {}


def _shared_risk(path: Path) -> RiskNet:
    """The model in ``path``, loaded once per content, so the gates of many slots share
    it and forward as one batch."""
    key = files.fingerprint(path) or str(path)
    if key not in _NETS:
        _NETS[key] = load_risk(path)
    return _NETS[key]


def calibration_path(checkpoint: Path) -> Path:
    return checkpoint.with_name(checkpoint.stem + "-calibration.json")


def help_cost_s(help_steps: int, model: metrics.OperatorModel = metrics.OPERATOR) -> float:
    """Operator seconds of the help the model values: one handover and ``help_steps`` actions."""
    return metrics.operator_seconds(1, help_steps, model)


class CounterfactualGate:
    """Asks where help is predicted to change the outcome most per second of a person's time."""

    def __init__(self, path: Path, ask_above: float, release_below: float = RELEASE_RISK,
                 name: str | None = None) -> None:
        self.net = _shared_risk(path)
        self.path = path
        self.ask_above, self.release_below = float(ask_above), float(release_below)
        self.cost_s = help_cost_s(self.net.cfg.help_steps)
        self.name = name or (f"counterfactual:{path.name}:ask={ask_above:g}" +
                             ("" if release_below == RELEASE_RISK else f":release={release_below:g}"))
        self.last_value = self.last_risk = float("nan")
        self._ready: tuple[Proposal, tuple[float, float]] | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        self._ready = None

    def _theta(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> torch.Tensor:
        if proposal.features is None or "hidden" not in proposal.extras:
            raise ValueError("the counterfactual gate reads the nav policy's features: use it with --agent nav")
        if ctx.recent is None:
            raise ValueError("the counterfactual gate reads the step loop's recent progress")
        cfg = self.net.cfg.inputs
        t = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float32))[None]  # noqa: E731
        return theta_for(cfg, t(proposal.features), t(observation["pointgoal_with_gps_compass"]),
                         t(ctx.recent.features()), t(proposal.extras["hidden"]))

    @staticmethod
    def prepare_many(gates: Sequence[CounterfactualGate], observations: Sequence[Observation],
                     proposals: Sequence[Proposal], contexts: Sequence[StepContext]) -> None:
        """One forward pass for every gate's current step (batch-invariant, so each gate
        predicts what it would alone); each gate's next :meth:`predict` reads its row."""
        for members in by_network(gates, "net"):
            theta = torch.cat([gates[k]._theta(observations[k], proposals[k], contexts[k]) for k in members])
            with torch.inference_mode():
                p = gates[members[0]].net.probs(theta)
            for row, k in enumerate(members):
                gates[k]._ready = (proposals[k], (float(p[row, ALONE]), float(p[row, HELPED])))

    def predict(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> tuple[float, float]:
        """(P(success alone), P(success with help now)) at this step."""
        ready, self._ready = self._ready, None
        if ready is not None and ready[0] is proposal:
            return ready[1]
        with torch.inference_mode():
            p = self.net.probs(self._theta(observation, proposal, ctx))[0]
        return float(p[ALONE]), float(p[HELPED])

    def score(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> float:
        """Predicted success gained by help now, per operator-second of it."""
        alone, helped = self.predict(observation, proposal, ctx)
        self.last_value, self.last_risk = helped - alone, 1.0 - alone
        return (helped - alone) / self.cost_s

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return self.score(observation, proposal, ctx) > self.ask_above

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        alone, _ = self.predict(observation, proposal, ctx)
        self.last_risk = 1.0 - alone
        return self.last_risk < self.release_below


def _knobs(parts: list[str]) -> tuple[list[str], dict[str, float]]:
    knobs: dict[str, float] = {}
    rest = []
    for p in parts:
        key, eq, value = p.partition("=")
        if eq and key in ("ask", "release"):
            try:
                knobs[key] = float(value)
            except ValueError:
                raise ValueError(f"counterfactual gate: {key}= needs a number, got {value!r}") from None
        else:
            rest.append(p)
    return rest, knobs


def _checkpoint(paths: list[str], gate: str) -> Path:
    if len(paths) > 1:
        raise ValueError(f"{gate} gate: at most one checkpoint, got {', '.join(paths)}")
    return shipped_or_given(paths[0]) if paths else CHECKPOINTS / COUNTERFACTUAL_GATE


def read_calibration(checkpoint: Path) -> dict:
    """The deploy calibration of ``checkpoint``, checked to be its own."""
    import hashlib

    path = calibration_path(checkpoint)
    if not files.exists(path):
        raise ValueError(f"{path.name}: no calibration for {checkpoint.name}; run 'askhelp calibrate' first")
    try:
        cal = json.loads(files.read_bytes(path))
        sha = hashlib.sha1(files.read_bytes(checkpoint)).hexdigest()
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path.name}: not a readable calibration ({exc})") from None
    if cal.get("checkpoint_sha1") != sha:
        raise ValueError(f"{path.name} calibrates another {checkpoint.name} (SHA-1 differs): run 'askhelp calibrate' again")
    return cal


def calibrated_threshold(checkpoint: Path, target: float) -> float:
    cal = read_calibration(checkpoint)
    tau, _ = crc_threshold(cal["thresholds"], np.asarray(cal["success"]), target)
    if tau is None:
        raise ValueError(f"success {target:g} cannot be certified with {checkpoint.name}'s calibration "
                         f"({len(cal['success'])} deploy episodes): no threshold on its grid meets the bound")
    return tau


def budget_ask_threshold(checkpoint: Path, minutes_per_100: float) -> float:
    cal = read_calibration(checkpoint)
    tau, figs = budget_threshold(cal["thresholds"], np.asarray(cal["operator_seconds"]), minutes_per_100)
    if tau is None:
        least = min(figs["operator_minutes_per_100"])
        raise ValueError(f"a budget of {minutes_per_100:g} operator-minutes per 100 episodes is below the least help "
                         f"on {checkpoint.name}'s calibration grid ({least:.1f})")
    return tau


def build_counterfactual_gate(arg: str | None, config: SimConfig) -> CounterfactualGate:
    """``counterfactual[:CKPT][:ask=T][:release=R]`` (T default: the calibration's 0.90 threshold)."""
    parts, knobs = _knobs([p for p in (arg or "").split(":") if p])
    path = _checkpoint(parts, "counterfactual")
    ask = knobs["ask"] if "ask" in knobs else calibrated_threshold(path, 0.90)
    return CounterfactualGate(path, ask, knobs.get("release", RELEASE_RISK))


def _target_and_path(arg: str | None, gate: str, example: str) -> tuple[float, Path]:
    head, _, rest = (arg or "").partition(":")
    try:
        value = float(head)
    except ValueError:
        raise ValueError(f"the {gate} gate needs a number, e.g. {gate}:{example}") from None
    return value, _checkpoint([p for p in rest.split(":") if p], gate)


def build_calibrated_gate(arg: str | None, config: SimConfig) -> CounterfactualGate:
    """``calibrated:TARGET[:CKPT]``: success at least TARGET (0 < TARGET < 1) on episodes
    exchangeable with deploy's, with the least help that conformal risk control allows."""
    target, path = _target_and_path(arg, "calibrated", "0.90")
    return CounterfactualGate(path, calibrated_threshold(path, target), name=f"calibrated:{target:g}")


def build_budget_gate(arg: str | None, config: SimConfig) -> CounterfactualGate:
    """``budget:MIN_PER_100[:CKPT]``: the most help within that budget on deploy."""
    budget, path = _target_and_path(arg, "budget", "40")
    return CounterfactualGate(path, budget_ask_threshold(path, budget), name=f"budget:{budget:g}")
