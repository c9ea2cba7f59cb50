"""The counterfactual gate's model: P(success alone) and P(success if helped now), learned
by supervised learning from the labels of :mod:`policies.gate.counterfactual_labels`.

ThriftyDAgger and Fleet-DAgger gate on a learned *risk* (a Q-function of failing, fitted
by bootstrapped targets); here the simulator played both futures, so both outcomes are
direct labels and a classifier fits them: the risk is 1 - P(alone), the value of help now
is P(helped) - P(alone). The inputs are the handover-aware gate's: the nav policy's visual
embedding, the goal, the sensed recent progress and the nav recurrent state (read as
:func:`policies.gate.network.theta_for` joins them), standardised by the label set's
statistics, which the checkpoint carries.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from torch import nn

from policies.checkpoint_io import read_tagged, write_tagged
from policies.gate.network import GateNetConfig, theta_for
from policies.inference import MIN_ROWS, pad_rows

FORMAT = "askhelp-risk/1"
ALONE, HELPED = 0, 1


@dataclass(frozen=True)
class RiskNetConfig:
    inputs: GateNetConfig = GateNetConfig(recent=True, nav_hidden_dim=256)
    hidden_dim: int = 32
    dropout: float = 0.5
    """Small and heavily regularised: a few thousand labelled states against 517 inputs.
    Chosen on held-out labelled episodes (train and deploy's label scenes) among
    128/0.1, 64/0.3 and 32/0.5: held-out loss 0.91, 0.85 and 0.68 on the first 73 episodes."""
    help_steps: int = 8
    """Expert steps of the help whose value the model predicts (the labels' ``help_steps``)."""


class RiskNet(nn.Module):
    """Two logits per state: success alone, success with ``help_steps`` of help now."""

    def __init__(self, cfg: RiskNetConfig | None = None) -> None:
        super().__init__()
        self.cfg = cfg or RiskNetConfig()
        cin = self.cfg.inputs.input_dim
        h = self.cfg.hidden_dim
        self.body = nn.Sequential(nn.Linear(cin, h), nn.ReLU(), nn.Dropout(self.cfg.dropout),
                                  nn.Linear(h, h), nn.ReLU(), nn.Dropout(self.cfg.dropout), nn.Linear(h, 2))
        self.register_buffer("mean", torch.zeros(cin))
        self.register_buffer("scale", torch.ones(cin))

    def forward(self, theta: torch.Tensor) -> torch.Tensor:
        return self.body((theta - self.mean) / self.scale)

    def probs(self, theta: torch.Tensor) -> torch.Tensor:
        """(B, 2): P(success alone), P(success helped now); batch-invariant
        (:mod:`policies.inference`)."""
        b = theta.shape[0]
        logits = self(pad_rows(theta))[:b] if b < MIN_ROWS else self(theta)
        # Row by row: the vectorised sigmoid treats a batch's last elements apart from the
        # rest, so over the whole batch a row's result would depend on where it sits.
        return torch.stack([torch.sigmoid(row) for row in logits]) if b else torch.sigmoid(logits)

    def config_dict(self) -> dict:
        d = asdict(self.cfg)
        return d


def _config(net: dict) -> RiskNetConfig:
    return RiskNetConfig(inputs=GateNetConfig(**net["inputs"]), hidden_dim=net["hidden_dim"],
                         dropout=net["dropout"], help_steps=net["help_steps"])


def thetas(labels: dict[str, np.ndarray], cfg: GateNetConfig) -> torch.Tensor:
    """The model's inputs for every labelled state."""
    t = {k: torch.from_numpy(np.asarray(labels[k], dtype=np.float32)) for k in
         ("visual", "pointgoal", "recent", "nav_hidden")}
    return theta_for(cfg, t["visual"], t["pointgoal"], t["recent"], t["nav_hidden"])


@dataclass(frozen=True)
class FitConfig:
    epochs: int = 400
    batch: int = 256
    lr: float = 2e-4
    weight_decay: float = 1e-1
    patience: int = 40
    holdout: float = 0.2
    """Share of the labelled episodes (whole episodes, drawn with ``seed``) held out to stop
    training: labels of train and deploy only, never a reported split."""
    seed: int = 0


def _loss(logits: torch.Tensor, alone: torch.Tensor, helped: torch.Tensor) -> torch.Tensor:
    bce = nn.functional.binary_cross_entropy_with_logits
    mask = helped >= 0
    loss = bce(logits[:, ALONE], alone)
    if bool(mask.any()):
        loss = loss + bce(logits[mask, HELPED], helped[mask])
    return loss


def fit(labels: dict[str, np.ndarray], cfg: RiskNetConfig = RiskNetConfig(), fit_cfg: FitConfig = FitConfig()) \
        -> tuple[RiskNet, dict]:
    """Fit the model; returns it (the epoch with the least held-out loss) and its record."""
    torch.manual_seed(fit_cfg.seed)
    t0 = time.monotonic()
    x = thetas(labels, cfg.inputs)
    alone = torch.from_numpy(labels["alone"].astype(np.float32))
    helped = torch.from_numpy(labels["helped"].astype(np.float32))
    episodes = np.unique(labels["episode_index"])
    rng = np.random.default_rng(fit_cfg.seed)
    held = set(rng.choice(episodes, size=max(1, int(round(fit_cfg.holdout * len(episodes)))), replace=False).tolist())
    is_held = torch.from_numpy(np.isin(labels["episode_index"], list(held)))
    tr, va = ~is_held, is_held
    net = RiskNet(cfg)
    net.mean.copy_(x[tr].mean(0))
    net.scale.copy_(x[tr].std(0).clamp_min(1e-3))
    opt = torch.optim.AdamW(net.parameters(), lr=fit_cfg.lr, weight_decay=fit_cfg.weight_decay)
    best, best_state, best_epoch, history = math.inf, None, -1, []
    gen = torch.Generator().manual_seed(fit_cfg.seed)
    idx_tr = torch.nonzero(tr).squeeze(1)
    for epoch in range(fit_cfg.epochs):
        net.train()
        perm = idx_tr[torch.randperm(len(idx_tr), generator=gen)]
        for k in range(0, len(perm), fit_cfg.batch):
            b = perm[k:k + fit_cfg.batch]
            opt.zero_grad()
            _loss(net(x[b]), alone[b], helped[b]).backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            val = float(_loss(net(x[va]), alone[va], helped[va]))
        history.append(round(val, 5))
        if val < best - 1e-5:
            best, best_epoch = val, epoch
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        elif epoch - best_epoch >= fit_cfg.patience:
            break
    assert best_state is not None
    net.load_state_dict(best_state)
    net.eval()
    with torch.no_grad():
        p = net.probs(x[va]).numpy()
    a, h = alone[va].numpy(), helped[va].numpy()
    record = {"fit": asdict(fit_cfg), "rows": int(len(x)), "train_rows": int(tr.sum()), "holdout_rows": int(va.sum()),
              "holdout_episodes": len(held), "best_epoch": best_epoch, "epochs_run": len(history),
              "holdout_loss": round(best, 5), "holdout_brier_alone": round(float(np.mean((p[:, 0] - a) ** 2)), 4),
              "holdout_brier_helped": round(float(np.mean((p[h >= 0, 1] - h[h >= 0]) ** 2)), 4)
              if (h >= 0).any() else None,
              "fit_seconds": round(time.monotonic() - t0, 1)}
    return net, record


def save_risk(net: RiskNet, path: Path, record: dict, card: dict) -> None:
    write_tagged(Path(path), FORMAT, net.config_dict(), net.state_dict(), record, card)


def load_risk(path: str | Path) -> RiskNet:
    ck = read_tagged(Path(path), FORMAT, "train one with 'askhelp train counterfactual'")
    net = RiskNet(_config(ck["net"]))
    net.load_state_dict(ck["state_dict"])
    net.eval()
    return net
