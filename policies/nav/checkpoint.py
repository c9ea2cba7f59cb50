"""Navigation-policy checkpoints: weights, the architecture to rebuild them, and a card.

A checkpoint is self-describing (format tag + network config + training record), so
``askhelp run --agent nav:PATH`` needs nothing but the file. The card (``nav.json``
beside ``nav.pt``) is the human-readable record: command, data, steps, wall time and
evaluation results.
"""

from __future__ import annotations

from pathlib import Path

from policies.checkpoint_io import CheckpointError, read_tagged, write_tagged
from policies.nav.network import NavNetConfig, NavPolicy
from policies.resources import NAV_CHECKPOINT

FORMAT = "askhelp-nav/1"
DEFAULT_CHECKPOINT = NAV_CHECKPOINT

__all__ = ["CheckpointError", "DEFAULT_CHECKPOINT", "load_checkpoint", "save_checkpoint"]


def save_checkpoint(policy: NavPolicy, path: str | Path, record: dict) -> None:
    write_tagged(Path(path), FORMAT, policy.config_dict(), policy.state_dict(), record,
                 {"parameters": sum(p.numel() for p in policy.parameters())})


def load_checkpoint(path: str | Path | None = None) -> NavPolicy:
    ck = read_tagged(Path(path) if path else DEFAULT_CHECKPOINT, FORMAT, "train one with 'askhelp train nav'")
    policy = NavPolicy(NavNetConfig(**ck["net"]))
    policy.load_state_dict(ck["state_dict"])
    policy.eval()
    return policy
