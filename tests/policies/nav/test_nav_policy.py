"""The navigation policy: network contract, a tiny training run whose loss falls, and the agent."""

from __future__ import annotations

import subprocess
import sys

import pytest
import torch

from policies.nav.checkpoint import CheckpointError, load_checkpoint
from policies.nav.network import NavNetConfig, NavPolicy


def test_network_shapes_and_visual_embedding():
    net = NavPolicy(NavNetConfig())
    out = net.step(torch.zeros(3, 64, 64, 3, dtype=torch.uint8), torch.zeros(3, 2), torch.tensor([4, 0, 1]),
                   net.initial_hidden(3))
    assert out.logits.shape == (3, 4) and out.value.shape == (3,)
    assert out.visual.shape == (3, 256) and out.hidden.shape == (1, 3, 256)
    assert torch.allclose(out.probs.sum(-1), torch.ones(3))
    # BasicBlocks in a ResNet18 layout: 4 stages x 2 blocks
    from policies.nav.network import BasicBlock

    assert sum(isinstance(m, BasicBlock) for m in net.modules()) == 8


def test_sequence_matches_stepwise():
    torch.manual_seed(0)
    net = NavPolicy(NavNetConfig()).eval()
    T, B = 5, 2
    rgb = torch.randint(0, 255, (T, B, 64, 64, 3), dtype=torch.uint8)
    pg = torch.rand(T, B, 2) * 3
    pa = torch.randint(0, 5, (T, B))
    with torch.no_grad():
        logits, _, _ = net.sequence(rgb, pg, pa, torch.tensor([T, T]))
        h = net.initial_hidden(B)
        for t in range(T):
            o = net.step(rgb[t], pg[t], pa[t], h)
            h = o.hidden
            assert torch.allclose(o.logits, logits[t], atol=1e-4)


@pytest.fixture(scope="module")
def tiny_checkpoint(tmp_path_factory):
    d = tmp_path_factory.mktemp("nav")
    res = subprocess.run([sys.executable, "-m", "app.cli", "train", "nav", "--tiny", "--no-resume",
                          "--work-dir", str(d / "work"), "--out", str(d / "nav.pt")],
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    return d / "nav.pt"


@pytest.mark.slow
def test_tiny_training_loss_falls(tiny_checkpoint):
    import json

    card = json.loads(tiny_checkpoint.with_suffix(".json").read_text())
    bc = [h for h in card["training"]["history"] if h.get("stage") == "bc" and "loss" in h]
    assert len(bc) >= 3 and bc[-1]["loss"] < bc[0]["loss"]
    assert card["training"]["stages"] == ["bc_data", "bc", "dagger1"]
    assert card["training"]["command"].startswith("askhelp train nav")


@pytest.mark.slow
def test_training_resumes_without_redoing_stages(tiny_checkpoint):
    work = tiny_checkpoint.parent / "work"
    res = subprocess.run([sys.executable, "-m", "app.cli", "train", "nav", "--tiny", "--work-dir", str(work),
                          "--out", str(tiny_checkpoint.parent / "again.pt")], capture_output=True, text=True,
                         timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "rollouts" not in res.stdout  # every stage was already done
    a = load_checkpoint(tiny_checkpoint).state_dict()
    b = load_checkpoint(tiny_checkpoint.parent / "again.pt").state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_nav_agent_runs_in_the_runner(tiny_checkpoint, example_scenario):
    from app.runner import RunSpec, run_many

    spec = RunSpec(f"nav:{tiny_checkpoint}", "never")
    a, s = run_many(list(example_scenario.episodes), 2, 0, spec, None)
    b, _ = run_many(list(example_scenario.episodes), 2, 0, spec, None)
    assert s["n_episodes"] == 2 and [r.row() for r in a] == [r.row() for r in b]


def test_bad_checkpoint_is_a_clear_error(tmp_path):
    bad = tmp_path / "x.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="not a readable checkpoint"):
        load_checkpoint(bad)
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        load_checkpoint(tmp_path / "missing.pt")
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--agent", f"nav:{bad}",
                          "--episodes", "1"], capture_output=True, text=True, timeout=120)
    assert res.returncode != 0 and "Traceback" not in res.stderr and "not a readable checkpoint" in res.stderr
