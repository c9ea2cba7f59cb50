"""Where the shipped checkpoints live: ``checkpoints/`` inside this package, in a
checkout and in an installed wheel alike, so they are found from any working directory."""

from __future__ import annotations

from pathlib import Path

CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
NAV_CHECKPOINT = CHECKPOINTS / "nav.pt"
"""The shipped navigation policy (here, not beside its loader, so that settings naming it
need not import torch)."""
