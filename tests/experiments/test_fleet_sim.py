"""The fleet simulation: N robots and one simulated operator in simulated time, its queue
worked out by hand on a small case, and the command's smoke run (deterministic for a seed)."""

from __future__ import annotations

import csv
import subprocess
import sys

import numpy as np
import pytest

from app.episode.records import EpisodeRecord, StepRecord
from app.experiments.fleet_sim import (
    COLUMNS,
    FLEET_INTERVALS,
    EpisodeOutline,
    FleetTimes,
    fleet_markdown,
    resampled_rows,
    saturation,
    simulate,
)
from app.measures.intervals import Interval, percentile_interval
from app.measures.metrics import OperatorModel

TIMES = FleetTimes(step_s=1.0, operator=OperatorModel(t_switch_s=2.0, t_action_s=1.0))
A = EpisodeOutline("a", True, (2, 3, 1))  # drives 2 steps, the helper acts 3 times, drives 1
B = EpisodeOutline("b", False, (2, 1))


def test_an_outline_is_the_episodes_runs_of_robot_and_helper_steps():
    actors = ["human", "human", "agent", "agent", "agent", "human", "agent"]
    rec = EpisodeRecord("x", "s", "val", 0, "nav", "g", "expert", success=True,
                        trajectory=[StepRecord(k + 1, 0, 0, 0, "move_forward", a, a == "human", False, 1.0, 0.0)
                                    for k, a in enumerate(actors)])
    out = EpisodeOutline.of(rec)
    assert out.runs == (0, 2, 3, 1, 1) and out.success
    assert list(out.segments()) == [("help", 2), ("drive", 3), ("help", 1), ("drive", 1)]


def test_two_robots_asking_at_once_are_served_oldest_first_and_the_second_waits():
    two = simulate([A, B], 2, TIMES)
    # Both ask at t = 2. Robot 1 first: 2 s switch + 3 actions, until 7, then drives to 8.
    # Robot 2 waits 5 s, is served 7-10 (switch + 1 action) and is done at 10.
    assert two.waits == (0.0, 5.0) and two.shift_s == 10.0 and two.operator_busy_s == 8.0
    row = two.row()
    assert row["robot_time_waiting_fraction"] == pytest.approx(5 / 18)
    assert row["successes_per_operator_hour"] == pytest.approx(1 / (10 / 3600))
    assert row["mean_wait_s"] == 2.5 and row["operator_busy_fraction"] == 0.8
    one = simulate([A, B], 1, TIMES)  # one robot plays both: nobody ever waits
    assert one.waits == (0.0, 0.0) and one.shift_s == 13.0 and one.successes == two.successes == 1
    with pytest.raises(ValueError):
        simulate([A, B], 3, TIMES)  # a robot without an episode


def test_saturation_names_the_fleet_size_past_which_the_operators_hour_stops_stretching():
    rows = [{"gate": "g", "robots": n, "successes_per_operator_hour": v} for n, v in ((1, 10), (2, 19), (4, 19.5))]
    assert saturation(rows, "g") == 2
    assert saturation(rows[:2], "g") is None


@pytest.mark.slow
def test_fleet_sim_command_writes_the_table_and_plot_the_same_for_a_seed(tmp_path, repo_root):
    outs = []
    for k in range(2):
        out = tmp_path / f"run{k}"
        res = subprocess.run([sys.executable, "-m", "app.cli", "fleet-sim", "--robots", "1,2,4", "--split", "val",
                              "--agent", "expert", "--gate", "random:0.3", "--gate", "always", "--episodes", "5",
                              "--seed", "3", "--workers", "1", "--out", str(out)],
                             capture_output=True, text=True, timeout=600, cwd=repo_root)
        assert res.returncode == 0, res.stderr
        assert "successes per operator-hour" in res.stdout
        outs.append(out)
    first = (outs[0] / "fleet.csv").read_text()
    assert first == (outs[1] / "fleet.csv").read_text()
    rows = list(csv.DictReader(first.splitlines()))
    assert list(rows[0]) == COLUMNS and [(r["gate"], r["robots"]) for r in rows] == [
        (g, n) for g in ("random:0.3", "always") for n in ("1", "2", "4")]
    assert {r["successes"] for r in rows if r["gate"] == "always"} == {"5"}  # the expert always helping succeeds
    assert all(float(r["mean_wait_s"]) == 0 for r in rows if r["robots"] == "1")
    assert (outs[0] / "fleet.png").stat().st_size > 1000 and list((outs[0] / "fleet-runs").glob("*.json"))
    for r in rows:  # every figure with its interval (a queue's figure need not lie inside it: it is not a mean)
        assert all(float(r[f"{k}_lo"]) <= float(r[f"{k}_hi"]) for k in FLEET_INTERVALS)
    md = (outs[0] / "fleet.md").read_text()
    assert md == (outs[1] / "fleet.md").read_text() and "| always | 1 | 1.000 [1.00, 1.00] |" in md


