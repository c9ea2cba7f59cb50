"""The settings of ``askhelp train gate`` (PPO for the interaction policy).

Kept apart from the training code, and free of torch, so that the command line can
read these fields (defaults, help, limits) for its options without importing torch.
The reward's defaults are :class:`RewardConfig`'s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from app.sim.config import SimConfig
from app.tools.setting_field import setting
from policies.gate.reward import RewardConfig
from policies.resources import NAV_CHECKPOINT

if TYPE_CHECKING:
    from policies.gate.network import GateNetConfig


def _gate_net_config() -> GateNetConfig:
    from policies.gate.network import GateNetConfig

    return GateNetConfig()


@dataclass
class GatePPOConfig:
    """Every setting of ``askhelp train gate``."""

    lambda_h: float = setting(RewardConfig.lambda_h, "interaction penalty weight (Eq. 4)")
    total_steps: int = setting(250_000, "environment steps of training (the paper's budget)", min=1)
    split: str = "train"
    """Scenes to learn from: only the train split (and so it is no command-line option)."""
    nav_checkpoint: str = setting(str(NAV_CHECKPOINT), "the frozen nav checkpoint whose features the gate reads")
    out: str = "policies/checkpoints/gate-lh0.5.pt"
    work_dir: str = "runs/train-gate-lh0.5"
    """The command line names both after --lambda-h unless told otherwise."""
    seed: int = setting(0, "seed of the episode draws, the gate's sampling and its weights")
    workers: int = setting(2, "rollout processes", min=1)
    num_envs: int = setting(8, "environments stepped in lock-step per worker (nav and gate run batched)", min=1)
    episodes_per_iteration: int = setting(32, "episodes played per PPO iteration", min=1)
    # The update settings below replace the first ones tried (3e-4, 4 epochs of 512, entropy
    # 0.01): with those, ~20 small steps per batch left the clip fraction at 0 and the
    # entropy near 0.55 nats for the whole 250k-step run, a gate whose asks were spread
    # like a coin's. Ten epochs of 256 at 5e-4 with a 0.001 bonus let it commit.
    lr: float = setting(5e-4, "Adam step size", min=0.0)
    anneal_lr: bool = setting(False, "decay the step size linearly to 0 over total_steps (CleanRL's default): "
                                     "the gate is the last iterate, and at a constant step size that is one draw "
                                     "from where the updates wander")
    gamma: float = setting(0.99, "discount", min=0.0, max=1.0)
    gae_lambda: float = setting(0.95, "GAE lambda", min=0.0, max=1.0)
    update_epochs: int = setting(10, "PPO epochs per batch", min=1)
    minibatch_size: int = setting(256, "PPO minibatch", min=1)
    clip_coef: float = setting(0.2, "PPO ratio clip", min=0.0)
    ent_coef: float = setting(0.001, "entropy bonus", min=0.0)
    vf_coef: float = setting(0.5, "value-loss weight", min=0.0)
    max_grad_norm: float = setting(0.5, "gradient-norm clip", min=0.0)
    distance_mode: str = setting(RewardConfig.distance_mode,
                                 "cumulative (Eq. 3 as read), per_step (ablation) or progress_sum")
    success_reward: float = setting(RewardConfig.success_reward, "s in Eq. 2: the reward for reaching the goal")
    lambda_d: float = setting(RewardConfig.lambda_d, "lambda_d in Eq. 3: the distance reward's hyperbolic discount")
    lambda_s: float = setting(RewardConfig.lambda_s, "cost of each handover, charged when a takeover opens "
                              "(Eq. 2 extended; 0: the paper's reward)", min=0.0)
    takeover: str = setting("per-step", "per-step (the paper's), or sustained[:min=N]: the gate asks and "
                                        "releases, the first N steps of a takeover are the helper's")
    read_recent: bool = setting(False, "the gate also reads the robot's sensed recent progress")
    read_nav_hidden: bool = setting(False, "the gate also reads the nav policy's recurrent state")
    stop_check: bool = setting(False, "the helper also drives whenever the nav policy would stop short of the goal "
                                      "(app.roles.gates.StopCheck); those steps are no decision of the gate's")
    init_from: str | None = setting(None, "start from this gate checkpoint's weights (re-fitting a gate to a retrained "
                                 "nav policy); none: fresh weights")
    net: GateNetConfig = field(default_factory=_gate_net_config)
    sim: SimConfig = field(default_factory=SimConfig)

    def reward(self) -> RewardConfig:
        return RewardConfig(self.success_reward, self.lambda_d, self.lambda_h, self.distance_mode, self.lambda_s)

    def net_config(self, nav_hidden_dim: int) -> GateNetConfig:
        """``net`` with the memory inputs these settings ask for; a sustained-takeover
        gate reads the takeover state, since its decision there is the release."""
        from policies.gate.network import GateNetConfig

        sustained = self.takeover.startswith("sustained")
        if not (sustained or self.read_recent or self.read_nav_hidden):
            return self.net
        return GateNetConfig(self.net.visual_dim, self.net.hidden_dim, recent=self.read_recent,
                             nav_hidden_dim=nav_hidden_dim if self.read_nav_hidden else 0, takeover=sustained)
