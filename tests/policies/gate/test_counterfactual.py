"""The counterfactual gate: its labels against direct rollouts, its threshold rules
against hand-worked examples, and the gate itself in the step loop."""

from __future__ import annotations

import numpy as np
import pytest

from app.episode.lockstep import run_episode
from app.roles.agents import build_agent
from app.roles.helpers import ExpertHelper
from app.scenarios.loader import load_scenario
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from policies.gate.conformal import budget_threshold, crc_threshold, monotone_losses
from policies.gate.counterfactual_labels import LabelConfig, label_episode, load_labels, operator_cost, sample_steps
from policies.nav.agent import build_nav_agent
from tests.conftest import EXAMPLE

CFG = SimConfig(max_episode_steps=120)
"""A short step limit: the tiny scene's episodes are decided well within it, and the
futures stay cheap."""


class AskBetween:
    """Asks at exactly the steps [first, first + k): help given "now" at step ``first``
    in an ordinary episode, the direct rollout a label claims to have played. It also
    keeps the proposal the agent made at each step."""

    name = "ask-between"

    def __init__(self, first: int, k: int) -> None:
        self.first, self.k = first, k
        self.proposals: dict[int, object] = {}

    def reset(self, episode, seed) -> None:
        self.proposals = {}

    def ask(self, observation, proposal, ctx) -> bool:
        self.proposals[ctx.step] = (observation, proposal, ctx.recent.features())  # recent: live, so copied
        return self.first <= ctx.step < self.first + self.k


def _direct(episode, seed: int, first: int, k: int):
    env = PointNavEnv([episode], CFG)
    gate = AskBetween(first, k)
    try:
        rec = run_episode(env, episode, seed, build_nav_agent("nav.pt", CFG), gate, ExpertHelper(CFG))
    finally:
        env.close()
    return rec, gate


@pytest.fixture(scope="module")
def labelled(example_scenario):
    cfg = LabelConfig(help_steps=3, stride=7, nav="nav.pt")
    episode = example_scenario.episodes[1]
    return episode, cfg, label_episode(episode, 11, cfg, CFG)