@pytest.mark.slow
def test_fleet_sim_gives_each_gate_its_own_takeover_and_refuses_a_bad_one(tmp_path, repo_root):
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, "-m", "app.cli", "fleet-sim", "--robots", "1,2", "--split", "val",
                          "--agent", "expert", "--gate", "always@sustained:min=4", "--gate", "always",
                          "--episodes", "3", "--seed", "0", "--workers", "1", "--out", str(out)],
                         capture_output=True, text=True, timeout=600, cwd=repo_root)
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader((out / "fleet.csv").read_text().splitlines()))
    assert [(r["gate"], r["takeover"]) for r in rows] == [("always (sustained:min=4)", "sustained:min=4")] * 2 + \
        [("always", "per-step")] * 2
    res = subprocess.run([sys.executable, "-m", "app.cli", "fleet-sim", "--robots", "1", "--gate",
                          "always@sustained:min=x", "--episodes", "1", "--out", str(tmp_path / "bad")],
                         capture_output=True, text=True, timeout=120, cwd=repo_root)
    assert res.returncode == 2 and res.stderr.startswith("error:") and "Traceback" not in res.stderr, res.stderr


def test_played_episodes_are_reused_only_for_the_weights_that_played_them(tmp_path):
    """``improve --ship`` replaces a shipped checkpoint's weights under the same name: the
    cache must then play the episodes again, not hand back the old weights' episodes."""
    import hashlib
    import json
    import shutil

    from app.experiments.fleet_sim import play_outlines
    from policies.resources import CHECKPOINTS

    gate = tmp_path / "gate.pt"
    shutil.copy(CHECKPOINTS / "gate-lh1.pt", gate)
    cache = tmp_path / "cache"
    args = ("val", "nav", f"learned:{gate}:greedy", "per-step", 1, 0, 1)
    first = play_outlines(*args, cache=cache)
    [file] = cache.glob("*.json")
    stamp = file.stat().st_mtime_ns
    assert play_outlines(*args, cache=cache) == first and file.stat().st_mtime_ns == stamp  # the same weights: reused
    shutil.copy(CHECKPOINTS / "gate-lh0.5.pt", gate)  # other weights, the same name
    play_outlines(*args, cache=cache)
    assert file.stat().st_mtime_ns != stamp
    weights = json.loads(file.read_text())["spec"]["files_sha1"]
    assert weights["gate.pt"] == hashlib.sha1(gate.read_bytes()).hexdigest() and "nav.pt" in weights


