"""Gate checkpoints (weights + architecture + training record) and their cards."""

from __future__ import annotations

from pathlib import Path

from policies.checkpoint_io import CheckpointError, read_tagged, write_tagged
from policies.gate.network import GateNetConfig, GatePolicy
from policies.resources import CHECKPOINTS

FORMAT = "askhelp-gate/1"
GateCheckpointError = CheckpointError


def default_gate_path(lambda_h: float = 0.5) -> Path:
    return CHECKPOINTS / f"gate-lh{lambda_h:g}.pt"


def save_gate(gate: GatePolicy, path: str | Path, record: dict) -> None:
    write_tagged(Path(path), FORMAT, gate.config_dict(), gate.state_dict(), record, {})


def load_gate(path: str | Path) -> GatePolicy:
    ck = read_tagged(Path(path), FORMAT, "train one with 'askhelp train gate'")
    gate = GatePolicy(GateNetConfig(**ck["net"]))
    gate.load_state_dict(ck["state_dict"])
    gate.eval()
    return gate
