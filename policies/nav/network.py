"""The navigation policy's network: a ResNet18-shaped RGB encoder, the point goal, a GRU,
an actor over the four actions and a critic (Habitat's PointNav baseline layout).

The encoder keeps ResNet18's shape (7x7 stride-2 stem, max-pool, four stages of two
BasicBlocks, strides 1-2-2-2) at a quarter of its width (16-32-64-128 channels instead
of 64-512) with GroupNorm as in Habitat's baselines: at full width one 64x64 frame costs
~0.6 GFLOP, which would not train in a CPU budget; at this width it is ~40 MFLOP and
runs in a few milliseconds at batch 1.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn
from torch.nn import functional as F

from policies.inference import MIN_ROWS, pad_rows

NUM_ACTIONS = 4


@dataclass(frozen=True)
class NavNetConfig:
    """Architecture settings; stored in every checkpoint so it rebuilds itself."""

    image_size: int = 64
    base_width: int = 16
    groups: int = 8
    visual_dim: int = 256  # the embedding the interaction policy reads
    goal_dim: int = 32
    action_embed_dim: int = 16
    hidden_dim: int = 256


class BasicBlock(nn.Module):
    """ResNet's two-3x3-conv residual block (He et al. 2016), GroupNorm instead of BatchNorm
    because rollouts are small and correlated batches."""

    def __init__(self, cin: int, cout: int, stride: int, groups: int) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(cin, cout, 3, stride, 1, bias=False)
        self.norm1 = nn.GroupNorm(groups, cout)
        self.conv2 = nn.Conv2d(cout, cout, 3, 1, 1, bias=False)
        self.norm2 = nn.GroupNorm(groups, cout)
        self.down = None
        if stride != 1 or cin != cout:
            self.down = nn.Sequential(nn.Conv2d(cin, cout, 1, stride, bias=False), nn.GroupNorm(groups, cout))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        out = F.relu(self.norm1(self.conv1(x)))
        out = self.norm2(self.conv2(out))
        return F.relu(out + (x if self.down is None else self.down(x)))


class ResNetEncoder(nn.Module):
    """ResNet18-shaped encoder: uint8 RGB (B, H, W, 3) -> visual embedding (B, visual_dim)."""

    def __init__(self, cfg: NavNetConfig) -> None:
        super().__init__()
        w, g = cfg.base_width, cfg.groups
        self.stem = nn.Sequential(nn.Conv2d(3, w, 7, 2, 3, bias=False), nn.GroupNorm(g, w), nn.ReLU(),
                                  nn.MaxPool2d(3, 2, 1))
        widths = [w, 2 * w, 4 * w, 8 * w]
        layers, cin = [], w
        for i, cout in enumerate(widths):
            stride = 1 if i == 0 else 2
            layers += [BasicBlock(cin, cout, stride, g), BasicBlock(cout, cout, 1, g)]
            cin = cout
        self.layers = nn.Sequential(*layers)
        # Habitat's compression conv: keep spatial layout rather than global-pooling it away.
        self.compress = nn.Sequential(nn.Conv2d(cin, 32, 3, 1, 1, bias=False), nn.GroupNorm(4, 32), nn.ReLU())
        spatial = cfg.image_size // 32
        self.fc = nn.Sequential(nn.Flatten(), nn.Linear(32 * spatial * spatial, cfg.visual_dim), nn.ReLU())
        self.register_buffer("mean", torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1) * 255)
        self.register_buffer("std", torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1) * 255)

    def forward(self, rgb: torch.Tensor) -> torch.Tensor:
        x = rgb.permute(0, 3, 1, 2).float()
        x = (x - self.mean) / self.std
        return self.fc(self.compress(self.layers(self.stem(x))))


@dataclass
class PolicyOutput:
    logits: torch.Tensor  # (B, 4)
    value: torch.Tensor  # (B,)
    hidden: torch.Tensor  # (1, B, hidden_dim)
    visual: torch.Tensor  # (B, visual_dim): what the interaction policy reads

    @property
    def probs(self) -> torch.Tensor:
        return torch.softmax(self.logits, dim=-1)


GOAL_FEATURES = 4


def goal_features(pointgoal: torch.Tensor) -> torch.Tensor:
    """(distance, angle) -> (distance / 10, log(distance + 0.1), cos angle, sin angle).

    Habitat feeds (distance, cos, sin); the log term is added because the stop decision
    hinges on telling 0.2 m from 0.4 m, which a small network trained briefly does not
    resolve from a raw distance that spans 0-30 m (it stopped early, 0.3-0.9 m short)."""
    rho, phi = pointgoal[..., 0:1], pointgoal[..., 1:2]
    rho = rho.clamp_min(0.0)
    return torch.cat([rho / 10.0, torch.log(rho + 0.1), torch.cos(phi), torch.sin(phi)], dim=-1)


class NavPolicy(nn.Module):
    """Actor-critic over (RGB, point goal, previous action) with a GRU memory."""

    def __init__(self, cfg: NavNetConfig | None = None) -> None:
        super().__init__()
        self.cfg = cfg or NavNetConfig()
        c = self.cfg
        self.encoder = ResNetEncoder(c)
        self.goal_embed = nn.Sequential(nn.Linear(GOAL_FEATURES, 64), nn.ReLU(), nn.Linear(64, c.goal_dim))
        self.prev_action_embed = nn.Embedding(NUM_ACTIONS + 1, c.action_embed_dim)  # index 4: episode start
        self.gru = nn.GRU(c.visual_dim + c.goal_dim + c.action_embed_dim, c.hidden_dim)
        self.actor = nn.Linear(c.hidden_dim, NUM_ACTIONS)
        self.critic = nn.Linear(c.hidden_dim, 1)

    def initial_hidden(self, batch: int) -> torch.Tensor:
        return torch.zeros(1, batch, self.cfg.hidden_dim)

    def _inputs(self, visual: torch.Tensor, pointgoal: torch.Tensor, prev_action: torch.Tensor) -> torch.Tensor:
        return torch.cat([visual, F.relu(self.goal_embed(goal_features(pointgoal))),
                          self.prev_action_embed(prev_action)], dim=-1)

    def step(self, rgb: torch.Tensor, pointgoal: torch.Tensor, prev_action: torch.Tensor,
             hidden: torch.Tensor) -> PolicyOutput:
        """One step for a batch of environments: the call used when acting.

        ``prev_action`` is 4 at an episode's first step; ``hidden`` must be zeroed there.
        Batch-invariant (:mod:`policies.inference`): a batch under MIN_ROWS is padded, so
        each row's result is the one it gets in any batch.
        """
        b = rgb.shape[0]
        if b < MIN_ROWS:
            out = self._step(pad_rows(rgb), pad_rows(pointgoal), pad_rows(prev_action), pad_rows(hidden, dim=1))
            return PolicyOutput(out.logits[:b], out.value[:b], out.hidden[:, :b], out.visual[:b])
        return self._step(rgb, pointgoal, prev_action, hidden)

    def _step(self, rgb: torch.Tensor, pointgoal: torch.Tensor, prev_action: torch.Tensor,
              hidden: torch.Tensor) -> PolicyOutput:
        visual = self.encoder(rgb)
        x = self._inputs(visual, pointgoal, prev_action).unsqueeze(0)
        out, hidden = self.gru(x, hidden)
        h = out.squeeze(0)
        # The critic as a reduction along each row: a matrix product with one output column
        # sums in an order that depends on the batch (policies.inference).
        value = (h * self.critic.weight[0]).sum(-1) + self.critic.bias[0]
        return PolicyOutput(self.actor(h), value, hidden, visual)

    def sequence(self, rgb: torch.Tensor, pointgoal: torch.Tensor, prev_action: torch.Tensor,
                 lengths: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Whole padded episodes (T, B, ...) at once, for training: (logits, values, visual)."""
        T, B = prev_action.shape
        visual = self.encoder(rgb.reshape(T * B, *rgb.shape[2:])).reshape(T, B, -1)
        x = self._inputs(visual, pointgoal, prev_action)
        packed = nn.utils.rnn.pack_padded_sequence(x, lengths.cpu(), enforce_sorted=False)
        out, _ = self.gru(packed)
        out, _ = nn.utils.rnn.pad_packed_sequence(out, total_length=T)
        return self.actor(out), self.critic(out).squeeze(-1), visual

    def config_dict(self) -> dict:
        return asdict(self.cfg)