def test_a_counterfactual_label_is_what_a_direct_rollout_gives(labelled):
    episode, cfg, out = labelled
    main = np.nonzero(out["handback"] == 0)[0]
    assert len(main) >= 2
    alone, _ = _direct(episode, 11, first=10 ** 6, k=0)  # never asks: the robot alone from the start
    assert out["episode_length"][0] == alone.steps
    assert out["autonomous_success"][0] == int(alone.success)
    for row in main[:3]:  # each sampled state: both futures against replays from the episode's start
        t = int(out["step"][row])
        assert out["alone"][row] == int(alone.success)
        helped, gate = _direct(episode, 11, first=t, k=cfg.help_steps)
        assert out["helped"][row] == int(helped.success), f"state at step {t}"
        assert out["help_actions"][row] == helped.human_steps
        assert out["remaining_helped"][row] == helped.steps - t
        obs, proposal, recent = gate.proposals[t]  # the gate's inputs there are the episode's own
        np.testing.assert_allclose(out["visual"][row], proposal.features, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(out["nav_hidden"][row], proposal.extras["hidden"], rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(out["pointgoal"][row], obs["pointgoal_with_gps_compass"])
        np.testing.assert_allclose(out["recent"][row], recent, rtol=1e-6)
        back = t + cfg.help_steps
        if back < helped.steps:  # the hand-back sample: the state where the robot drives again
            hb = [r for r in range(len(out["step"])) if out["handback"][r] == 1 and out["step"][r] == back]
            assert len(hb) == 1
            assert out["alone"][hb[0]] == int(helped.success) and out["helped"][hb[0]] == -1
            _, proposal, recent = gate.proposals[back]
            np.testing.assert_allclose(out["visual"][hb[0]], proposal.features, rtol=1e-5, atol=1e-6)
            np.testing.assert_allclose(out["recent"][hb[0]], recent, rtol=1e-6)


def test_states_are_sampled_from_a_seeded_offset():
    steps = sample_steps(100, 30, seed=5)
    assert steps == sample_steps(100, 30, seed=5)
    assert all(b - a == 30 for a, b in zip(steps, steps[1:])) and 0 <= steps[0] < 30
    assert operator_cost(np.array([0, 8])).tolist() == [0.0, pytest.approx(3.1 + 8 * 0.53)]


def test_labels_resume_from_their_shards(tmp_path, example_scenario):
    from policies.gate.counterfactual_labels import collect

    cfg = LabelConfig(help_steps=2, stride=40, nav="nav.pt")
    plan = [(example_scenario.episodes[2], 3)]
    first = collect(plan, cfg, tmp_path, workers=1, sim=CFG)
    assert first["collected_now"] == 1
    again = collect(plan, cfg, tmp_path, workers=1, sim=CFG)
    assert again["collected_now"] == 0 and again["collection_sessions"] == 1
    data = load_labels(tmp_path, plan)
    assert data["episode_index"].tolist() == [0] * len(data["alone"])
    with pytest.raises(ValueError, match="other settings"):
        collect(plan, LabelConfig(help_steps=3, stride=40, nav="nav.pt"), tmp_path, workers=1, sim=CFG)


# -- the thresholds -----------------------------------------------------------------------------

def test_conformal_risk_control_by_hand():
    # 9 episodes at thresholds 0 < 1 < 2 (more help to the left). Success per episode:
    s = np.array([[1, 1, 1]] * 6 + [[1, 1, 0]] * 2 + [[1, 0, 1]])  # the last breaks monotonicity
    # envelope of the losses: [0,0,0]x6, [0,0,1]x2, [0,1,1] -> risks 0, 1/9, 3/9
    assert monotone_losses(1 - s)[-1].tolist() == [0, 1, 1]
    # bound = 9/10 * risk + 1/10: 0.1, 0.2, 0.4
    tau, figs = crc_threshold([0, 1, 2], s, target=0.80)  # alpha 0.2: thresholds 0 and 1 qualify
    assert tau == 1 and figs["bound"] == pytest.approx([0.1, 0.2, 0.4])
    assert crc_threshold([0, 1, 2], s, target=0.85)[0] == 0
    assert crc_threshold([0, 1, 2], s, target=0.95)[0] is None  # 1/(n+1) alone exceeds alpha
    with pytest.raises(ValueError, match="ascending"):
        crc_threshold([1, 0, 2], s, 0.8)


def test_conformal_risk_control_holds_its_promise_on_exchangeable_draws():
    """Simulated episodes whose success falls with the threshold: over many calibration
    draws, success at the chosen threshold on fresh episodes averages at least the target."""
    rng = np.random.default_rng(0)
    taus = np.linspace(0, 1, 11)
    def draw(n):  # an episode's difficulty d: it succeeds at every threshold below 1 - d
        d = rng.beta(2, 5, size=n)
        return (taus[None, :] < (1 - d)[:, None]).astype(int)
    reached = []
    for _ in range(300):
        tau, _ = crc_threshold(taus, draw(100), target=0.8)
        fresh = draw(200)
        reached.append(fresh[:, list(taus).index(tau)].mean())
    assert np.mean(reached) >= 0.8


def test_budget_rule_takes_the_most_help_within_budget():
    secs = np.array([[60.0, 30.0, 6.0], [30.0, 12.0, 0.0]])  # per-100 minutes: 75, 35, 5
    assert budget_threshold([0, 1, 2], secs, 40)[0] == 1
    assert budget_threshold([0, 1, 2], secs, 80)[0] == 0
    assert budget_threshold([0, 1, 2], secs, 4)[0] is None


def test_gate_refuses_an_agent_without_features(tmp_path):
    from policies.gate.counterfactual_gate import CounterfactualGate
    from policies.gate.risk_model import RiskNet, save_risk

    path = tmp_path / "risk.pt"
    save_risk(RiskNet(), path, {}, {})
    gate = CounterfactualGate(path, ask_above=0.0)
    ep = load_scenario(EXAMPLE).episodes[0]
    env = PointNavEnv([ep], CFG)
    try:
        with pytest.raises(ValueError, match="--agent nav"):
            run_episode(env, ep, 0, build_agent("expert", CFG), gate, ExpertHelper(CFG))
        rec = run_episode(env, ep, 0, build_nav_agent("nav.pt", CFG), gate, ExpertHelper(CFG))
        assert rec.steps > 0
    finally:
        env.close()


def test_a_slipping_helper_presses_wrong_driving_keys_at_its_rate(example_scenario):
    from app.roles.helpers import ExpertHelper, SlippingHelper, build_helper
    from app.roles.protocols import StepContext
    from app.sim.config import Action

    ep = example_scenario.episodes[0]
    right, slip = ExpertHelper(CFG), build_helper("expert:wrong=0.2", CFG)
    assert isinstance(slip, SlippingHelper) and slip.name == "expert:wrong=0.2"
    wrong = 0
    for seed in range(40):
        right.reset(ep, seed)
        slip.reset(ep, seed)
        for k in range(10):
            ctx = StepContext(ep, CFG, k, (ep.start[0], ep.start[1] + 0.01 * k), 0.3 * k)
            a, b = right.act({}, ctx), slip.act({}, ctx)
            assert b != Action.STOP or a == Action.STOP and b == a
            wrong += a != b
    assert 40 <= wrong <= 120  # 400 presses at 0.2: 80 expected
    slip.reset(ep, 3)
    first = [slip.act({}, StepContext(ep, CFG, k, ep.start, 0.0)) for k in range(20)]
    slip.reset(ep, 3)
    assert first == [slip.act({}, StepContext(ep, CFG, k, ep.start, 0.0)) for k in range(20)]
    for bad in ("expert:wrong=2", "expert:often=0.2", "person", "expert:wrong=x"):
        with pytest.raises(ValueError):
            build_helper(bad, CFG)


@pytest.mark.slow
def test_calibration_sets_the_gates_threshold_and_belongs_to_its_checkpoint(tmp_path):
    """Deploy's calibration scenes through the grid, then calibrated:T and budget:M read
    the file: each gets a threshold the CRC and budget rules give on the recorded figures,
    and a retrained checkpoint is refused the old calibration."""
    import json

    from app.experiments.calibration import calibrate
    from app.roles.gates import build_gate
    from policies.gate.counterfactual_gate import calibration_path
    from policies.gate.counterfactual_labels import deploy_halves
    from policies.gate.risk_model import RiskNet, save_risk

    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    ckpt = tmp_path / "cf.pt"
    save_risk(RiskNet(), ckpt, {}, {"nav": "nav.pt"})
    grid = (-1.0, 0.0, 1.0)  # ask everywhere, where help is predicted to help, nowhere
    cal = calibrate(ckpt, "nav.pt", tmp_path / "runs", grid, episodes=3, seed=0, workers=1,
                    config=SimConfig(max_episode_steps=40))
    assert cal["thresholds"] == list(grid) and len(cal["success"]) == 3 and cal["split"] == "deploy"
    labelled = {ep.scenario for ep in deploy_halves()[0]}
    assert cal["scenes"] and set(cal["scenes"]).isdisjoint(labelled)  # never the scenes the model learned from
    secs = np.asarray(cal["operator_seconds"])
    assert secs[:, 0].min() > 0 and secs[:, 2].max() == 0  # asking everywhere costs; asking nowhere is free
    data = json.loads(calibration_path(ckpt).read_text())
    assert data["checkpoint_sha1"] and data["episode_ids"] == cal["episode_ids"]
    budget = 100 * secs[:, 1].mean() / 60 + 0.01
    want, _ = budget_threshold(grid, secs, budget)
    assert build_gate(f"budget:{budget}:{ckpt}", CFG).ask_above == want
    s = np.asarray(cal["success"])
    target = 0.5
    want, _ = crc_threshold(grid, s, target)
    if want is None:
        with pytest.raises(ValueError, match="cannot be certified"):
            build_gate(f"calibrated:{target}:{ckpt}", CFG)
    else:
        assert build_gate(f"calibrated:{target}:{ckpt}", CFG).ask_above == want
    save_risk(RiskNet(), ckpt, {"retrained": True}, {})  # other weights: the calibration is not theirs
    with pytest.raises(ValueError, match="SHA-1 differs"):
        build_gate(f"budget:{budget}:{ckpt}", CFG)


def test_table3_pairs_every_family_with_random_takeovers_driving_the_same_nav_policy():
    """A better nav policy must never be credited to the gate: each family's control is
    the random-takeover family whose runs drive with the family's own nav policy."""
    from app.experiments.table3 import TABLE3_FAMILIES, points

    pts = points(TABLE3_FAMILIES)
    agents = {}
    for p in pts:
        agents.setdefault(p.family, set()).add(p.agent)
    assert all(len(a) == 1 for a in agents.values())
    families = set(agents)
    for p in pts:
        assert p.control in families, p
        assert agents[p.control] == agents[p.family], (p.family, p.control)
        assert p.control.startswith("random"), p.control
    cf = [p for p in pts if p.family.startswith("counterfactual")]
    from app.experiments.calibration import THRESHOLDS

    assert [p.knob for p in cf] == list(THRESHOLDS)  # the test sweep is the calibration grid
    randoms = [p for p in pts if p.family == cf[0].control]
    assert randoms and all(p.draws == 3 and p.takeover == "sustained:min=8,after=8" for p in randoms)


def test_table3_reads_each_family_by_the_frontier_rule_with_paired_intervals():
    """Two synthetic families on the same 40 episodes: the table's reading equals
    time_to_reach on the figures as they are, and the ratio's interval equals re-reading
    the same resampled episodes by hand."""
    import math

    from app.experiments.table3 import _readings
    from app.measures.intervals import Episodes, percentile_interval, resample_indices, time_to_reach

    rng = np.random.default_rng(3)
    keys = tuple((f"e/{i}", i) for i in range(40))

    def run(p_success, secs):
        vals = {"success": (rng.random(40) < p_success).astype(float), "operator_seconds": rng.exponential(secs, 40)}
        vals.update({m: np.zeros(40) for m in ("spl", "interaction_rate", "help_requests", "human_steps")})
        return Episodes(keys, vals)

    runs = {"a1": run(0.8, 10), "a2": run(0.97, 30), "r1": run(0.7, 15), "r2": run(0.95, 50)}
    rows = [{"family": "gate", "name": "a1"}, {"family": "gate", "name": "a2"},
            {"family": "random", "name": "r1"}, {"family": "random", "name": "r2"}]
    out = _readings(rows, {k: [v] for k, v in runs.items()}, {"gate": "random", "random": "random"})

    def curve(names, idx):
        return [(100 * runs[n]["operator_seconds"][idx].mean() / 60, runs[n]["success"][idx].mean()) for n in names]

    every = np.arange(40)
    want = time_to_reach(curve(["a1", "a2"], every), 0.90)
    assert out["gate"]["operator_minutes_to_target"] == pytest.approx(want)
    ratios = []
    for idx in resample_indices(40):
        a, r = time_to_reach(curve(["a1", "a2"], idx), 0.9), time_to_reach(curve(["r1", "r2"], idx), 0.9)
        ratios.append(math.inf if a is None and r is not None else (0.0 if r is None and a is not None else
                                                                    (a / r if a is not None else math.nan)))
    ratios = np.array(ratios)
    lo, hi = percentile_interval(ratios[~np.isnan(ratios)])
    assert (out["gate"]["ratio_to_control_lo"], out["gate"]["ratio_to_control_hi"]) == pytest.approx((lo, hi))


def test_table3_cached_only_runs_nothing_not_even_the_robustness_runs(tmp_path):
    """``askhelp table3 --cached-only`` reads what is there: a family whose clean run
    reaches 0.90 but whose slipping-helper run was never made is named missing, and no
    run (no look at the split) is made for it."""
    from app.experiments.table3 import build_table3

    first = build_table3("val", episodes=1, seed=0, workers=1, out=tmp_path, families=("default",),
                         robustness=False)
    assert [r["name"] for r in first["rows"]] == ["default"]
    assert first["rows"][0]["success"] == 1.0  # the precondition: the 0.90 point exists, so a slip run is wanted
    again = build_table3("val", episodes=1, seed=0, workers=1, out=tmp_path, families=("default",),
                         cached_only=True)
    assert again["robustness"] == [] and again["missing_runs"] == ["default-slip"]
    assert not (tmp_path / "table3-runs" / "val" / "default-slip").exists()


@pytest.mark.slow
def test_labels_played_in_lockstep_are_each_episodes_labels_alone(example_scenario):
    """Three episodes labelled together (one nav forward per step for all) give, array for
    array, what each gives alone."""
    from policies.gate.counterfactual_labels import label_many

    cfg = LabelConfig(help_steps=2, stride=25, nav="nav.pt")
    plan = [(example_scenario.episodes[k], 5 + k) for k in range(3)]
    together = list(label_many(plan, cfg, CFG, batch=3))
    assert len(together) == 3
    for (episode, seed), labels in zip(plan, together):
        alone = label_episode(episode, seed, cfg, CFG)
        assert sorted(alone) == sorted(labels)
        for key in alone:
            assert np.array_equal(alone[key], labels[key]), key
