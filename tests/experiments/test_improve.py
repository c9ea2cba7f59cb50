"""``askhelp improve`` on tiny budgets: the rounds, their records, and resuming."""

from __future__ import annotations

import csv
import hashlib
import json
import shutil
from pathlib import Path

import pytest

from app.episode.interventions import InterventionSet
from app.experiments.improve import (
    CSV_FIELDS,
    Improve,
    ImproveConfig,
    better_on_deploy,
    better_than_round0,
    deploy_figures,
    resolve_round0,
    ship,
    tiny_improve_config,
)
from app.experiments.improve_restore import RestoreError, restore
from policies.defaults import CONSOLE_TAKEOVER, default_policies
from policies.resources import IMPROVED_GATE, IMPROVED_NAV, shown_path


def _cfg(tmp_path, **kw) -> ImproveConfig:
    """From the paper's frozen nav policy and the handover-aware gate (the first shipped
    pair), whatever ships as the default now."""
    kw = {"gate": "learned:gate-ho-lh1.pt", "takeover": "sustained:min=4", **kw}
    return tiny_improve_config(ImproveConfig(rounds=1, work_dir=str(tmp_path / "work"), out=str(tmp_path / "out"),
                                             **kw))


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_a_round_deploys_learns_refits_and_measures_and_resumes_where_it_stopped(tmp_path):
    # Low thresholds: a tiny run reaches no target, so the cheapest point is chosen, and it must still ask.
    cfg = _cfg(tmp_path, stop_check=True, stop_check_thresholds=(0.2, 0.3))
    rows = Improve(cfg).run()
    assert [r["round"] for r in rows] == [0, 1]
    r0, r1 = rows
    assert r0["nav"] == "policies/checkpoints/nav.pt" and r0["gate"] == "policies/checkpoints/gate-ho-lh1.pt"
    work = tmp_path / "work"
    assert r1["nav"].endswith("round-1/nav.pt") and r1["gate"].endswith("round-1/gate.pt")
    # Round 1 learned only from what it was helped with on deploy.
    iv = InterventionSet.open([work / "round-1" / "interventions"])
    episodes = list(iv.episodes())
    assert episodes and {e.episode_id.split("/")[0] for e in episodes} <= {f"deploy-{k:03d}" for k in range(24)}
    assert r1["interventions_new"] == iv.totals()["interventions"] == r1["interventions_used"] == r1["help_human_steps"]
    nav_card = json.loads((work / "round-1" / "nav.json").read_text())["training"]
    assert nav_card["interventions"]["helped_steps"] == r1["interventions_used"] and nav_card["round"] == 1
    gate_card = json.loads((work / "round-1" / "gate.json").read_text())["training"]
    assert gate_card["config"]["init_from"].endswith("gate-ho-lh1.pt") and gate_card["config"]["split"] == "deploy"
    assert gate_card["config"]["nav_checkpoint"].endswith("round-1/nav.pt")
    assert gate_card["config"]["takeover"] == "sustained:min=4" and gate_card["config"]["lambda_s"] == 1.0  # its card's
    assert gate_card["config"]["lambda_h"] == 1.0  # its card's too, without --refit-lambda-h
    assert gate_card["config"]["stop_check"]  # re-fitted with the stop check it is run with
    # The operating point of every round's gate was chosen on deploy, from the ways allowed.
    state = json.loads((work / "state.json").read_text())
    for r in ("0", "1"):
        cal = state["rounds"][r]["calibrate"]
        extra = [f":greedy:ask={t:g}" for t in cfg.stop_check_thresholds]
        points = [p + "+stop-check" for p in (*cfg.operating_points, *extra)]  # round 0's runs checked too
        assert [t["point"] for t in cal["tried"]] == points and cal["chosen"] in points
        point = json.loads((work / f"round-{r}" / "calibrate" / "point-1" / "summary.json").read_text())
        assert point["gate"] == f"learned:{state['rounds'][r]['gate']}:greedy:ask=0.5+stop-check"
    r0 = state["rounds"]["0"]
    dep = json.loads((work / "round-1" / "deploy" / "summary.json").read_text())
    assert dep["gate"] == f"learned:{r0['gate']}{r0['operating_point']}" and dep["n_episodes"] == 4  # as calibrated
    assert rows[0]["operating_point"] == (r0["operating_point"].removesuffix("+stop-check") or "sampled") + "+stop-check"
    with open(tmp_path / "out" / "improve.csv") as f:
        table = list(csv.DictReader(f))
    assert list(table[0]) == CSV_FIELDS and len(table) == 2
    assert (tmp_path / "out" / "improve.png").stat().st_size > 1000
    doc = json.loads((tmp_path / "out" / "improve.json").read_text())
    assert doc["rows"] == json.loads(json.dumps(rows)) and doc["rounds"]["1"]["deploy"]["interventions"] == \
        r1["interventions_new"]

    # Killed after fine-tuning: the state forgets the stages after it; the rerun redoes
    # only those, and keeps the deployment's data and the fine-tuned weights.
    state_path = work / "state.json"
    state = json.loads(state_path.read_text())
    for stage in ("refit", "calibrate", "val_autonomous", "val_gate", "train_autonomous"):
        state["rounds"]["1"].pop(stage)
    state_path.write_text(json.dumps(state))
    nav_bytes = (work / "round-1" / "nav.pt").read_bytes()
    shard = next((work / "round-1" / "interventions").glob("shard-*.npz")).stat().st_mtime_ns
    again = Improve(cfg).run()
    assert (work / "round-1" / "nav.pt").read_bytes() == nav_bytes
    assert next((work / "round-1" / "interventions").glob("shard-*.npz")).stat().st_mtime_ns == shard
    assert [r["interventions_used"] for r in again] == [r["interventions_used"] for r in rows]
    assert again[1]["val_autonomous_success"] == rows[1]["val_autonomous_success"]  # same weights, same episodes

    # Another machine: the work folder is gone, the results remain. Restored from them,
    # the run has round 1 as recorded, with its deployment collected again to the step.
    out = tmp_path / "out"
    assert (out / "rounds" / "round-1" / "nav.pt").read_bytes() == nav_bytes
    assert (out / "rounds" / "round-1" / "gate.pt").read_bytes() == (work / "round-1" / "gate.pt").read_bytes()
    before = json.loads(state_path.read_text())
    helped = InterventionSet.open([work / "round-1" / "interventions"]).totals()
    shutil.rmtree(work)
    tampered = tmp_path / "tampered"
    shutil.copytree(out, tampered)
    doc = json.loads((tampered / "improve.json").read_text())
    doc["rounds"]["1"]["deploy"]["human_steps"] += 1
    (tampered / "improve.json").write_text(json.dumps(doc))
    with pytest.raises(RestoreError, match="did not replay"):
        restore(Improve(cfg), tampered)
    shutil.rmtree(work)
    shutil.copytree(out, tampered, dirs_exist_ok=True)  # the record as written, a stale gate beside it
    (tampered / "rounds" / "round-1" / "gate.pt").write_bytes(b"not round 1's gate")
    assert restore(Improve(cfg), tampered)["rounds"] == [0]  # round 1 is not taken: it would be run again
    shutil.rmtree(work)
    with pytest.raises(RestoreError, match="other settings.*episodes_per_round"):
        restore(Improve(_cfg(tmp_path, stop_check=True, stop_check_thresholds=(0.2, 0.3), episodes_per_round=3)), out)
    loop = Improve(cfg)
    assert restore(loop, out)["rounds"] == [0, 1]
    after = json.loads(state_path.read_text())
    assert after["rounds"] == before["rounds"] and after["restored"][0]["rounds"] == [0, 1]
    assert InterventionSet.open([work / "round-1" / "interventions"]).totals() == helped
    assert (work / "round-1" / "nav.pt").read_bytes() == nav_bytes
    assert Improve(cfg).run() == again  # nothing is redone: the same rows, the same stage times
    # Results from before they kept the evaluations' episodes: the restore runs those again,
    # checked against the record, and the table's intervals come back the same.
    assert sorted(p.relative_to(out / "rounds").as_posix() for p in (out / "rounds").rglob("episodes.csv")) == [
        f"round-{r}/eval/{name}/episodes.csv" for r in (0, 1)
        for name in ("train-autonomous", "val-autonomous", "val-gate")]
    older = tmp_path / "older"
    shutil.copytree(out, older)
    shutil.rmtree(older / "rounds" / "round-0" / "eval")
    shutil.rmtree(older / "rounds" / "round-1" / "eval" / "val-gate")
    shutil.rmtree(work)
    loop = Improve(cfg)
    record = restore(loop, older)
    assert record["evaluations_replayed"] == ["round-0/val-autonomous", "round-0/val-gate", "round-1/val-gate"]
    assert json.loads(state_path.read_text())["rounds"] == before["rounds"]  # figures and stage times as recorded
    assert loop.rows() == again
    with pytest.raises(RestoreError, match="no improve.json"):
        restore(Improve(_cfg(tmp_path / "elsewhere")), tmp_path / "nowhere")

    with pytest.raises(ValueError, match="other settings"):
        Improve(_cfg(tmp_path, episodes_per_round=3))
    with pytest.raises(ValueError, match="other settings"):
        Improve(_cfg(tmp_path))  # without the stop check it is another run
    with pytest.raises(ValueError, match="other settings"):
        Improve(_cfg(tmp_path, stop_check=True))  # and so is another grid
    # A run recorded before a setting existed ran at its default, and resumes as one.
    state = json.loads(state_path.read_text())
    old = _cfg(tmp_path / "old")
    (tmp_path / "old" / "work").mkdir(parents=True)
    settings = {**state["settings"], "work_dir": old.work_dir}
    del settings["stop_check"], settings["stop_check_thresholds"], settings["refit_lambda_h"]
    (tmp_path / "old" / "work" / "state.json").write_text(json.dumps({"settings": settings, "rounds": {}}))
    Improve(old)

    # Shipping copies the last round's pair with cards that tie the gate to its nav
    # weights and carry the operating point. (The rule itself is tested below; here the
    # rounds' deploy figures are set so that it passes, and the val figures so that val,
    # were it read, would refuse.)
    state = json.loads(state_path.read_text())
    s0, s1 = state["rounds"]["0"], state["rounds"]["1"]
    s1["val_autonomous"]["success"] = s0["val_autonomous"]["success"] - 0.1
    state["nav_selection"] = {s0["nav"]: {"success": 0.3, "spl": 0.2}, s1["nav"]: {"success": 0.4, "spl": 0.3}}
    for s, (success, op_s) in ((s0, (0.99, 30.0)), (s1, (0.95, 20.0))):
        chosen = next(t for t in s["calibrate"]["tried"] if t["point"] == s["calibrate"]["chosen"])
        chosen.update(success=success, operator_seconds_per_episode=op_s)
    state_path.write_text(json.dumps(state))
    figures = [deploy_figures(Improve(cfg), r) for r in (0, 1)]
    assert [(f["deploy_autonomous_success"], f["deploy_gate_success"], f["deploy_gate_operator_s"])
            for f in figures] == [(0.3, 0.99, 30.0), (0.4, 0.95, 20.0)]
    dest = tmp_path / "ship"
    point = s1["operating_point"]
    shipped = ship(Improve(cfg), dest, IMPROVED_NAV, IMPROVED_GATE)
    assert shipped == {"round": 1, "nav": IMPROVED_NAV, "gate": IMPROVED_GATE, "operating_point": point}
    assert (dest / IMPROVED_NAV).read_bytes() == nav_bytes
    assert (dest / IMPROVED_GATE).read_bytes() == (work / "round-1" / "gate.pt").read_bytes()
    card = json.loads((dest / IMPROVED_GATE).with_suffix(".json").read_text())
    assert card["checkpoint"] == IMPROVED_GATE and card["shipped"]["operating_point"] == point
    assert card["shipped"]["nav"] == IMPROVED_NAV and card["shipped"]["nav_sha1"] == hashlib.sha1(nav_bytes).hexdigest()
    assert card["shipped"]["from"] == shown_path(work / "round-1" / "gate.pt")  # relative when below the cwd
    assert json.loads((dest / IMPROVED_NAV).with_suffix(".json").read_text())["shipped"]["round"] == 1
    assert card["shipped"]["deploy"] == figures[1] and card["shipped"]["round0_deploy"] == figures[0]
    assert card["shipped"]["why"] == "round 1 is better on deploy than round 0"
    # Shipped, the pair is the default, at its operating point, and drives an episode.
    agent, gate, takeover = default_policies(dest)
    assert (agent, gate, takeover) == (f"nav:{dest / IMPROVED_NAV}", f"learned:{dest / IMPROVED_GATE}{point}",
                                       CONSOLE_TAKEOVER)
    from dataclasses import replace

    from app.roles.takeover import TakeoverConfig
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import split_episodes
    from app.sim.config import SimConfig

    _, summary = run_many(split_episodes("val"), 1, 0, RunSpec(agent, gate, replace(SimConfig(), max_episode_steps=30),
                                                               TakeoverConfig.parse(takeover)), None)
    assert summary["n_episodes"] == 1 and summary["gate"] == gate
    # Shipping the same pair again changes nothing; a pair that is not better on deploy
    # than the improved pair shipping already does not replace it.
    assert ship(Improve(cfg), dest, IMPROVED_NAV, IMPROVED_GATE) == shipped
    card_path = (dest / IMPROVED_GATE).with_suffix(".json")
    held = json.loads(card_path.read_text())
    held["shipped"]["deploy"]["deploy_autonomous_success"], held["shipped"]["nav_sha1"] = 0.99, "0" * 40
    card_path.write_text(json.dumps(held))
    with pytest.raises(ValueError, match="alone succeeds .* on deploy, the shipped pair's 0.990"):
        ship(Improve(cfg), dest, IMPROVED_NAV, IMPROVED_GATE)
    assert (dest / IMPROVED_NAV).read_bytes() == nav_bytes
    # A pair shipped when the rule read val has no deploy figures on its card: it is run
    # on this run's deploy episodes (alone on the nav policy's, its gate on the last
    # round's calibration episodes), once, and judged by the same counts.
    del held["shipped"]["deploy"]
    card_path.write_text(json.dumps(held))
    try:
        ship(Improve(cfg), dest, IMPROVED_NAV, IMPROVED_GATE)
        refused = None
    except ValueError as exc:
        refused = str(exc)
    (measured,) = json.loads(state_path.read_text())["held_on_deploy"].values()
    runs = {name: json.loads((work / "ship-held" / name / "summary.json").read_text()) for name in ("alone", "gate")}
    assert (runs["alone"]["gate"], runs["alone"]["n_episodes"], runs["gate"]["n_episodes"]) == ("never", 2, 2)
    assert runs["gate"]["gate"] == f"learned:{dest / IMPROVED_GATE}{point}"
    assert measured == {"round": 1, "deploy_autonomous_success": runs["alone"]["success"],
                        "deploy_gate_success": runs["gate"]["success"],
                        "deploy_gate_operator_s": runs["gate"]["operator_seconds_per_episode"]}
    ok, why_not = better_on_deploy(figures[1], measured, "the shipped pair's")
    assert (refused is None) == ok and (ok or why_not in refused)


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_finetune_from_round0_starts_every_round_from_what_shipped_and_the_refit_takes_its_own_lambda_h(tmp_path):
    from dataclasses import replace

    cfg = replace(_cfg(tmp_path, finetune_from="round0", refit_lambda_h=4.0, nav_selection_episodes=2), rounds=1)
    Improve(cfg).run()
    work = tmp_path / "work"
    state_path = work / "state.json"
    state = json.loads(state_path.read_text())
    # Round 1's fine-tune and round 0's nav policy each ran alone on the same 2 deploy episodes.
    sel, seen = state["rounds"]["1"]["nav_select"], state["nav_selection"]
    tuned = str(work / "round-1" / "nav.pt")
    assert set(seen) == {tuned, state["rounds"]["0"]["nav"]} and sel["candidate"]["nav"] == tuned
    summaries = [json.loads(p.read_text()) for p in sorted((work / "nav-select").glob("*/summary.json"))]
    assert [(s["gate"], s["n_episodes"]) for s in summaries] == [("never", 2)] * 2
    episodes = []
    for folder in sorted((work / "nav-select").iterdir()):
        with open(folder / "episodes.csv") as f:
            episodes.append([(row["episode_id"], row["seed"]) for row in csv.DictReader(f)])
    assert len(episodes) == 2 and episodes[0] == episodes[1]
    keep = sel["candidate"]["success"] >= sel["incumbent"]["success"]
    assert sel["kept"] == (tuned if keep else state["rounds"]["0"]["nav"]) == state["rounds"]["1"]["nav"]
    # Round 2's fine-tune, worse alone than round 1's nav policy (its figure set so), is not
    # kept: round 2 runs round 1's nav policy and re-fits its gate to it.
    seen[sel["kept"]]["success"] = 1.5
    state_path.write_text(json.dumps(state))
    Improve(replace(cfg, rounds=2)).run()
    state = json.loads(state_path.read_text())
    r2 = state["rounds"]["2"]
    assert r2["nav_select"]["kept"] == r2["nav"] == sel["kept"] and (work / "round-2" / "nav.pt").exists()
    assert json.loads((work / "round-2" / "gate.json").read_text())["training"]["config"]["nav_checkpoint"] == \
        sel["kept"]
    with open(tmp_path / "out" / "improve.csv") as f:
        assert [row["nav"] for row in csv.DictReader(f)][2] == shown_path(Path(sel["kept"]))
    gates = [json.loads((work / f"round-{r}" / "gate.json").read_text())["training"]["config"] for r in (1, 2)]
    assert [g["lambda_h"] for g in gates] == [4.0, 4.0] and [g["lambda_s"] for g in gates] == [1.0, 1.0]
    assert gates[1]["init_from"].endswith("round-1/gate.pt")
    bases = [json.loads((work / f"round-{r}" / "nav.json").read_text())["training"]["base"] for r in (1, 2)]
    assert bases == ["policies/checkpoints/nav.pt"] * 2
    card = json.loads((work / "round-2" / "nav.json").read_text())["training"]
    assert card["interventions"]["folders"] == [str(work / f"round-{r}" / "interventions") for r in (1, 2)]
    with pytest.raises(ValueError, match="finetune_from"):
        Improve(_cfg(tmp_path / "bad", finetune_from="last"))


