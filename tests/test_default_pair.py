"""What ``default`` means: a nav policy and the gate fitted to its features, run as a
pair wherever ``default`` is named. Until ``askhelp improve --ship`` ships a better pair
(results/improve.json: round 3 was not better on val, so none is), that is the paper's
frozen nav policy with the handover-aware gate."""

from __future__ import annotations

import json
import os
import subprocess
import sys

from app.defaults import CONSOLE_TAKEOVER, default_policies
from policies.resources import CHECKPOINTS, HANDOVER_GATE, IMPROVED_GATE, IMPROVED_NAV


def _env(repo_root) -> dict:
    return {**os.environ, "PYTHONPATH": str(repo_root)}


def test_nothing_better_shipped_so_the_default_is_the_frozen_nav_policy_with_the_handover_aware_gate(repo_root):
    rows = json.loads((repo_root / "results" / "improve.json").read_text())["rows"]
    assert rows[-1]["val_gate_success"] < 0.90  # the shipping rule's refusal (README, "Learning from the help")
    assert not (CHECKPOINTS / IMPROVED_NAV).exists() and not (CHECKPOINTS / IMPROVED_GATE).exists()
    assert default_policies() == ("nav", f"learned:{HANDOVER_GATE}", CONSOLE_TAKEOVER)


def test_run_with_the_default_gate_drives_with_its_own_nav_policy_and_refuses_another(tmp_path, repo_root):
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate", "default",
                          "--episodes", "2", "--seed", "0", "--out", str(out)],
                         cwd=tmp_path, env=_env(repo_root), capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert (summary["agent"], summary["gate"], summary["takeover"]) == default_policies()
    # Another nav policy under the default gate would feed it features it never saw.
    other = repo_root / "results" / "improve-rounds" / "round-3" / "nav.pt"
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate", "default",
                          "--agent", f"nav:{other}", "--episodes", "1"],
                         cwd=tmp_path, env=_env(repo_root), capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "reads the features" in res.stderr, res.stderr
