"""Sustained takeovers in the step loop, their release rules, the operator-time metrics,
and a per-handover cost that changes what PPO learns. Real pybullet episodes on the
small example scene, real (tiny) training runs."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from app.episode.lockstep import run_episode
from app.episode.loop import EpisodeRun
from app.measures import metrics
from app.roles.agents import ExpertAgent, build_agent
from app.roles.gates import DecidedGate, RandomGate, StuckGate, build_gate
from app.roles.helpers import ExpertHelper
from app.roles.protocols import Proposal
from app.roles.recent_progress import RecentProgress
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from policies.gate.reward import RewardConfig, interaction_rewards

CFG = SimConfig()


def test_takeover_specs_round_trip_and_bad_ones_are_refused():
    for spec in ("per-step", "sustained", "sustained:min=3", "sustained:min=2,after=8,match=3"):
        assert TakeoverConfig.parse(spec).spec() == spec
    for bad in ("weekly", "sustained:min=0", "sustained:after=x", "sustained:hold=3", "per-step:min=3"):
        with pytest.raises(ValueError):
            TakeoverConfig.parse(bad)


def _play(example_scenario, gate, takeover, agent=None, keep=True):
    ep = example_scenario.episodes[0]
    env = PointNavEnv([ep], CFG)
    try:
        return run_episode(env, ep, 7, agent or ExpertAgent(CFG), gate, ExpertHelper(CFG), keep_trajectory=keep,
                           takeover=TakeoverConfig.parse(takeover))
    finally:
        env.close()


def _takeovers(record) -> list[int]:
    """Lengths of the runs of helper steps in the trajectory."""
    runs, n = [], 0
    for s in record.trajectory:
        if s.actor == "human":
            n += 1
        elif n:
            runs.append(n)
            n = 0
    return runs + ([n] if n else [])


def test_match_rule_hands_back_once_the_robot_agrees(example_scenario):
    """The expert as the agent always proposes what the expert helper does: with
    ``match=3`` every takeover ends after exactly 3 steps, and ``always`` asks again at once."""
    rec = _play(example_scenario, DecidedGate("always", True), "sustained:match=3")
    lengths = _takeovers(rec)
    assert lengths and all(n == 3 for n in lengths[:-1]) and lengths[-1] <= 3
    actors = [s.actor for s in rec.trajectory]
    assert actors[:5] == ["human", "human", "human", "agent", "human"]
    assert rec.help_requests == len(lengths)
    assert rec.released_by_helper + rec.released_by_end == rec.help_requests and rec.released_by_gate == 0


def test_after_and_min_bound_every_takeover(example_scenario):
    rec = _play(example_scenario, RandomGate(0.3), "sustained:min=2,after=4")
    lengths = _takeovers(rec)
    assert lengths and all(2 <= n <= 4 for n in lengths[:-1]) and lengths[-1] <= 4
    assert rec.released_by_gate + rec.released_by_helper + rec.released_by_end == rec.help_requests
    assert rec.mean_takeover_length == pytest.approx(rec.human_steps / rec.help_requests)
    assert rec.operator_seconds == pytest.approx(metrics.operator_seconds(rec.help_requests, rec.human_steps))


def test_per_step_mode_is_the_papers(example_scenario):
    """The default: every step decided anew, a handover per run of asked steps, each
    ended by the gate (or the episode); the same record as before takeovers existed."""
    rec = _play(example_scenario, RandomGate(0.3), "per-step")
    lengths = _takeovers(rec)
    assert rec.help_requests == len(lengths) and rec.takeover == "per-step"
    assert rec.released_by_gate + rec.released_by_end == rec.help_requests and rec.released_by_helper == 0


class _Counting:
    """A real agent, counting its proposals (a recurrent policy must not propose twice)."""

    def __init__(self, inner) -> None:
        self.inner, self.name, self.calls = inner, inner.name, 0

    def reset(self, episode, seed):
        self.inner.reset(episode, seed)

    def propose(self, observation, ctx):
        self.calls += 1
        return self.inner.propose(observation, ctx)

    def observe(self, action, by_helper):
        self.inner.observe(action, by_helper)


def test_hand_back_keeps_the_proposal_and_gives_the_robot_the_step(example_scenario):
    ep = example_scenario.episodes[0]
    env = PointNavEnv([ep], CFG)
    agent = _Counting(ExpertAgent(CFG))
    helper = ExpertHelper(CFG)
    helper.reset(ep, 1)
    run = EpisodeRun(env, ep, 1, agent, DecidedGate("always", True), helper_name="human",
                     takeover=TakeoverConfig.parse("sustained:min=2"), scripted_helper=False)
    try:
        assert run.decide().help_requested
        assert run.hand_back() == "a takeover lasts at least 2 steps"
        for _ in range(2):
            run.execute(helper.act(run.observation, run.context()))
        assert run.decide().help_requested and agent.calls == 3
        assert run.hand_back() is None and run.last_released_by == "helper"
        assert not run.decide().help_requested and agent.calls == 3  # the same proposal, now the robot's
        step = run.execute(None)
        assert step.actor == "agent" and run.record.released_by_helper == 1
        assert run.hand_back() is not None  # the gate asked again: a new takeover, under its minimum
    finally:
        env.close()
    per_step = EpisodeRun(PointNavEnv([ep], CFG), ep, 1, ExpertAgent(CFG), DecidedGate("always", True))
    assert "step by step" in per_step.hand_back()
    per_step.env.close()


def test_stuck_gate_reads_the_sensed_progress():
    recent = RecentProgress()
    recent.start(np.array([5.0, 0.0], dtype=np.float32))
    gate = StuckGate(window=4)
    proposal = Proposal(Action.MOVE_FORWARD)

    class Ctx:
        pass

    ctx = Ctx()
    ctx.recent = recent
    for _ in range(4):  # forward moves that get nowhere: bumps, no progress
        recent.update(np.array([5.0, 0.0], dtype=np.float32), Action.MOVE_FORWARD)
    assert gate.ask({}, proposal, ctx)
    assert recent.recent_bumps(4) == 4 and recent.steps_since_best == 4
    for d in (4.7, 4.4, 4.1, 3.8):  # 0.3 m a step: progress
        recent.update(np.array([d, 0.0], dtype=np.float32), Action.MOVE_FORWARD)
    assert not gate.ask({}, proposal, ctx) and recent.recent_bumps(4) == 0
    assert build_gate("stuck:12:0.5", CFG).name == "stuck:12:0.5"


def test_entropy_hysteresis_asks_high_and_releases_low():
    gate = build_gate("entropy:1.0:0.5", CFG)
    flat = Proposal(Action.STOP, action_probs=np.full(4, 0.25))  # ln 4 = 1.39 nats
    sure = Proposal(Action.STOP, action_probs=np.array([0.97, 0.01, 0.01, 0.01]))  # 0.17 nats
    middle = Proposal(Action.STOP, action_probs=np.array([0.6, 0.2, 0.1, 0.1]))  # 1.09 nats
    assert gate.ask({}, flat, None) and not gate.ask({}, sure, None)
    assert gate.release({}, sure, None) and not gate.release({}, middle, None)
    with pytest.raises(ValueError):
        build_gate("entropy:0.5:0.9", CFG)


def test_runner_columns_and_summary_carry_the_operator_figures(example_scenario, tmp_path):
    spec = RunSpec("expert", "random:0.2", CFG, TakeoverConfig.parse("sustained:min=2,after=6"))
    records, summary = run_many(example_scenario.episodes, 4, 0, spec, tmp_path)
    header = (tmp_path / "episodes.csv").read_text().splitlines()[0].split(",")
    for col in ("takeover", "mean_takeover_length", "released_by_gate", "released_by_helper", "released_by_end",
                "operator_seconds"):
        assert col in header
    assert summary["takeover"] == "sustained:min=2,after=6"
    assert summary["handovers_per_episode"] == pytest.approx(np.mean([r.help_requests for r in records]))
    assert summary["operator_seconds_per_episode"] == pytest.approx(np.mean([r.operator_seconds for r in records]))
    again = run_many(example_scenario.episodes, 4, 0, spec, None)[1]
    assert {k: v for k, v in again.items()} == summary  # the same seed, the same takeovers


def test_per_handover_cost_is_charged_when_a_takeover_opens():
    asked = np.array([False, True, True, False, True, False])
    base = interaction_rewards(np.zeros(6), asked, np.ones(6), False, RewardConfig(lambda_h=0.0))
    costly = interaction_rewards(np.zeros(6), asked, np.ones(6), False, RewardConfig(lambda_h=0.0, lambda_s=2.0))
    assert np.allclose(costly - base, [0, -2, 0, 0, -2, 0])


def _train(tiny_nav, tmp_path, lambda_s: float) -> dict:
    out = tmp_path / f"gate-ls{lambda_s}.pt"
    res = subprocess.run([sys.executable, "-m", "app.cli", "train", "gate", "--tiny", "--no-resume",
                          "--lambda-h", "0", "--lambda-s", str(lambda_s), "--takeover", "sustained:min=2",
                          "--read-recent", "--distance-mode", "per_step", "--nav", str(tiny_nav),
                          "--work-dir", str(tmp_path / f"w{lambda_s}"), "--out", str(out)],
                         capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads(out.with_suffix(".json").read_text())


@pytest.mark.slow
def test_handover_cost_means_fewer_handovers(tiny_nav, tmp_path):
    """A few thousand PPO steps under sustained takeovers: a heavy per-handover cost
    makes the gate open takeovers far less readily (handovers per step the robot drove)
    than no cost does, and the gate it makes loads with its memory inputs. (Handovers
    per episode would mix in the episodes' lengths, which the two gates change too.)"""
    free = _train(tiny_nav, tmp_path, 0.0)
    costly = _train(tiny_nav, tmp_path, 20.0)
    tail = lambda card: np.mean([h["open_rate"] for h in card["training"]["history"][-2:]])  # noqa: E731
    assert tail(free) > 1.5 * tail(costly), (tail(free), tail(costly))
    assert costly["training"]["config"]["takeover"] == "sustained:min=2"
    agent = build_agent(f"nav:{tiny_nav}", replace(CFG, max_episode_steps=60))
    gate = build_gate(f"learned:{tmp_path / 'gate-ls20.0.pt'}", CFG)
    assert gate.policy.cfg.takeover and gate.policy.cfg.recent
    assert agent.name.startswith("nav")


# -- the console: hand-back key, gamepad and button, in the real browser -------------------------

@pytest.mark.slow
@pytest.mark.browser
def test_console_hand_back_from_keyboard_gamepad_and_button(tmp_path):
    import csv
    import io

    from tests.console_harness import FAKE_GAMEPAD, browser, console

    with console(tmp_path, gate="always", episodes=1, step_rate=10,
                 extra=["--takeover", "sustained:min=2"]) as c, browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.add_init_script(FAKE_GAMEPAD)
        page.goto(c.url + "/")
        page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        # outside a takeover the key is ignored, with a message
        page.keyboard.press("KeyR")
        page.wait_for_function("document.querySelector('#askhelp-note').textContent.includes('no takeover to hand back')")
        c.post("/api/session/start")

        def hand_back_with(press) -> dict:
            st = c.wait_for(lambda s: s.get("help_requested") and s["takeover"]["open"], what="a takeover")
            page.wait_for_function("window.askhelpState.takeover && window.askhelpState.takeover.open")
            assert "R hands back" in page.inner_text("#askhelp-mode")
            for _ in range(2):  # the takeover's minimum
                n = c.state()["steps"]
                page.keyboard.press("ArrowLeft")
                c.wait_for(lambda s, n=n: s["steps"] > n, what="an operator step")
            before = c.state()
            press()
            after = c.wait_for(lambda s, n=before["steps"]: s["steps"] > n, what="the robot's step")
            assert after["takeover"]["last_released_by"] == "operator"
            return st

        hand_back_with(lambda: page.keyboard.press("KeyR"))
        hand_back_with(lambda: (page.evaluate("window.__pad.buttons[1] = {pressed: true, value: 1}"),
                                page.wait_for_timeout(120),
                                page.evaluate("window.__pad.buttons[1] = {pressed: false, value: 0}")))
        hand_back_with(lambda: page.click("#askhelp-handback"))
        page.wait_for_function("document.querySelector('#askhelp-mode').textContent.includes('ended by the operator')"
                               " || window.askhelpState.help_requested")
        # the API refuses a hand-back under the minimum, and the REST route works too
        st = c.wait_for(lambda s: s.get("help_requested") and s["takeover"]["open"], what="a takeover")
        r = c.post("/api/hand-back")
        assert r.status_code == 409 and "at least 2 steps" in r.json()["detail"]
        c.post("/api/session/skip")  # recorded as skipped: a row with what was done
        c.wait_for(lambda s: s["status"] == "finished", what="the session's end")
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/episodes.csv").text)))
        assert rows and rows[0]["takeover"] == "sustained:min=2"
        assert int(rows[0]["released_by_helper"]) >= 3
        assert float(rows[0]["operator_seconds"]) > 0 and float(rows[0]["mean_takeover_length"]) >= 2
        assert st["takeover"]["mode"] == "sustained:min=2"
        # the same takeover columns from the page's download link and from askhelp export
        href = page.eval_on_selector("a[href*='episodes.csv']", "a => a.getAttribute('href')")
        page_rows = list(csv.DictReader(io.StringIO(c.http.get(href).text)))
        out = c.db.parent / "export.csv"
        res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(c.db), "--out", str(out)],
                             check=False, capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stderr
        with out.open(newline="") as f:
            exported = list(csv.DictReader(f))
        takeover_cols = ["takeover", "help_requests", "mean_takeover_length", "released_by_gate",
                         "released_by_helper", "released_by_end", "operator_seconds"]
        for other in (page_rows, exported):
            assert [{k: r[k] for k in takeover_cols} for r in other] == [{k: r[k] for k in takeover_cols} for r in rows]
        # the operator-time model, fitted to this operator's recording
        res = subprocess.run([sys.executable, "-m", "app.cli", "operator-model", "--db", str(c.db)],
                             capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stderr
        fit = json.loads(res.stdout)
        assert fit["requests"] >= 3 and fit["action_intervals"] >= 3
        assert 0 < fit["t_switch_s"] < 60 and 0 < fit["t_action_s"] < 10


def test_the_stop_check_asks_for_a_stop_short_of_the_goal_and_holds_the_takeover_through_it(example_scenario):
    from app.roles.gates import StopCheck

    gate = build_gate("never+stop-check", CFG)
    assert isinstance(gate, StopCheck) and gate.name == "never+stop-check" and gate.decision is False  # read through
    ctx = type("Ctx", (), {"config": CFG})()
    near, short = {"pointgoal_with_gps_compass": np.array([0.2, 0.1])}, {"pointgoal_with_gps_compass": np.array([0.3, 0.1])}
    stop, forward = Proposal(Action.STOP), Proposal(Action.MOVE_FORWARD)
    assert gate.ask(short, stop, ctx) and not gate.ask(near, stop, ctx) and not gate.ask(short, forward, ctx)
    assert not gate.release(short, stop, ctx) and gate.release(near, stop, ctx)  # "never" hands back, unless short
    with pytest.raises(ValueError):
        build_gate("nope+stop-check", CFG)
    # The random agent stops anywhere; checked, every STOP it executes is within the radius,
    # so each episode succeeds or runs out of steps, and the helper drove the short ones.
    cfg = replace(CFG, max_episode_steps=150)
    eps = list(example_scenario.episodes)
    for takeover in ("per-step", "sustained:min=4"):
        plain, _ = run_many(eps, 6, 0, RunSpec("random", "never", cfg, TakeoverConfig.parse(takeover)), None)
        assert any(r.called_stop and not r.success for r in plain)  # what the check is for
        checked, s = run_many(eps, 6, 0, RunSpec("random", "never+stop-check", cfg, TakeoverConfig.parse(takeover)),
                              None)
        assert s["gate"] == "never+stop-check"
        assert all(r.success or not r.called_stop for r in checked) and sum(r.human_steps for r in checked) > 0


def test_a_gate_trained_under_takeovers_honours_a_greedy_release_threshold():
    """Greedy, such a gate hands back once P(ask) <= its ask threshold, unless ``release=Q``
    sets its own (it was parsed and named, and once silently ignored). With Q = 0 the gate
    never hands back, so each takeover runs to the episode's end."""
    from app.scenarios.bundled import split_episodes

    sim = replace(CFG, max_episode_steps=60)
    results = {}
    for knobs in (":ask=0.3", ":ask=0.3:release=0"):
        gate = f"learned:gate-ho-lh1.pt:greedy{knobs}"
        assert build_gate(gate, sim).name.endswith(knobs)
        spec = RunSpec("nav:nav.pt", gate, sim, TakeoverConfig.parse("sustained:min=2"))
        results[knobs] = run_many(split_episodes("val"), 3, 0, spec, None)[1]
    own, held = results[":ask=0.3"], results[":ask=0.3:release=0"]
    assert own["released_by"]["gate"] > 0
    assert held["released_by"]["gate"] == 0 and held["released_by"]["end"] == held["handovers_per_episode"] * 3 > 0
