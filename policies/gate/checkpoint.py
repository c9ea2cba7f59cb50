"""Gate checkpoints (weights + architecture + training record) and their cards."""

from __future__ import annotations

import json
from pathlib import Path

import torch

from policies.gate.network import GateNetConfig, GatePolicy

FORMAT = "askhelp-gate/1"
CHECKPOINTS = Path(__file__).resolve().parents[2] / "policies" / "checkpoints"


class GateCheckpointError(ValueError):
    pass


def default_gate_path(lambda_h: float = 0.5) -> Path:
    return CHECKPOINTS / f"gate-lh{lambda_h:g}.pt"


def save_gate(gate: GatePolicy, path: str | Path, record: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"format": FORMAT, "net": gate.config_dict(), "state_dict": gate.state_dict(), "record": record}, path)
    card = path.with_suffix(".json")
    data = json.loads(card.read_text()) if card.exists() else {}
    data.update({"checkpoint": path.name, "format": FORMAT, "network": gate.config_dict(), "training": record})
    card.write_text(json.dumps(data, indent=2) + "\n")


def load_gate(path: str | Path) -> GatePolicy:
    path = Path(path)
    if not path.exists():
        raise GateCheckpointError(f"{path}: no such gate checkpoint (train one with 'askhelp train gate')")
    try:
        ck = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise GateCheckpointError(f"{path}: not a readable checkpoint ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(ck, dict) or ck.get("format") != FORMAT:
        raise GateCheckpointError(f"{path}: not an {FORMAT} checkpoint")
    gate = GatePolicy(GateNetConfig(**ck["net"]))
    gate.load_state_dict(ck["state_dict"])
    gate.eval()
    return gate
