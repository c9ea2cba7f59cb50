"""The interaction policy: the paper's reward, the baseline gates, and a tiny PPO run whose
behaviour depends on the interaction penalty."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
import torch

from policies.gate.network import GatePolicy, certainty
from policies.gate.reward import RewardConfig, interaction_rewards


def test_certainty_is_the_probability_margin():
    p = torch.tensor([[0.5, 0.5], [0.9, 0.1], [0.2, 0.8]])
    assert torch.allclose(certainty(p), torch.tensor([0.0, 0.8, 0.6]))


def test_cumulative_distance_reward_rewards_progress():
    progress = np.array([0.25, 0.25, -0.25, 0.0])
    r = interaction_rewards(progress, np.zeros(4, bool), np.ones(4), False, RewardConfig(lambda_h=0.0))
    weight = np.array([sum(1 / (1 + i * 0.9) for i in range(t + 1)) for t in range(1, 5)])
    assert np.allclose(r, progress * weight)
    assert r[0] > 0 and r[2] < 0 and r[3] == 0  # moving away is punished, standing still earns nothing
    assert r[1] > r[0]  # the same progress is worth more later in the episode
    per_step = interaction_rewards(progress, np.zeros(4, bool), np.ones(4), False,
                                   RewardConfig(lambda_h=0.0, distance_mode="per_step"))
    assert np.allclose(per_step, progress)
    summed = interaction_rewards(progress, np.zeros(4, bool), np.ones(4), False,
                                 RewardConfig(lambda_h=0.0, distance_mode="progress_sum"))
    assert np.allclose(summed, np.cumsum(progress / (1 + np.arange(1, 5) * 0.9)))
    with pytest.raises(ValueError):
        interaction_rewards(progress, np.zeros(4, bool), np.ones(4), False, RewardConfig(distance_mode="nope"))


def test_interaction_penalty_follows_eq4():
    progress = np.zeros(4)
    asked = np.array([False, True, True, False])
    cert = np.array([0.9, 0.2, 0.6, 0.1])
    r = interaction_rewards(progress, asked, cert, False, RewardConfig(lambda_h=0.5))
    # h_t / (h_t + a_t): 0/1, 1/2, 2/3, 2/4
    expected = -np.array([0.0, 0.5 * 0.8 * 0.5, 0.5 * 0.4 * (2 / 3), 0.0])
    assert np.allclose(r, expected)
    assert interaction_rewards(progress, asked, cert, True, RewardConfig(lambda_h=0.5))[-1] == pytest.approx(2.5)


def test_gate_network_outputs():
    g = GatePolicy()
    logits, v = g(torch.zeros(5, 260))
    assert logits.shape == (5, 2) and v.shape == (5,)


def _train(tiny_nav, tmp_path, lam, mode="cumulative"):
    out = tmp_path / f"gate-{lam}.pt"
    res = subprocess.run([sys.executable, "-m", "app.cli", "train", "gate", "--tiny", "--no-resume",
                          "--lambda-h", str(lam), "--nav", str(tiny_nav), "--work-dir", str(tmp_path / f"w{lam}"),
                          "--out", str(out), "--distance-mode", mode], capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    return out, json.loads(out.with_suffix(".json").read_text())


@pytest.mark.slow
def test_higher_penalty_means_less_help(tiny_nav, tmp_path):
    """After a few thousand steps, lambda_h = 0 asks more than a heavy penalty does. (The per-step
    distance reward is used: with the cumulative one, a few thousand steps do not separate them.)"""
    _, free = _train(tiny_nav, tmp_path, 0.0, "per_step")
    _, costly = _train(tiny_nav, tmp_path, 20.0, "per_step")
    tail = lambda card: np.mean([h["interaction_rate"] for h in card["training"]["history"][-3:]])  # noqa: E731
    assert tail(free) > tail(costly) + 0.1, (tail(free), tail(costly))


@pytest.mark.slow
def test_learned_and_baseline_gates_run(tiny_nav, tmp_path, example_scenario):
    from app.runner import RunSpec, run_many

    out, _ = _train(tiny_nav, tmp_path, 0.5)
    eps = list(example_scenario.episodes)
    for gate in (f"learned:{out}", f"learned:{out}:greedy", "entropy:0.9"):
        _, s = run_many(eps, 2, 0, RunSpec(f"nav:{tiny_nav}", gate), None)
        assert s["n_episodes"] == 2 and 0.0 <= s["interaction_rate"] <= 1.0
    # the sampled gate draws from a per-episode seeded stream: the same run twice is identical
    runs = [run_many(eps, 2, 0, RunSpec(f"nav:{tiny_nav}", f"learned:{out}"), None)[0] for _ in range(2)]
    assert [r.row() for r in runs[0]] == [r.row() for r in runs[1]]
    with pytest.raises(ValueError, match="--agent nav"):
        run_many(eps, 1, 0, RunSpec("random", f"learned:{out}"), None)  # the random agent has no features


@pytest.mark.slow
def test_anneal_lr_decays_the_step_size_over_the_run_and_resumes_on_its_schedule(tmp_path):
    """A few PPO iterations with the frozen nav policy: annealed, each iteration's step
    size is lr x (1 - steps done / total_steps); a run stopped and resumed carries on
    the same schedule; without it the step size stays lr."""
    from dataclasses import replace

    from app.sim.config import SimConfig
    from policies.gate.ppo import GatePPOConfig, train_gate
    from policies.resources import CHECKPOINTS

    def cfg(name: str, anneal: bool, total: int) -> GatePPOConfig:
        return replace(GatePPOConfig(), lambda_h=0.5, work_dir=str(tmp_path / name), out=str(tmp_path / f"{name}.pt"),
                       nav_checkpoint=str(CHECKPOINTS / "nav.pt"), total_steps=total, workers=1, num_envs=2,
                       episodes_per_iteration=2, minibatch_size=64, update_epochs=1, lr=1e-3,
                       sim=replace(SimConfig(), max_episode_steps=25), anneal_lr=anneal)

    hist = train_gate(cfg("anneal", True, 200), resume=False)["history"]
    assert len(hist) >= 3
    done = [0] + [h["steps"] for h in hist[:-1]]
    assert [h["lr"] for h in hist] == pytest.approx([1e-3 * (1 - d / 200) for d in done])
    assert all(a > b > 0 for a, b in zip([h["lr"] for h in hist], [h["lr"] for h in hist[1:]]))
    flat = train_gate(cfg("flat", False, 100), resume=False)["history"]
    assert {h["lr"] for h in flat} == {1e-3}
    # Stopped after its first iterations (a shorter budget), then resumed to 200 steps.
    first = train_gate(cfg("resumed", True, 100), resume=False)["history"]
    again = train_gate(cfg("resumed", True, 200), resume=True)["history"]
    assert again[:len(first)] == first
    later = again[len(first):]
    assert later and [h["lr"] for h in later] == pytest.approx(
        [1e-3 * (1 - d / 200) for d in [first[-1]["steps"]] + [h["steps"] for h in later[:-1]]])
