"""Navigation-policy checkpoints: weights, the architecture to rebuild them, and a card.

A checkpoint is self-describing (format tag + network config + training record), so
``askhelp run --agent nav:PATH`` needs nothing but the file. The card (``nav.json``
beside ``nav.pt``) is the human-readable record: command, data, steps, wall time and
evaluation results.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch

from policies.nav.network import NavNetConfig, NavPolicy

FORMAT = "askhelp-nav/1"
REPO = Path(__file__).resolve().parents[2]
DEFAULT_CHECKPOINT = REPO / "policies" / "checkpoints" / "nav.pt"


class CheckpointError(ValueError):
    pass


def card_path(checkpoint: str | Path) -> Path:
    return Path(checkpoint).with_suffix(".json")


def save_checkpoint(policy: NavPolicy, path: str | Path, record: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"format": FORMAT, "net": policy.config_dict(), "state_dict": policy.state_dict(), "record": record},
               path)
    card = card_path(path)
    existing = json.loads(card.read_text()) if card.exists() else {}
    existing.update({"checkpoint": path.name, "format": FORMAT, "network": policy.config_dict(),
                     "parameters": sum(p.numel() for p in policy.parameters()), "training": record})
    card.write_text(json.dumps(existing, indent=2) + "\n")


def load_checkpoint(path: str | Path | None = None) -> NavPolicy:
    path = Path(path) if path else DEFAULT_CHECKPOINT
    if not path.exists():
        raise CheckpointError(f"{path}: no such checkpoint (train one with 'askhelp train nav')")
    try:
        ck = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated or foreign file
        raise CheckpointError(f"{path}: not a readable checkpoint ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(ck, dict) or ck.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not an {FORMAT} checkpoint")
    policy = NavPolicy(NavNetConfig(**ck["net"]))
    policy.load_state_dict(ck["state_dict"])
    policy.eval()
    return policy
