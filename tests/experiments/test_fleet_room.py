"""A control room in simulated time: allocations (oldest, uncertain, C.U.R.), M operators over
N robots for a shift, Fleet-DAgger's ROHE; hand-worked cases, and the command end to end
(the same seed, the same table)."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

from app.experiments.fleet_room import rohe, simulate_room
from app.experiments.fleet_sim import EpisodeOutline, FleetTimes
from app.fleets.allocation import Asking, order, stuck
from app.measures.metrics import OperatorModel

TIMES = FleetTimes(step_s=1.0, operator=OperatorModel(t_switch_s=2.0, t_action_s=1.0))
"""Round numbers, so every case below can be worked by hand."""


def _ep(runs, success=True, requests=None):
    n_help = len([r for k, r in enumerate(runs) if k % 2 and r])
    return EpisodeOutline("e", success, tuple(runs), tuple(requests or [(False, None, None)] * n_help))


def test_allocations_order_the_asking_robots_as_documented():
    a = [Asking(1, since=5.0, certainty=0.9, risk=0.2), Asking(2, since=3.0, certainty=None, risk=None),
         Asking(3, since=4.0, certainty=0.1, risk=0.6), Asking(4, since=6.0, certainty=0.5, risk=0.9, violation=True)]
    assert [x.robot for x in order(a, "oldest")] == [2, 3, 1, 4]
    assert [x.robot for x in order(a, "uncertain")] == [3, 4, 1, 2]  # lowest c_t first, no reading last
    assert [x.robot for x in order(a, "cur")] == [4, 3, 1, 2]  # violation, then uncertainty 1 - c_t, then risk
    tie = [Asking(1, since=1.0, certainty=0.5, risk=0.2), Asking(2, since=1.0, certainty=0.5, risk=0.7)]
    assert [x.robot for x in order(tie, "cur")] == [2, 1]  # same uncertainty: the riskier first
    with pytest.raises(ValueError, match="allocation must be one of"):
        order(a, "random")
    assert stuck([5.0] * 11) and not stuck([5.0 - 0.03 * k for k in range(11)]) and not stuck([5.0] * 10)


def test_one_operator_one_robot_by_hand():
    # drive 4 s, ask: T_switch 2 s + 2 actions x 1 s, drive 4 s, end (success): a 12 s cycle
    r = simulate_room([_ep([4, 2, 4])], robots=1, operators=1, shift_s=100.0, times=TIMES, min_int_steps=0)
    # episodes end at 12, 24, ..., 96; requests open at 4, 16, ..., 88: 8 of each, each 4 s of the operator
    assert (r.episodes_finished, r.successes, r.handovers, r.switches) == (8, 8, 8, 0)
    assert r.assigned_s == 32.0 and r.effort_steps == 32.0 and r.idle_s == 0.0
    row = r.row()
    assert row["rohe"] == pytest.approx(8 / 33) == rohe(8, 32, 1, 1)
    assert row["successes_per_operator_hour"] == pytest.approx(8 / (100 / 3600))
    assert row["operator_utilisation"] == pytest.approx(0.32) and row["p95_wait_s"] == 0.0


def test_two_robots_share_one_operator_and_the_second_waits():
    # both ask at 4: robot 0 (the lower number) is taken at once, robot 1 waits 4 s;
    # from then on their requests no longer meet (robot 1 runs 4 s behind)
    r = simulate_room([_ep([4, 2, 4]), _ep([4, 2, 4], success=False)], robots=2, operators=1, shift_s=30.0,
                      times=TIMES, min_int_steps=0)
    assert r.waits[:3] == (0.0, 4.0, 0.0) and r.idle_s == 4.0
    # robot 0 ends at 12 and 24 (successes); robot 1 at 16 and 28 (failures)
    assert (r.episodes_finished, r.successes) == (4, 2)
    assert (r.handovers, r.switches) == (5, 4)  # robots 0, 1, 0, 1, 0 at 4, 8, 16, 20, 28 (the first is no switch)
    two = simulate_room([_ep([4, 2, 4]), _ep([4, 2, 4], success=False)], robots=2, operators=2, shift_s=30.0,
                        times=TIMES, min_int_steps=0)
    assert two.idle_s == 0.0 and two.switches == 0  # a second operator: nobody waits


def test_the_minimum_time_on_a_robot_keeps_its_operator_for_its_next_request():
    # ask at 2 (2 + 1 s), drive 1 s, ask again at 6: its operator is still on it (until
    # 2 + T_switch 2 + 5 actions = 9), so at once and without a switch; free at 9
    r = simulate_room([_ep([2, 1, 1, 1, 50])], robots=1, operators=1, shift_s=20.0, times=TIMES, min_int_steps=5)
    assert r.handovers == 2 and r.switches == 0 and r.waits == (0.0, 0.0)
    assert r.assigned_s == 7.0  # from 2 to 9
    free = simulate_room([_ep([2, 1, 1, 1, 50])], robots=1, operators=1, shift_s=20.0, times=TIMES, min_int_steps=0)
    assert free.assigned_s == 3.0 + 3.0  # without it: two separate takes, each paying T_switch


def test_cur_takes_the_robot_in_trouble_first():
    busy = _ep([1, 5, 100])  # robot 0 asks at 1 and holds the operator until 1 + 2 + 5 = 8
    unsure = _ep([2, 1, 1], success=True, requests=[(False, 0.2, 0.4)])  # robot 1: its gate unsure (c_t 0.2)
    crashed = _ep([2, 1, 1], success=False, requests=[(True, 0.9, 0.1)])  # robot 2: it just collided
    # Both wait from 2. At 8 the operator takes one (2 + 1 s, then 1 step: its episode ends at
    # 12); the other is taken at 11 and ends at 15, after the shift. So the one success or
    # failure at the end says which was taken first.
    got = {}
    for alloc in ("oldest", "uncertain", "cur"):
        r = simulate_room([busy, unsure, crashed], robots=3, operators=1, allocation=alloc, shift_s=12.5, times=TIMES,
                          min_int_steps=0)
        got[alloc] = (r.episodes_finished, r.successes, r.waits)
    assert got["oldest"] == (1, 1, (0.0, 6.0, 9.0))  # a tie at 2: the lower robot number, robot 1
    assert got["uncertain"] == (1, 1, (0.0, 6.0, 9.0))  # robot 1's gate was less certain
    assert got["cur"] == (1, 0, (0.0, 6.0, 9.0))  # robot 2 collided: taken first


@pytest.mark.slow
def test_fleet_sim_with_operators_writes_the_room_table_the_same_for_a_seed(tmp_path, repo_root):
    outs = [tmp_path / "a", tmp_path / "b"]
    for k, out in enumerate(outs):
        if k:  # the episodes played once (their replay is test_fleet_sim's): the room simulated again
            shutil.copytree(outs[0] / "fleet-runs", out / "fleet-runs")
        res = subprocess.run([sys.executable, "-m", "app.cli", "fleet-sim", "--split", "val", "--episodes", "6",
                              "--gate", "random:0.1", "--robots", "2,4", "--operators", "1,2",
                              "--allocation", "oldest,uncertain,cur", "--shift-h", "0.1", "--resamples", "5",
                              "--out", str(out), "--workers", "2"], capture_output=True, text=True, cwd=repo_root,
                             timeout=600)
        assert res.returncode == 0, res.stderr
    assert (outs[0] / "fleet-room.csv").read_text() == (outs[1] / "fleet-room.csv").read_text()
    md = (outs[0] / "fleet-room.md").read_text()
    assert md == (outs[1] / "fleet-room.md").read_text()
    assert "C.U.R. against oldest-first, paired" in md and (outs[0] / "fleet-room.png").stat().st_size > 1000
    lines = (outs[0] / "fleet-room.csv").read_text().splitlines()
    assert len(lines) == 1 + 4 * 3  # cells (1, 2), (1, 4), (2, 2), (2, 4), each with the three allocations
