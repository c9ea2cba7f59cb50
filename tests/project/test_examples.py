"""Every script in examples/ runs, as a user would start it, with settings small enough
for the suite, and does what its header says."""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import pytest

SMALL_FLAT = "scenarios/examples/small-flat.yaml"


def run_example(repo_root, name: str, *args: str, timeout: int = 300) -> str:
    res = subprocess.run([sys.executable, f"examples/{name}", *args], cwd=repo_root, capture_output=True, text=True,
                         timeout=timeout)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-4000:]
    return res.stdout


def test_every_example_has_a_smoke_test_and_a_header(repo_root):
    source = (repo_root / "tests" / "project" / "test_examples.py").read_text()
    for script in sorted((repo_root / "examples").glob("*.py")):
        text = script.read_text()
        assert text.startswith('"""'), f"{script.name} starts without its header"
        assert f'"{script.name}"' in source, f"{script.name} has no smoke test here"


@pytest.mark.slow
def test_train_ppo(tmp_path, repo_root):
    out = run_example(repo_root, "train_ppo.py", "--timesteps", "256", "--n-steps", "128", "--eval-episodes", "1",
                      "--max-steps", "40", "--out", str(tmp_path))
    assert (tmp_path / "ppo-pointnav.zip").is_file()
    assert "success 0/1" in out or "success 1/1" in out


@pytest.mark.slow
def test_custom_gate(tmp_path, repo_root):
    # seed 2 draws two val episodes in which the nav policy presses against walls
    out = run_example(repo_root, "custom_gate.py", "--split", "val", "--episodes", "2", "--seed", "2",
                      "--out", str(tmp_path))
    mine = json.loads((tmp_path / "bumps" / "summary.json").read_text())
    assert mine["gate"] == "bumps:2" and mine["n_episodes"] == 2
    rows = list(csv.DictReader(open(tmp_path / "bumps" / "episodes.csv")))
    assert {r["gate"] for r in rows} == {"bumps:2"}
    assert sum(int(r["help_requests"]) for r in rows) > 0, "the robot bumped, so the gate must have asked"
    control = json.loads((tmp_path / "random" / "summary.json").read_text())
    assert control["gate"] == f"random:{round(mine['interaction_rate_pooled'], 3):g}"
    assert "bumps:2: success" in out


@pytest.mark.slow
def test_scripted_operator(tmp_path, repo_root):
    out = run_example(repo_root, "scripted_operator.py", "--episodes", "1", "--out", str(tmp_path), "--timeout", "240")
    rows = list(csv.DictReader(open(tmp_path / "episodes.csv")))
    assert len(rows) == 1 and rows[0]["status"] == "finished"
    assert int(rows[0]["human_steps"]) > 0, "the scripted operator answered no help request"
    assert "'ack'" in out


@pytest.mark.slow
def test_ray_sweep(tmp_path, repo_root):
    out = run_example(repo_root, "ray_sweep.py", "--scenario", str(repo_root / SMALL_FLAT), "--agent", "expert",
                      "--episodes", "2", "--rates", "0,0.5", "--cpus", "1", "--out", str(tmp_path))
    assert "| random:0.5 |" in out
    execution = json.loads((tmp_path / "random-0.5" / "execution.json").read_text())
    assert execution["backend"] == "ray" and execution["episodes"] == 2
