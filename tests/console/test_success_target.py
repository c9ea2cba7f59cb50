"""A success target the console sets: the gate goes on from where it stands, the page
and the recording say what is in force, and a resume continues the recorded threshold."""

from __future__ import annotations

import csv
import io
import signal

import pytest

from app.console.robot.success_target import SuccessTarget
from app.episode.records import EpisodeRecord
from app.roles.gates import build_gate
from app.roles.success_targets import keeps_target, with_target
from app.sim.config import SimConfig
from app.studies.protocol import Condition
from tests.console_harness import EXAMPLE, ScriptedOperator, browser, console, open_console_page

NAV = "nav:nav-deploy.pt"


def test_a_target_makes_the_default_gate_adaptive_and_a_fixed_gate_refuses_it():
    assert with_target(None, 0.9) == with_target("default", 0.9) == "adaptive:0.9"
    assert with_target("adaptive:0.85:over=handover:step=0.01", 0.95) == "adaptive:0.95:over=handover:step=0.01"
    assert keeps_target("adaptive:0.9") and not keeps_target("learned:gate-deploy.pt")
    with pytest.raises(ValueError, match="keeps a fixed threshold"):
        with_target("random:0.1", 0.9)
    with pytest.raises(ValueError, match="between 0 and 1"):
        with_target("default", 1.2)
    assert Condition(name="c", gate="default", target=0.9).played_gate() == "adaptive:0.9"
    with pytest.raises(ValueError, match="fixed threshold"):
        Condition(name="c", gate="stuck:10", target=0.9)


def _stream(gate, outcomes):
    taus = []
    for ok in outcomes:
        taus.append(gate.control.tau)
        gate.episode_ended(ok)
    return taus


def test_a_stream_cut_and_resumed_from_its_record_goes_on_exactly_as_one_played_through():
    outcomes = [True, False, True, True, False, False, True, True, True, False]
    whole = build_gate("adaptive:0.9", SimConfig())
    through = _stream(whole, outcomes)
    first = build_gate("adaptive:0.9", SimConfig())
    head = _stream(first, outcomes[:6])
    resumed = build_gate("adaptive:0.9", SimConfig())  # a new process: the gate starts afresh ...
    assert resumed.control.tau == through[0]
    resumed.resume_after(head[-1], outcomes[5])  # ... and goes on from the last recorded episode
    assert head + _stream(resumed, outcomes[6:]) == pytest.approx(through, abs=1e-12)


def test_a_new_target_moves_the_threshold_by_the_new_rate_from_where_it_stands():
    gate = build_gate("adaptive:0.9", SimConfig())
    gate.episode_ended(False)
    at = gate.control.tau
    gate.retarget(0.95)
    gate.episode_ended(True)
    assert gate.target == 0.95 and gate.control.tau == pytest.approx(at + gate.step * 0.05)
    with pytest.raises(ValueError):
        gate.retarget(1.0)


def _record(threshold, target, success):
    return EpisodeRecord(episode_id="e", scenario="s", split="val", seed=0, agent="a", gate="g", helper="h",
                         takeover="t", threshold=threshold, target=target, success=success)


def test_the_robots_target_state_reads_the_success_with_its_interval_and_which_way_the_gate_moved():
    st = SuccessTarget()
    assert st.state() is None  # no adaptive episode yet: the page shows nothing
    st.begun(_record(0.98, 0.9, False))
    assert st.state()["episodes"] == 0 and st.state()["asking"] == "as at the start"
    st.finished(_record(0.98, 0.9, True), "finished")
    st.finished(_record(0.98, 0.9, False), "skipped")  # a skipped episode taught the gate nothing
    st.begun(_record(0.95, 0.9, False))
    got = st.state()
    assert got["episodes"] == 1 and got["success"] == 1.0 and 0.2 < got["success_lo"] < 0.3 and got["success_hi"] == 1
    assert got["asking"] == "more than at the start" and got["target"] == 0.9
    st.set(0.95)
    assert st.state()["next_target"] == 0.95 and st.state()["target"] == 0.9
    with pytest.raises(ValueError):
        st.set(0)


@pytest.mark.slow
@pytest.mark.browser
def test_a_coordinator_retargets_a_running_session_and_a_resume_goes_on_from_the_recorded_threshold(tmp_path):
    db = tmp_path / "target.db"
    with console(tmp_path, gate="adaptive:0.9", agent=NAV, episodes=8, step_rate=30, db=db) as c, browser() as b:
        page = open_console_page(b, c)
        op = ScriptedOperator(c, EXAMPLE)
        assert c.post("/api/session/start").status_code == 200
        st = op.drive(lambda s: (s.get("calibration") or {}).get("target") == 0.9, timeout=60)
        page.wait_for_function("document.querySelector('#askhelp-target').textContent.includes('target 0.90')",
                               timeout=10000)
        assert c.post("/api/coordinator/target", json={"target": 1.5}).status_code == 422  # no such success
        r = c.post("/api/coordinator/target", json={"target": 0.95})
        assert r.status_code == 200, r.text
        changed_in = r.json()["episode_number"]
        # Within 2 s the operator's page says what comes next.
        page.wait_for_function("document.querySelector('#askhelp-target').textContent.includes('0.95')",
                               timeout=2000)
        st = op.drive(lambda s: s["episode_number"] >= changed_in + 2 and s.get("steps", 0) >= 2, timeout=180)
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/episodes.csv").text)))
        by_index = {int(r["episode_index"]): r for r in rows if r["status"] == "finished"}
        before, after = by_index[changed_in - 1], by_index[changed_in]
        assert float(before["target"]) == 0.9 and float(after["target"]) == 0.95  # the next episode's row
        assert float(before["threshold"]) > 0 and after["threshold"] != ""
        page.wait_for_function("document.querySelector('#askhelp-target').textContent.startsWith('target 0.95')",
                               timeout=5000)
        sid = st["session_id"]
        c.proc.send_signal(signal.SIGKILL)  # mid-episode: no chance to write anything more
        c.proc.wait(timeout=10)

    last = by_index[max(by_index)]
    rows_after = None
    expected = build_gate("adaptive:0.9", SimConfig())
    expected.retarget(0.95)
    with console(tmp_path, scenario=None, db=db, step_rate=30, extra=["--resume", "latest"]) as c:
        rows_after = list(csv.DictReader(io.StringIO(c.http.get("/api/episodes.csv").text)))
        finished = [r for r in rows_after if r["status"] == "finished"]
        last = finished[-1]  # the last episode the recording holds as played to its end
        expected.resume_after(float(last["threshold"]), last["success"] == "True")
        st = c.state()
        assert st["session_id"] == sid and st["calibration"]["threshold"] == pytest.approx(float(last["threshold"]))
        assert c.post("/api/session/start").status_code == 200
        op = ScriptedOperator(c, EXAMPLE)
        st = op.drive(lambda s: s.get("status") == "running" and s.get("steps", 0) >= 1, timeout=60)
        calib = st["calibration"]
        assert calib["target"] == 0.95  # the recorded target, not the command's 0.9
        assert calib["threshold"] == pytest.approx(expected.control.tau, abs=1e-6)  # never from the start
        assert calib["threshold"] != pytest.approx(expected.start)
