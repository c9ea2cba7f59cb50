"""Shared fixtures: the bundled scenarios and a small hand-written one."""

from __future__ import annotations

from pathlib import Path

import pytest

from app.scenarios.loader import load_scenario

REPO = Path(__file__).resolve().parent.parent
EXAMPLE = REPO / "scenarios" / "examples" / "small-flat.yaml"


@pytest.fixture(scope="session")
def example_scenario():
    return load_scenario(EXAMPLE)


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
