"""The explorer: a helper that knows only what the robot sensed, and settles in first."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from app.episode.lockstep import run_episode
from app.roles.agents import build_agent
from app.roles.explorer import ExplorerHelper, look_presses
from app.roles.gates import build_gate
from app.roles.helpers import ExpertHelper, SlippingHelper, build_helper
from app.scenarios.bundled import pooled_episodes, split_path
from app.sensing.mapper import DEPTH_H, DEPTH_W
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv

CFG = SimConfig()


class Recorder:
    """Wraps an explorer and keeps what it was given at each step, so the steps can be
    replayed into a fresh explorer that has no scene at all."""

    def __init__(self, helper: ExplorerHelper) -> None:
        self.helper, self.name = helper, helper.name
        self.calls: list[tuple] = []

    def reset(self, episode, seed):
        self.helper.reset(episode, seed)

    def observe(self, observation, ctx):
        row = np.asarray(ctx.depth_camera(DEPTH_W, DEPTH_H))
        self.calls.append(("observe", dict(observation), ctx, row))
        self.helper.observe(observation, ctx)

    def act(self, observation, ctx):
        action = self.helper.act(observation, ctx)
        self.calls.append(("act", dict(observation), ctx, action))
        return action


def _play(helper, gate: str = "always", index: int = 0):
    ep = pooled_episodes(split_path("train"))[index]
    env = PointNavEnv([ep], CFG)
    try:
        return ep, run_episode(env, ep, 0, build_agent("nav", CFG), build_gate(gate, CFG), helper)
    finally:
        env.close()


def test_its_actions_follow_from_the_robots_sensing_alone():
    """Replayed from the depth rows and odometry alone, into an explorer whose episode
    holds no scene, the same actions come out: nothing else decided them."""
    rec = Recorder(ExplorerHelper(CFG))
    ep, record = _play(rec)
    assert record.success
    acts = [c for c in rec.calls if c[0] == "act"]
    assert len(acts) == record.steps and len(rec.calls) == 2 * record.steps
    fresh = ExplorerHelper(CFG)
    blind = replace(ep, scene=None, goal=(float("nan"), float("nan")))  # nothing of the building left
    fresh.reset(blind, 0)
    replayed = []
    for kind, obs, ctx, payload in rec.calls:
        ctx = replace(ctx, episode=blind, depth_camera=(lambda w, h, row=payload: row) if kind == "observe" else None)
        if kind == "observe":
            fresh.observe(obs, ctx)
        else:
            replayed.append((fresh.act(obs, ctx), payload))
    assert all(a == b for a, b in replayed)
    assert fresh.map.counts()["wall"] > 0 and len(fresh.map.trail) == record.steps


def test_it_looks_around_at_its_first_handover_only_by_default():
    presses = look_presses(10.0)
    assert presses == 13  # (10 s - T_switch 3.1 s) / T_action 0.53 s
    rec = Recorder(ExplorerHelper(CFG))
    _, record = _play(rec)
    acts = [c[3] for c in rec.calls if c[0] == "act"]
    assert acts[:presses] == [Action.TURN_LEFT] * presses
    assert record.help_requests == 1  # the always-gate: one handover, so one look
    # later handovers of the same episode settle for resettle (T_switch by default: no look)
    helper = ExplorerHelper(CFG, resettle_s=3.1 + 2 * 0.53)
    assert (helper.first_look, helper.later_look) == (13, 2)


def test_without_settling_it_drives_at_once_and_reaches_goals_it_has_never_seen():
    wins = 0
    for index in range(4):
        helper = ExplorerHelper(CFG, settle_s=0.0)
        assert helper.first_look == 0
        _, record = _play(helper, index=index)
        wins += record.success
    assert wins >= 3


@pytest.mark.slow
def test_the_explorer_spends_more_steps_than_the_expert_who_knows_the_building():
    steps = {}
    for name in ("expert", "explorer"):
        total = 0
        for index in range(3):
            _, record = _play(build_helper(name, CFG), index=index)
            total += record.steps
        steps[name] = total
    assert steps["explorer"] > steps["expert"]


def test_helper_specs():
    assert isinstance(build_helper("expert", CFG), ExpertHelper)
    assert isinstance(build_helper("expert:wrong=0.2", CFG), SlippingHelper)
    e = build_helper("explorer", CFG)
    assert isinstance(e, ExplorerHelper) and e.name == "explorer" and e.slips.wrong == 0.0
    e = build_helper("explorer:settle=5,wrong=0.2", CFG)
    assert e.name == "explorer:settle=5,wrong=0.2" and (e.first_look, e.later_look, e.slips.wrong) == (4, 0, 0.2)
    assert build_helper("explorer:wrong=0.1:resettle=4", CFG).later_look == 2
    for bad in ("explorer:look=3", "explorer:settle=x", "explorer:settle=-1", "explorer:wrong=2",
                "expert:settle=3", "explorer:settle=3,settle=4", "oracle", "explorer:settle=inf"):
        with pytest.raises(ValueError):
            build_helper(bad, CFG)


def test_askhelp_run_plays_with_the_explorer_and_names_it(tmp_path):
    import json
    import subprocess
    import sys

    from tests.console_harness import REPO

    out = tmp_path / "run"
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "train", "--episodes", "2", "--agent",
                          "expert", "--gate", "random:0.3", "--helper", "explorer:settle=5", "--out", str(out)],
                         capture_output=True, text=True, timeout=300, cwd=REPO)
    assert res.returncode == 0, res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_episodes"] == 2 and summary["helper"] == "explorer:settle=5"
    bad = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "train", "--episodes", "1",
                          "--helper", "explorer:look=3", "--out", str(tmp_path / "bad")],
                         capture_output=True, text=True, timeout=120, cwd=REPO)
    assert bad.returncode == 2 and "explorer options settle=NUMBER" in bad.stderr
