"""Where the bundled splits live, and loading them by name."""

from __future__ import annotations

import os
from pathlib import Path

from app.scenarios.loader import Episode, ScenarioError, load_scenarios
from app.tools.resources import scenarios_dir


def scenarios_root() -> Path:
    """``$ASKHELP_SCENARIOS`` if set (another set of splits), else the scenarios that
    ship with askhelp, wherever it is installed."""
    env = os.environ.get("ASKHELP_SCENARIOS")
    if env:
        return Path(env)
    return scenarios_dir()


def split_path(split: str) -> Path:
    root = scenarios_root()
    path = root / split
    if not path.is_dir():
        known = sorted(p.name for p in root.iterdir() if p.is_dir()) if root.is_dir() else []
        raise ScenarioError(f"no split named {split!r} under {root} (known: {', '.join(known) or 'none'})")
    return path


def pooled_episodes(path: str | Path) -> list[Episode]:
    """Every episode of every scenario file at ``path`` (a file or a folder)."""
    return [ep for sc in load_scenarios(path) for ep in sc.episodes]


def split_episodes(split: str) -> list[Episode]:
    return pooled_episodes(split_path(split))