def _row(r, auto, gate_success, op_s):
    return {"round": r, "deploy_autonomous_success": auto, "deploy_gate_success": gate_success,
            "deploy_gate_operator_s": op_s}


def test_the_shipping_rule_wants_a_better_nav_policy_and_a_cheaper_gate_at_090_on_deploy():
    base = _row(0, 0.395, 0.915, 33.1)
    assert better_than_round0([base, _row(1, 0.5, 0.9, 30.0), _row(2, 0.6, 0.91, 20.0)])[0]
    assert better_than_round0([base])[1] == "no round after round 0"
    assert "alone succeeds 0.390 on deploy" in better_than_round0([base, _row(1, 0.39, 0.95, 10.0)])[1]
    assert "0.890 < 0.9 on deploy" in better_than_round0([base, _row(1, 0.6, 0.89, 10.0)])[1]
    assert "operator-s per episode on deploy" in better_than_round0([base, _row(1, 0.6, 0.95, 33.1)])[1]
    assert better_than_round0([base, _row(1, 0.6, 0.95, 10.0)])[1] == "round 1 is better on deploy than round 0"
    # The last round decides, not the best one.
    assert not better_than_round0([base, _row(1, 0.6, 0.95, 10.0), _row(2, 0.6, 0.95, 40.0)])[0]
    # Against a pair shipping already, by the same counts.
    held = _row(3, 0.64, 0.94, 23.9)
    assert "the shipped pair's 0.640" in better_on_deploy(_row(3, 0.60, 0.925, 22.0), held, "the shipped pair's")[1]
    assert "the shipped pair's 23.9" in better_on_deploy(_row(3, 0.66, 0.925, 24.0), held, "the shipped pair's")[1]
    assert better_on_deploy(_row(3, 0.66, 0.925, 22.0), held, "the shipped pair's")[0]
    # Val is not read: a round far ahead on val and behind on deploy is not shipped.
    val_ahead = {**_row(1, 0.39, 0.95, 10.0), "val_autonomous_success": 0.9, "val_gate_success": 0.99,
                 "val_gate_operator_s": 1.0}
    assert not better_than_round0([base, val_ahead])[0]