def test_fleet_intervals_bootstrap_episodes_through_the_simulation():
    """Resampled by hand (seed 0), each resample dealt out and simulated again; and with one
    robot, where nobody waits, the figure in closed form: successes over the summed time."""
    rng = np.random.default_rng(4)
    outlines = [EpisodeOutline(f"e{k}", bool(rng.random() < 0.7), tuple(int(x) for x in rng.integers(0, 6, 5)))
                for k in range(12)]
    got = resampled_rows(outlines, (1, 3), TIMES, resamples=300)
    idx = np.random.default_rng(0).integers(0, 12, size=(300, 12))
    for n in (1, 3):
        by_hand = np.array([simulate([outlines[i] for i in row], n, TIMES).row()["successes_per_operator_hour"]
                            for row in idx])
        assert np.array_equal(got[n]["successes_per_operator_hour"], by_hand)
        assert percentile_interval(by_hand) == tuple(np.percentile(by_hand, [2.5, 97.5]))

    def alone_s(o):  # one robot: its own steps and its own help, one after the other
        return sum(n * (TIMES.step_s if k % 2 == 0 else TIMES.operator.t_action_s)
                   + (TIMES.operator.t_switch_s if k % 2 and n else 0) for k, n in enumerate(o.runs))

    closed = np.array([sum(outlines[i].success for i in row) / (sum(alone_s(outlines[i]) for i in row) / 3600)
                       for row in idx])
    assert got[1]["successes_per_operator_hour"] == pytest.approx(closed)


def test_the_fleet_markdown_gives_each_figure_its_interval_and_pairs_the_gates():
    rows = [{"gate": g, "robots": 1, "success_rate": 0.9, "successes_per_operator_hour": v,
             **{f"{k}_{e}": 0.0 for k in FLEET_INTERVALS for e in ("lo", "hi")},
             "operator_busy_fraction": 0.5, "robot_time_waiting_fraction": 0.0, "mean_wait_s": 0.0, "p95_wait_s": 0.0}
            for g, v in (("a", 20.0), ("b", 50.0))]
    rows[0].update(success_rate_lo=0.86, success_rate_hi=0.94, successes_per_operator_hour_lo=18.0,
                   successes_per_operator_hour_hi=23.0)
    resampled = {("a", 1): {"successes_per_operator_hour": np.array([10.0, 20.0, 40.0])},
                 ("b", 1): {"successes_per_operator_hour": np.array([30.0, 50.0, 60.0])}}
    md = fleet_markdown(rows, resampled)
    assert "| a | 1 | 0.900 [0.86, 0.94] | 20.0 [18.0, 23.0] | 50 [0, 0] |" in md
    lo, hi = np.percentile([3.0, 2.5, 1.5], [2.5, 97.5])
    assert f"| b | 1 | {Interval(2.5, lo, hi).text(2, 2)} |" in md  # the ratio on each resample, paired


def test_fleet_sim_and_the_control_room_play_with_the_explorer_in_files_of_their_own(tmp_path):
    """``fleet-sim --helper explorer``: the simulated operator is the explorer (it settles in
    and knows only the robot's map), its episodes are cached under their own name and key,
    and the tables it writes do not overwrite the expert's."""
    import json

    from app.experiments.fleet_command import fleet_sim
    from app.experiments.fleet_sim import play_outlines

    common = dict(split="val", gates=["always"], agent="nav", episodes=1, seed=0, workers=1, out=tmp_path,
                  step_rate=4.0)
    lines = fleet_sim("1", helper="explorer", **common)
    assert (tmp_path / "fleet-explorer.csv").exists() and not (tmp_path / "fleet.csv").exists()
    assert any("fleet-explorer.csv" in line for line in lines)
    [cached] = (tmp_path / "fleet-runs").glob("*.json")
    assert cached.stem.endswith("-explorer") and json.loads(cached.read_text())["spec"]["helper"] == "explorer"
    fleet_sim("1", helper="explorer", operators="1", allocation="oldest", resamples=5, **common)
    assert (tmp_path / "fleet-room-explorer.md").exists() and not (tmp_path / "fleet-room.md").exists()
    assert len(list((tmp_path / "fleet-runs").glob("*.json"))) == 1  # the room reused the explorer's episodes
    # the explorer's help takes longer than the expert's on the same episodes: it looks around first
    explorer = play_outlines("val", "nav", "always", "per-step", 1, 0, 1, tmp_path / "fleet-runs", "explorer")
    expert = play_outlines("val", "nav", "always", "per-step", 1, 0, 1)
    assert all(a.runs[1] > b.runs[1] for a, b in zip(explorer, expert))
    with pytest.raises(ValueError, match="helper"):
        fleet_sim("1", helper="explorer:settle=x", **common)
