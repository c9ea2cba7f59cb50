"""The default that ships: the nav policy ``askhelp improve`` fine-tuned on deploy help,
with the gate re-fitted to it, run as a pair wherever ``default`` is named; the paper's
frozen policies stay shipped beside them, so Table I and Table II still reproduce."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys

from app.defaults import CONSOLE_TAKEOVER, default_policies
from app.experiments.improve import ImproveConfig
from policies.resources import CHECKPOINTS, HANDOVER_GATE, IMPROVED_GATE, IMPROVED_NAV, NAV_CHECKPOINT


def _env(repo_root) -> dict:
    return {**os.environ, "PYTHONPATH": str(repo_root)}


def test_the_default_is_the_improved_pair_and_its_card_ties_the_gate_to_the_nav_weights():
    card = json.loads((CHECKPOINTS / IMPROVED_GATE).with_suffix(".json").read_text())["shipped"]
    assert default_policies() == (f"nav:{IMPROVED_NAV}", f"learned:{IMPROVED_GATE}{card['operating_point']}",
                                  CONSOLE_TAKEOVER)
    assert card["nav"] == IMPROVED_NAV
    assert card["nav_sha1"] == hashlib.sha1((CHECKPOINTS / IMPROVED_NAV).read_bytes()).hexdigest()
    assert card["operating_point"] in ImproveConfig().operating_points  # chosen on deploy among these
    nav_card = json.loads((CHECKPOINTS / IMPROVED_NAV).with_suffix(".json").read_text())
    assert nav_card["shipped"]["round"] == card["round"] and nav_card["training"]["interventions"]["helped_steps"] > 0
    # The old pair and the paper's gates stay: Table I and Table II name them.
    for name in (NAV_CHECKPOINT.name, HANDOVER_GATE, "gate-lh0.5.pt", "gate-lh1.pt", "gate-ho.pt"):
        assert (CHECKPOINTS / name).exists(), name


def test_run_with_the_default_gate_drives_with_its_own_nav_policy_from_any_directory(tmp_path, repo_root):
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate", "default",
                          "--episodes", "2", "--seed", "0", "--out", str(out)],
                         cwd=tmp_path, env=_env(repo_root), capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    agent, gate, takeover = default_policies()
    assert (summary["agent"], summary["gate"], summary["takeover"]) == (agent, gate, takeover)
    # Another nav policy under the default gate would feed it features it never saw.
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate", "default",
                          "--agent", "nav:nav.pt", "--episodes", "1"],
                         cwd=tmp_path, env=_env(repo_root), capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "reads the features" in res.stderr, res.stderr
    # Named by its checkpoint, the old default runs as before.
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--agent", "nav",
                          "--gate", f"learned:{HANDOVER_GATE}", "--takeover", "sustained:min=4", "--episodes", "1",
                          "--out", str(tmp_path / "old")],
                         cwd=tmp_path, env=_env(repo_root), capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    old = json.loads((tmp_path / "old" / "summary.json").read_text())
    assert (old["agent"], old["gate"]) == ("nav", f"learned:{HANDOVER_GATE}")
