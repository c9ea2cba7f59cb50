"""The interaction policy: a small MLP over theta_t = (nav visual embedding, point goal).

It outputs P(a_r) (proceed autonomously) and P(a_h) (ask for help). The paper's
certainty is the margin between the two, c_t = |P(a_h | theta_t) - P(a_r | theta_t)|,
and 1 - c_t is the implicit uncertainty estimate the interaction penalty scales with.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from policies.nav.network import GOAL_FEATURES, goal_features

PROCEED, ASK = 0, 1


@dataclass(frozen=True)
class GateNetConfig:
    visual_dim: int = 256
    hidden_dim: int = 128


def gate_inputs(visual: torch.Tensor, pointgoal: torch.Tensor) -> torch.Tensor:
    """theta_t: the frozen encoder's embedding joined with the goal features."""
    return torch.cat([visual, goal_features(pointgoal)], dim=-1)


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
        cin = self.cfg.visual_dim + GOAL_FEATURES
        self.actor = _mlp(cin, self.cfg.hidden_dim, 2, 0.01)
        self.critic = _mlp(cin, self.cfg.hidden_dim, 1, 1.0)

    def forward(self, theta: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.actor(theta), self.critic(theta).squeeze(-1)

    def probs(self, theta: torch.Tensor) -> torch.Tensor:
        return torch.softmax(self.actor(theta), dim=-1)

    def config_dict(self) -> dict:
        return asdict(self.cfg)


def certainty(probs: torch.Tensor) -> torch.Tensor:
    """c_t = |P(a_h) - P(a_r)| (the paper's Interaction Policy section)."""
    return (probs[..., ASK] - probs[..., PROCEED]).abs()
