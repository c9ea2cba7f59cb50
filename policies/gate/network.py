"""The interaction policy: a small MLP over theta_t = (nav visual embedding, point goal).

It outputs P(a_r) (proceed autonomously) and P(a_h) (ask for help). The paper's
certainty is the margin between the two, c_t = |P(a_h | theta_t) - P(a_r | theta_t)|,
and 1 - c_t is the implicit uncertainty estimate the interaction penalty scales with.

The handover-aware gate reads more than one frame, each input an option (and an
ablation): the robot's sensed recent progress (:mod:`app.roles.recent_progress`), the nav
policy's recurrent state, and whether a takeover is open and for how long. Under
sustained takeovers the same two outputs mean "the helper drives this step": opening a
takeover when none is open, keeping it when one is (P(a_r) is then the release).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from app.roles.recent_progress import RECENT_FEATURES
from policies.inference import MIN_ROWS, pad_rows
from policies.nav.network import GOAL_FEATURES, goal_features

PROCEED, ASK = 0, 1


TAKEOVER_FEATURES = 2
"""Whether a takeover is open, and its length so far (/10, capped at 3)."""


@dataclass(frozen=True)
class GateNetConfig:
    visual_dim: int = 256
    hidden_dim: int = 128
    recent: bool = False
    """Read the robot's sensed recent progress (steps since progress, bumps, distance fallen)."""
    nav_hidden_dim: int = 0
    """Read the nav policy's recurrent state (its size; 0: not read)."""
    takeover: bool = False
    """Read whether a takeover is open and how long it has lasted."""

    @property
    def input_dim(self) -> int:
        return (self.visual_dim + GOAL_FEATURES + (RECENT_FEATURES if self.recent else 0) + self.nav_hidden_dim
                + (TAKEOVER_FEATURES if self.takeover else 0))


def takeover_features(steps: torch.Tensor) -> torch.Tensor:
    """(open, length) for takeover lengths ``steps`` (0: none open), shape (B, 2)."""
    steps = steps.to(torch.float32)
    return torch.stack([(steps > 0).to(torch.float32), torch.clamp(steps / 10.0, max=3.0)], dim=-1)


def gate_inputs(visual: torch.Tensor, pointgoal: torch.Tensor, *extras: torch.Tensor) -> torch.Tensor:
    """theta_t: the frozen encoder's embedding joined with the goal features, then the
    memory inputs the gate was built with, in :class:`GateNetConfig`'s order."""
    return torch.cat([visual, goal_features(pointgoal), *extras], dim=-1)


def theta_for(cfg: GateNetConfig, visual: torch.Tensor, pointgoal: torch.Tensor, recent: torch.Tensor | None = None,
              nav_hidden: torch.Tensor | None = None, takeover_steps: torch.Tensor | None = None) -> torch.Tensor:
    """The inputs a gate built with ``cfg`` reads, batched (B, ...): the memory parts
    it was not built with are ignored, and a part it needs must be given."""
    extras = []
    for wanted, value, what in ((cfg.recent, recent, "recent progress"),
                                (cfg.nav_hidden_dim > 0, nav_hidden, "the nav policy's recurrent state"),
                                (cfg.takeover, takeover_steps, "the takeover state")):
        if wanted and value is None:
            raise ValueError(f"this gate reads {what}, which was not given")
    if cfg.recent:
        extras.append(recent)
    if cfg.nav_hidden_dim:
        extras.append(nav_hidden)
    if cfg.takeover:
        extras.append(takeover_features(takeover_steps))
    return gate_inputs(visual, pointgoal, *extras)


def _mlp(cin: int, hidden: int, cout: int, out_gain: float) -> nn.Sequential:
    layers = [nn.Linear(cin, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(), nn.Linear(hidden, cout)]
    for m in layers:
        if isinstance(m, nn.Linear):
            nn.init.orthogonal_(m.weight, 2**0.5)
            nn.init.zeros_(m.bias)
    nn.init.orthogonal_(layers[-1].weight, out_gain)  # CleanRL: small actor head, so early policy is near 50/50
    return nn.Sequential(*layers)


class GatePolicy(nn.Module):
    """Actor (2 logits) and critic (1 value), separate MLPs as in CleanRL's PPO."""

    def __init__(self, cfg: GateNetConfig | None = None) -> None:
        super().__init__()
        self.cfg = cfg or GateNetConfig()
        cin = self.cfg.input_dim
        self.actor = _mlp(cin, self.cfg.hidden_dim, 2, 0.01)
        self.critic = _mlp(cin, self.cfg.hidden_dim, 1, 1.0)

    def forward(self, theta: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.actor(theta), self.critic(theta).squeeze(-1)

    def probs(self, theta: torch.Tensor) -> torch.Tensor:
        """(P(a_r), P(a_h)) per row, batch-invariant (:mod:`policies.inference`): what
        acting reads, one robot or many."""
        b = theta.shape[0]
        if b < MIN_ROWS:
            return torch.softmax(self.actor(pad_rows(theta)), dim=-1)[:b]
        return torch.softmax(self.actor(theta), dim=-1)

    def config_dict(self) -> dict:
        return asdict(self.cfg)


def certainty(probs: torch.Tensor) -> torch.Tensor:
    """c_t = |P(a_h) - P(a_r)| (the paper's Interaction Policy section)."""
    return (probs[..., ASK] - probs[..., PROCEED]).abs()
