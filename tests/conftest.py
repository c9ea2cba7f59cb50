"""Shared fixtures: the bundled scenarios and a small hand-written one."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from app.console.recording.store import SessionStore
from app.scenarios.loader import load_scenario

REPO = Path(__file__).resolve().parent.parent
EXAMPLE = REPO / "scenarios" / "examples" / "small-flat.yaml"

# The commands the tests start keep the normal CPU priority: a batch command lowers its own
# (app.tools.batch_priority) to give way to a console, and here it would give way to the suite's
# other worker instead, starved of the CPU its test waits on. test_cli checks the lowering.
os.environ.setdefault("ASKHELP_NICE", "0")


@pytest.fixture(scope="session", autouse=True)
def scratch_test_ledger(tmp_path_factory) -> Iterator[Path]:
    """The suite's looks at the sealed test split go to a scratch ledger, never the
    committed results/test-ledger.csv; set in the environment before any test runs, so
    the commands the tests start inherit it too."""
    path = tmp_path_factory.mktemp("test-ledger") / "test-ledger.csv"
    before = os.environ.get("ASKHELP_TEST_LEDGER")
    os.environ["ASKHELP_TEST_LEDGER"] = str(path)
    yield path
    if before is None:
        os.environ.pop("ASKHELP_TEST_LEDGER", None)
    else:
        os.environ["ASKHELP_TEST_LEDGER"] = before


@pytest.fixture(scope="session")
def example_scenario():
    return load_scenario(EXAMPLE)


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def tiny_nav(tmp_path_factory) -> Path:
    """A nav checkpoint trained for seconds (``train nav --tiny``), for the gate-training tests."""
    d = tmp_path_factory.mktemp("tiny-nav")
    res = subprocess.run([sys.executable, "-m", "app.cli", "train", "nav", "--tiny", "--no-resume",
                          "--work-dir", str(d / "w"), "--out", str(d / "nav.pt")], capture_output=True, text=True,
                         timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    return d / "nav.pt"


@pytest.fixture()
def store(tmp_path):
    """A real SQLite recording in the test's folder, closed afterwards."""
    s = SessionStore(tmp_path / "console.db")
    yield s
    s.close()
