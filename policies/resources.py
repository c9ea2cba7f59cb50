"""Where the shipped checkpoints live: ``checkpoints/`` inside this package, in a
checkout and in an installed wheel alike, so they are found from any working directory."""

from __future__ import annotations

from pathlib import Path

CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
NAV_CHECKPOINT = CHECKPOINTS / "nav.pt"
"""The shipped navigation policy (here, not beside its loader, so that settings naming it
need not import torch)."""
HANDOVER_GATE = "gate-ho-lh1.pt"
"""The shipped handover-aware gate, chosen on train among the handover-aware candidates
(README, "Takeovers"); a file name in CHECKPOINTS, as gate specs name it."""
