"""What ``default`` means: a nav policy and the gate fitted to its features, run as a
pair wherever ``default`` is named. ``askhelp improve --stop-check ... --finetune-from
round0 --ship`` shipped the pair its round 3 made (results/improve-ft/improve.json: better
on val than round 0 by the shipping rule as it read then; it reads deploy now), at the operating point chosen on deploy, with
the stop check; the paper's frozen nav policy and the handover-aware gate ship beside it."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys

from app.experiments.improve import better_than_round0
from policies.defaults import CONSOLE_TAKEOVER, default_policies
from policies.resources import CHECKPOINTS, HANDOVER_GATE, IMPROVED_GATE, IMPROVED_NAV, NAV_CHECKPOINT


def _env(repo_root) -> dict:
    return {**os.environ, "PYTHONPATH": str(repo_root)}


def _deploy_like(row: dict) -> dict:
    """A val row under the names the rule reads, to apply the same two counts to it."""
    return {"round": row["round"], "deploy_autonomous_success": row["val_autonomous_success"],
            "deploy_gate_success": row["val_gate_success"], "deploy_gate_operator_s": row["val_gate_operator_s"]}


def test_the_shipped_default_is_the_pair_improve_made_and_passed_the_shipping_rule(repo_root):
    doc = json.loads((repo_root / "results" / "improve-ft" / "improve.json").read_text())
    # It shipped when the rule read val (the rule reads deploy now: better_than_round0 over
    # deploy_figures, tests/experiments/test_improve.py); its record, by the two counts of that time:
    first, last = doc["rows"][0], doc["rows"][-1]
    assert last["val_autonomous_success"] > first["val_autonomous_success"]
    assert last["val_gate_success"] >= 0.90 and last["val_gate_operator_s"] < first["val_gate_operator_s"]
    assert better_than_round0([_deploy_like(first), _deploy_like(last)])[0]
    card = json.loads((CHECKPOINTS / IMPROVED_GATE).with_suffix(".json").read_text())["shipped"]
    assert card["round"] == last["round"] == 3 and card["operating_point"] == last["operating_point"]
    assert card["nav_sha1"] == hashlib.sha1((CHECKPOINTS / IMPROVED_NAV).read_bytes()).hexdigest()
    assert default_policies() == (f"nav:{IMPROVED_NAV}", f"learned:{IMPROVED_GATE}{card['operating_point']}",
                                  CONSOLE_TAKEOVER)
    assert default_policies()[1].endswith("+stop-check")
    # What Table I and Table II were made with ships still.
    assert NAV_CHECKPOINT.exists() and (CHECKPOINTS / HANDOVER_GATE).exists()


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


def test_a_gate_named_without_an_agent_drives_with_the_nav_policy_it_was_fitted_to():
    from policies.defaults import nav_for_gate

    assert nav_for_gate(default_policies()[1]) == default_policies()[0]  # the shipped pair's, from its card
    for gate in ("learned", f"learned:{HANDOVER_GATE}", f"learned:{HANDOVER_GATE}:greedy:ask=0.3+stop-check",
                 "stuck:10", "never"):
        assert nav_for_gate(gate) == "nav"  # fitted to the frozen nav policy, or reading nothing of it