def test_the_default_gate_starts_improve_from_the_shipped_pair():
    from policies.defaults import default_policies
    from policies.resources import shipped_or_given

    agent, gate, takeover = default_policies()
    nav, gate_path, take = resolve_round0(ImproveConfig())
    assert gate.startswith(f"learned:{gate_path.rsplit('/', 1)[-1]}") and take == takeover
    from policies.resources import NAV_CHECKPOINT

    assert nav == str(shipped_or_given(agent.split(":")[1]) if ":" in agent else NAV_CHECKPOINT)
    with pytest.raises(ValueError, match="reads the features"):
        resolve_round0(ImproveConfig(nav="gate-lh1.pt"))


def test_improve_refuses_a_gate_it_cannot_refit_and_a_split_it_may_not_learn_on(tmp_path):
    with pytest.raises(ValueError, match="must be a learned gate"):
        Improve(_cfg(tmp_path, gate="random:0.3")).run()
    import subprocess
    import sys

    from tests.console_harness import REPO

    res = subprocess.run([sys.executable, "-m", "app.cli", "improve", "--split", "val", "--tiny", "--work-dir",
                          str(tmp_path / "w")], capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 2 and "only measured" in res.stderr
    for bad in ("0.95,1.5", "0.9x", ","):
        res = subprocess.run([sys.executable, "-m", "app.cli", "improve", "--stop-check", "--stop-check-thresholds",
                              bad, "--tiny", "--work-dir", str(tmp_path / "w")], capture_output=True, text=True,
                             timeout=60, cwd=REPO)
        assert res.returncode == 2 and "--stop-check-thresholds" in res.stderr, (bad, res.stderr[-500:])


# -- the table's intervals ---------------------------------------------------------------------

def _write_episodes(folder: Path, success, spl, rate, hand, human) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "episodes.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["episode_id", "seed", "success", "spl", "interaction_rate", "help_requests", "human_steps"])
        for k, row in enumerate(zip(success, spl, rate, hand, human)):
            w.writerow([f"val-{k:03d}/000", 1000 + k, str(bool(row[0])), *row[1:]])


def _stage(success, spl, rate=None, hand=None, human=None) -> dict:
    import numpy as np

    figs = {"success": float(np.mean(success)), "spl": float(np.mean(spl)), "n_episodes": len(success)}
    if rate is not None:
        figs.update(interaction_rate=float(np.mean(rate)), handovers_per_episode=float(np.mean(hand)),
                    operator_seconds_per_episode=float(np.mean([3.1 * h + 0.53 * a for h, a in zip(hand, human)])))
    return figs


def _two_rounds(work: Path, seed: int, n: int, base: float, train: dict) -> dict:
    """Rounds 0 and 1 as a run's state records them, each with its val runs' per-episode
    files below ``work`` (success rising by 0.3 from ``base``)."""
    import numpy as np

    rng, rounds = np.random.default_rng(seed), {}
    for r in (0, 1):
        s = rng.random(n) < base + 0.3 * r
        spl = s * rng.random(n)
        rate, hand, human = rng.random(n) * 0.3, rng.integers(0, 8, n), rng.integers(0, 40, n)
        _write_episodes(work / f"round-{r}" / "eval" / "val-gate", s, spl, rate, hand, human)
        _write_episodes(work / f"round-{r}" / "eval" / "val-autonomous", s, spl, np.zeros(n), np.zeros(n, int),
                        np.zeros(n, int))
        rounds[str(r)] = {"nav": "policies/checkpoints/nav.pt", "gate": "policies/checkpoints/gate-ho-lh1.pt",
                          "val_gate": _stage(s, spl, rate, hand, human), "val_autonomous": _stage(s, spl),
                          "train_autonomous": dict(train)}
    return rounds


def test_the_improve_table_has_intervals_from_the_kept_episodes_or_from_the_success_counts(tmp_path):
    import numpy as np

    from app.experiments.improve import table_rows

    n, work = 40, tmp_path / "work"
    rounds = _two_rounds(work, 9, n, 0.5, {"success": 0.84, "spl": 0.7, "n_episodes": 100})
    rows = table_rows(rounds, 1, work)
    idx = np.random.default_rng(0).integers(0, n, size=(10_000, n))  # the resamples, by hand

    def col(r, name, key):
        with open(work / f"round-{r}" / "eval" / name / "episodes.csv") as f:
            return np.array([float(x[key] == "True") if key == "success" else float(x[key]) for x in csv.DictReader(f)])

    spl1 = col(1, "val-gate", "spl")
    assert (rows[1]["val_gate_spl_lo"], rows[1]["val_gate_spl_hi"]) == pytest.approx(
        tuple(np.percentile(spl1[idx].mean(axis=1), [2.5, 97.5])))
    secs = [3.1 * col(r, "val-gate", "help_requests") + 0.53 * col(r, "val-gate", "human_steps") for r in (0, 1)]
    assert (rows[1]["val_gate_operator_s_vs_round0_lo"], rows[1]["val_gate_operator_s_vs_round0_hi"]) == pytest.approx(
        tuple(np.percentile((secs[1] - secs[0])[idx].mean(axis=1), [2.5, 97.5])))  # paired over the same episodes
    assert rows[1]["val_gate_operator_s_vs_round0"] == pytest.approx(secs[1].mean() - secs[0].mean())
    # train's episodes are not kept: its success's interval from the count, 84 of 100
    lo, hi = rows[1]["train_autonomous_success_lo"], rows[1]["train_autonomous_success_hi"]
    half = 1.96 * (0.84 * 0.16 / 100) ** 0.5  # the normal approximation agrees
    assert lo == pytest.approx(0.84 - half, abs=0.015) and hi == pytest.approx(0.84 + half, abs=0.015)
    assert rows[1]["val_autonomous_spl_lo"] is not None and "train_autonomous_spl_lo" not in rows[1]
    # a per-episode file that is not the recorded run (another success rate) is not read
    rounds["1"]["val_gate"]["success"] += 0.1
    again = table_rows(rounds, 1, work)
    assert again[1]["val_gate_spl_lo"] is None and "val_gate_success_vs_round0" not in again[1]
    assert again[1]["val_gate_success_lo"] is not None  # from the count still


def test_the_committed_improve_table_is_rewritten_from_its_json_with_nothing_run(tmp_path, repo_root):
    from app.experiments.improve import rewrite_results

    for name in ("improve.json", "improve.csv", "improve.png"):
        shutil.copy(repo_root / "results" / name, tmp_path / name)
    old = json.loads((tmp_path / "improve.json").read_text())
    rows = rewrite_results(tmp_path)
    new = json.loads((tmp_path / "improve.json").read_text())
    assert [{k: r[k] for k in o} for o, r in zip(old["rows"], new["rows"])] == old["rows"]  # no figure moved
    assert {k: v for k, v in new.items() if k != "rows"} == {k: v for k, v in old.items() if k != "rows"}
    with open(tmp_path / "improve.csv") as f:
        table = list(csv.DictReader(f))
    assert list(table[0]) == CSV_FIELDS and len(table) == len(rows) == len(old["rows"])
    for r in rows:
        assert r["val_gate_success_lo"] <= r["val_gate_success"] <= r["val_gate_success_hi"]


def test_the_improve_table_reads_its_intervals_again_from_the_episodes_kept_with_the_results(tmp_path):
    """A run continued on another machine has only its results folder: the table's every
    interval and paired difference comes back from the episodes bundled there, and a round
    that recorded its intervals while round 0's episodes were away gets its paired
    differences filled in once they are here."""
    from app.experiments.improve import INTERVAL_FIELDS, bundle_episodes, table_rows

    work = tmp_path / "work"
    rounds = _two_rounds(work, 4, 30, 0.4, {"success": 0.8, "spl": 0.6, "n_episodes": 50})
    there = table_rows(rounds, 1, work)
    assert there[1]["val_gate_operator_s_vs_round0_lo"] is not None

    bundle = tmp_path / "results" / "rounds"
    bundle_episodes(rounds, work, bundle)
    assert sorted(p.relative_to(bundle).as_posix() for p in bundle.rglob("*.csv")) == [
        f"round-{r}/eval/{name}/episodes.csv" for r in (0, 1) for name in ("val-autonomous", "val-gate")]
    elsewhere = table_rows(rounds, 1, tmp_path / "not-here", bundle)
    assert [{k: r.get(k) for k in INTERVAL_FIELDS} for r in elsewhere] == \
        [{k: r.get(k) for k in INTERVAL_FIELDS} for r in there]

    # round 1 recorded while round 0's episodes were away: its paired columns were empty
    partial = {k: v for k, v in there[1].items() if k in INTERVAL_FIELDS and "vs_round0" not in k}
    rounds["1"]["intervals"] = partial
    assert "val_gate_success_vs_round0_lo" not in table_rows(rounds, 1, tmp_path / "not-here")[1]
    filled = table_rows(rounds, 1, tmp_path / "not-here", bundle)[1]
    assert filled["val_gate_success_vs_round0_lo"] == there[1]["val_gate_success_vs_round0_lo"]

    # a bundled file that is not the recorded run is not read, and a recorded interval stays
    rounds["0"]["val_gate"]["success"] += 0.1
    again = table_rows(rounds, 1, tmp_path / "not-here", bundle)
    assert "val_gate_success_vs_round0_lo" not in again[1] and again[0]["val_gate_spl_lo"] is None
    assert again[1]["val_gate_spl_lo"] == there[1]["val_gate_spl_lo"]


def test_the_kept_episodes_name_checkpoints_as_the_results_do_not_by_this_machines_folders(tmp_path):
    from app.experiments.improve import portable_csv
    from policies.resources import CHECKPOINTS

    path = tmp_path / "episodes.csv"
    path.write_text("episode_id,success,agent,gate\r\n"
                    f"val-000/000,True,nav:{CHECKPOINTS / 'nav.pt'},learned:{CHECKPOINTS / 'gate-ho-lh1.pt'}:greedy:ask=0.9\r\n"
                    "val-001/000,False,nav:runs/x/nav.pt,never\r\n")
    assert portable_csv(path) == ("episode_id,success,agent,gate\n"
                                   "val-000/000,True,nav:policies/checkpoints/nav.pt,"
                                   "learned:policies/checkpoints/gate-ho-lh1.pt:greedy:ask=0.9\n"
                                   "val-001/000,False,nav:runs/x/nav.pt,never\n")
