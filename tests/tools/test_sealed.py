"""The sealed test split: what may not read it refuses it before any work, and every
evaluation on it is entered in the test ledger (app.tools.sealed)."""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import sys
from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest

from app.scenarios.bundled import split_episodes, split_path
from app.tools.sealed import LEDGER_COLUMNS, refuse_sealed, refuse_sealed_episodes, refuse_sealed_path, shown_command

REPO = Path(__file__).resolve().parents[2]


def _cli(*args: str, env: dict | None = None, timeout: int = 300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True, timeout=timeout,
                          cwd=REPO, env={**os.environ, **(env or {})})


def _ledger(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == LEDGER_COLUMNS
    return [dict(zip(LEDGER_COLUMNS, row)) for row in rows[1:]]


def test_the_rule_names_the_split_and_the_purpose():
    with pytest.raises(ValueError, match="^the test split is sealed: it is for final reports only, not for training$"):
        refuse_sealed("test", "training")
    for split in ("train", "val", "transfer", "deploy", None):
        refuse_sealed(split, "training")
    with pytest.raises(ValueError, match="not for selection"):
        refuse_sealed_path(REPO / "scenarios" / "test", "selection")
    with pytest.raises(ValueError, match="not for selection"):
        refuse_sealed_path("scenarios/test/test-003.yaml", "selection")
    refuse_sealed_path(REPO / "scenarios" / "val", "selection")
    with pytest.raises(ValueError, match="not for calibration"):
        refuse_sealed_episodes(split_episodes("test")[:1], "calibration")
    refuse_sealed_episodes(split_episodes("val"), "calibration")
    assert shown_command(["/somewhere/bin/askhelp", "run", "--out", str(REPO / "runs" / "x"), "--agent",
                          "nav:/elsewhere/ckpt/nav.pt", f"--work-dir={REPO}"], REPO) == \
        "askhelp run --out runs/x --agent nav:.../nav.pt --work-dir=."


def test_every_run_on_the_test_split_is_entered_in_the_ledger(tmp_path):
    ledger = tmp_path / "ledger" / "test-ledger.csv"
    env = {"ASKHELP_TEST_LEDGER": str(ledger)}
    before = datetime.now(timezone.utc) - timedelta(seconds=2)
    res = _cli("run", "--split", "test", "--agent", "expert", "--gate", "never", "--episodes", "2", "--seed", "3",
               "--max-steps", "20", "--out", str(tmp_path / "run"), env=env)
    assert res.returncode == 0, res.stderr[-2000:]
    (line,) = _ledger(ledger)
    assert before <= datetime.fromisoformat(line["time"]) <= datetime.now(timezone.utc)
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()
    assert line["commit"] == head
    assert line["command"] == ("askhelp run --split test --agent expert --gate never --episodes 2 --seed 3 "
                               "--max-steps 20 --out .../run")
    assert line["what"] == "run: agent=expert gate=never takeover=per-step episodes=2 seed=3 max_steps=20"
    # Another split adds nothing; the test split's files named as a scenario count as a look.
    assert _cli("run", "--split", "val", "--agent", "expert", "--episodes", "1", "--max-steps", "5",
                env=env).returncode == 0
    assert len(_ledger(ledger)) == 1
    res = _cli("run", "--scenario", "scenarios/test/test-004.yaml", "--agent", "expert", "--episodes", "1",
               "--max-steps", "5", env=env)
    assert res.returncode == 0, res.stderr[-2000:]
    second = _ledger(ledger)[1]
    assert second["command"].startswith("askhelp run --scenario scenarios/test/test-004.yaml")
    assert "episodes=1 seed=0" in second["what"]
    assert str(tmp_path) not in ledger.read_text() and str(REPO) not in ledger.read_text()


def test_the_committed_ledger_starts_with_its_header_and_the_suite_writes_elsewhere(scratch_test_ledger):
    assert (REPO / "results" / "test-ledger.csv").read_text().splitlines()[0] == ",".join(LEDGER_COLUMNS)
    assert os.environ["ASKHELP_TEST_LEDGER"] == str(scratch_test_ledger)


def test_calibration_and_selection_refuse_the_test_split(tmp_path):
    from app.experiments.table1 import calibrate_thresholds
    from app.experiments.table2 import select_length

    with pytest.raises(ValueError, match="sealed: it is for final reports only, not for calibration"):
        calibrate_thresholds(split="test")
    with pytest.raises(ValueError, match="sealed: it is for final reports only, not for selection"):
        select_length(out=tmp_path, split="test")
    assert not any(tmp_path.iterdir())


@pytest.mark.slow
def test_training_refuses_the_test_split_even_under_another_name(tmp_path):
    """Training reads the train split by name; a scenarios root whose train split holds
    the test split's files is refused by their label, before any rollout."""
    from policies.gate.ppo import train_gate
    from policies.gate.ppo_config import GatePPOConfig

    with pytest.raises(ValueError, match="not for training"):
        train_gate(GatePPOConfig(split="test", work_dir=str(tmp_path / "w"), out=str(tmp_path / "g.pt")))
    assert not (tmp_path / "w").exists()
    root = tmp_path / "scenarios"
    (root / "train").mkdir(parents=True)
    shutil.copy(split_path("test") / "test-000.yaml", root / "train" / "test-000.yaml")
    env = {"ASKHELP_SCENARIOS": str(root)}
    res = _cli("train", "gate", "--tiny", "--no-resume", "--work-dir", str(tmp_path / "gw"), "--out",
               str(tmp_path / "gate.pt"), env=env, timeout=120)
    assert res.returncode == 2 and "the test split is sealed" in res.stderr and "not for training" in res.stderr, \
        res.stderr[-2000:]
    assert "Traceback" not in res.stderr and not (tmp_path / "gate.pt").exists()
    res = _cli("train", "nav", "--tiny", "--no-resume", "--work-dir", str(tmp_path / "nw"), "--out",
               str(tmp_path / "nav.pt"), env=env, timeout=120)
    assert res.returncode == 2 and "not for training" in res.stderr, res.stderr[-2000:]
    assert not (tmp_path / "nav.pt").exists()


def test_improve_and_shipping_refuse_the_test_split(tmp_path):
    from app.experiments.improve import Improve, ImproveConfig

    with pytest.raises(ValueError, match="not for learning from deployment"):
        Improve(ImproveConfig(split="test", work_dir=str(tmp_path / "work")))
    assert not (tmp_path / "work").exists()
    res = _cli("improve", "--split", "test", "--tiny", "--work-dir", str(tmp_path / "w"), "--out",
               str(tmp_path / "o"), timeout=60)
    assert res.returncode == 2 and "sealed: it is for final reports only, not for learning from deployment" in \
        res.stderr, res.stderr[-2000:]
    res = _cli("improve", "--split", "test", "--ship", "--tiny", "--work-dir", str(tmp_path / "w"), "--out",
               str(tmp_path / "o"), timeout=60)
    assert res.returncode == 2 and "not for shipping (askhelp improve --ship)" in res.stderr, res.stderr[-2000:]
    assert not (tmp_path / "w").exists() and not (tmp_path / "o").exists()


@pytest.mark.slow
def test_the_counterfactual_labels_and_calibration_refuse_the_test_split(tmp_path):
    """Both read deploy (and train) by name: a scenarios root whose deploy and train hold
    the test split's files is refused by their label, by the commands, before any work."""
    root = tmp_path / "scenarios"
    for split in ("train", "deploy"):
        (root / split).mkdir(parents=True)
        for k in range(2):
            shutil.copy(split_path("test") / f"test-00{k}.yaml", root / split / f"test-00{k}.yaml")
    env = {"ASKHELP_SCENARIOS": str(root)}
    res = _cli("calibrate", "--gate", "gate-cf.pt", "--work-dir", str(tmp_path / "cal"), env=env, timeout=120)
    assert res.returncode == 2 and "not for calibration" in res.stderr and "Traceback" not in res.stderr, \
        res.stderr[-2000:]
    res = _cli("train", "counterfactual", "--work-dir", str(tmp_path / "cf"), "--out", str(tmp_path / "cf.pt"),
               env=env, timeout=120)
    assert res.returncode == 2 and "not for training" in res.stderr, res.stderr[-2000:]
    assert not (tmp_path / "cal").exists() and not (tmp_path / "cf").exists() and not (tmp_path / "cf.pt").exists()
