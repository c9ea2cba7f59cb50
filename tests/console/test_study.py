"""Study sessions: protocols, crash-safe recording with resume, a dropped operator page,
replay, and the study-level export. Real console processes, a real SQLite file, real
Chromium where a page is involved."""

from __future__ import annotations

import csv
import io
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from app.console.recording.store import CONSOLE_COLUMNS, SessionStore
from app.studies.protocol import StudyError, balanced_latin_square, load_protocol
from tests.console_harness import (
    EXAMPLE,
    REPO,
    ScriptedOperator,
    browser,
    console,
    in_process_console,
    open_console_page,
)

PROTOCOL = f"""
format: askhelp-study/1
name: twobytwo
scenario: {EXAMPLE}
episodes: 2
seed: 3
conditions:
  - {{name: manual, gate: always, agent: expert}}
  - {{name: shared, gate: "random:0.5", agent: expert}}
order: latin-square
participants: [p1, p2]
"""


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True, cwd=REPO,
                          timeout=300)


# -- protocols ------------------------------------------------------------------------

def test_bundled_protocol_validates():
    res = _cli("study", "validate", "scenarios/studies/pilot.yaml")
    assert res.returncode == 0, res.stderr
    assert "p01: default -> per-step -> manual" in res.stdout
    assert "questionnaire tlx: NASA Task Load Index (NASA-TLX), 6 item(s), after each condition" in res.stdout


@pytest.mark.parametrize("damage, where, reason", [
    (lambda t: t.replace("format: askhelp-study/1", "format: askhelp-study/9"), "format", "expected"),
    (lambda t: t.replace("episodes: 2\n", ""), "episodes", "Field required"),
    (lambda t: t.replace('gate: "random:0.5"', 'gate: "coinflip"'), "conditions[1].gate", "unknown gate"),
    (lambda t: t.replace("name: shared", "name: manual"), "conditions", "names repeat"),
    (lambda t: t.replace("episodes: 2", "episodes: 99"), "episodes", "holds 3"),
    (lambda t: t.replace("seed: 3", "seed: 3\nbloks: 2"), "bloks", "Extra inputs"),
    (lambda t: t.replace("participants: [p1, p2]", "participants: []"), "participants", "needs the list"),
    (lambda t: t.replace("participants: [p1, p2]", "participants: [p1, p1]"), "participants", "repeat"),
    (lambda t: t.replace(f"scenario: {EXAMPLE}", "scenario: nowhere.yaml"), "scenario", "no such file"),
    (lambda t: t + "conditions: [\n", "line", "not valid YAML"),
])
def test_damaged_protocol_names_file_field_and_reason(tmp_path, damage, where, reason):
    path = tmp_path / "study.yaml"
    path.write_text(damage(PROTOCOL))
    with pytest.raises(StudyError) as err:
        load_protocol(path)
    msg = str(err.value)
    assert str(path) in msg and where in msg and reason in msg, msg
    res = _cli("study", "validate", str(path))
    assert res.returncode != 0 and "Traceback" not in res.stderr and reason in res.stderr


def test_latin_square_balances_positions():
    for n in (2, 3, 4, 5):
        rows = balanced_latin_square(n)
        for pos in range(n):
            column = [r[pos] for r in rows]
            assert sorted(set(column)) == list(range(n))  # every condition in every position
            assert all(column.count(c) == len(rows) // n for c in range(n))


def test_participant_plans_follow_the_square(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(PROTOCOL)
    proto = load_protocol(path)
    p1 = [it.condition for it in proto.plan("p1")]
    p2 = [it.condition for it in proto.plan("p2")]
    assert p1 == ["manual", "manual", "shared", "shared"] and p2 == ["shared", "shared", "manual", "manual"]
    first_two = [[it.episode.episode_id for it in proto.plan(p)][:2] for p in ("p1", "p2")]
    assert first_two[0] == first_two[1]  # the same episodes for everyone
    with pytest.raises(StudyError, match="not in the protocol"):
        proto.plan("p9")


# -- crash safety ------------------------------------------------------------------------

@pytest.mark.slow
def test_sigkill_mid_episode_then_resume_loses_and_duplicates_nothing(tmp_path):
    db = tmp_path / "study.db"
    with console(tmp_path, gate="random:0.5", agent="expert", episodes=3, step_rate=30, db=db) as c:
        op = ScriptedOperator(c, EXAMPLE)
        assert c.post("/api/session/start").status_code == 200
        sid = c.state()["session_id"]
        op.drive(lambda s: s["episode_number"] == 2 and s.get("steps", 0) >= 6, timeout=120)
        acked = [r for r in op.receipts if r["recorded"]]
        c.proc.send_signal(signal.SIGKILL)  # mid-episode 2, no chance to clean up
        c.proc.wait(timeout=10)
    with _store(db) as store:
        before = {(e["episode_index"], e["attempt"]): e["status"] for e in store.episodes(sid, statuses=("finished",
                                                                                                          "running"))}
    assert before == {(0, 1): "finished", (1, 1): "running"}

    with console(tmp_path, scenario=None, db=db, step_rate=30, extra=["--resume", sid]) as c:
        st = c.state()
        assert st["session_id"] == sid
        assert c.post("/api/session/start").status_code == 200
        op2 = ScriptedOperator(c, EXAMPLE)
        st = op2.drive(lambda s: s["status"] == "finished", timeout=180)
        csv_text = c.http.get("/api/episodes.csv").text

    rows = list(csv.DictReader(io.StringIO(csv_text)))
    keys = [(r["episode_index"], r["attempt"], r["status"]) for r in rows]
    assert keys == [("0", "1", "finished"), ("1", "1", "interrupted"), ("1", "2", "finished"), ("2", "1", "finished")]
    assert len({(r["episode_index"], r["attempt"]) for r in rows}) == len(rows)
    with _store(db) as store:
        # every acknowledged step of the interrupted attempt is in the recording, once
        steps = store.steps(sid, 1, 1)
        recorded = {(s["step"], s["actor"]) for s in steps}
        for r in acked:
            if r["episode_number"] == 2:
                assert (r["step"], "human") in recorded
            else:
                assert (r["step"], "human") in {(s["step"], s["actor"]) for s in store.steps(sid, 0, 1)}
        assert len(steps) == len({s["step"] for s in steps})
        interrupted = next(r for r in rows if r["status"] == "interrupted")
        assert int(interrupted["steps"]) == len(steps) >= 6
    res = _cli("export", "--db", str(db), "--out", str(tmp_path / "x.csv"))
    assert res.returncode == 0 and (tmp_path / "x.csv").read_text() == csv_text


class _store:
    def __init__(self, db: Path) -> None:
        self.store = SessionStore(db)

    def __enter__(self) -> SessionStore:
        return self.store

    def __exit__(self, *exc) -> None:
        self.store.close()


# -- a dropped operator page ----------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.browser
def test_closed_browser_pauses_and_reconnect_continues(tmp_path):
    with console(tmp_path, gate="always", agent="expert", episodes=2, step_rate=30) as c, browser() as b:
        page = open_console_page(b, c)
        c.wait_for(lambda s: s["operators"] == 1, what="the page to count as the operator")
        c.post("/api/session/start")
        st = c.wait_for(lambda s: s.get("help_requested"), what="help")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.keyboard.press("KeyW")
        c.wait_for(lambda s: s.get("steps", 0) >= 1, what="the operator's step")
        time.sleep(0.5)  # a press whose key-up came late also sent its first repeat: let it land
        st = c.state()
        episode, steps = st["episode_id"], st["steps"]
        page.close()
        st = c.wait_for(lambda s: s["status"] == "paused", what="pause after the page closed")
        assert st["pause_reason"] == "operator disconnected"
        time.sleep(1.5)
        st = c.state()
        assert st["status"] == "paused" and st["steps"] == steps and st["episode_id"] == episode
        # an API action is refused while paused: nothing drives in the operator's absence
        assert c.post("/api/action", json={"action": "turn_left"}).status_code == 409
        page = open_console_page(b, c)
        st = c.wait_for(lambda s: s["status"] == "running", what="resume on reconnect")
        assert st["episode_id"] == episode and st["episode_number"] == 1 and st["steps"] == steps
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.keyboard.press("KeyA")
        c.wait_for(lambda s: s["steps"] == steps + 1, what="the reconnected operator's step")


# -- a whole study, and replay ---------------------------------------------------------------

@pytest.mark.slow
def test_two_participants_two_conditions_end_to_end_then_replay(tmp_path):
    studies = tmp_path / "studies"
    studies.mkdir()
    (studies / "twobytwo.yaml").write_text(PROTOCOL)
    db = tmp_path / "study.db"
    with in_process_console(tmp_path, scenario=None, db=db, step_rate=30, protocol=studies / "twobytwo.yaml",
                            participant="p1", studies=studies) as c:
        op = ScriptedOperator(c, EXAMPLE)
        assert c.post("/api/session/start").status_code == 200
        op.drive(lambda s: s["status"] == "finished", timeout=240)
        # the coordinator starts the second participant in the same server
        r = c.post("/api/coordinator/session", json={"protocol": "twobytwo", "participant": "p2"})
        assert r.status_code == 200, r.text
        assert r.json()["participant"] == "p2" and r.json()["condition"] == "shared"
        assert c.post("/api/session/start").status_code == 200
        progress = c.http.get("/api/coordinator/progress").json()
        assert progress["state"]["participant"] == "p2"
        assert c.http.get("/api/coordinator/map.png").headers["content-type"] == "image/png"
        op.drive(lambda s: s["status"] == "finished", timeout=240)
        study_csv = c.http.get("/api/export.csv", params={"study": "twobytwo"}).text
        sid = c.state()["session_id"]
        summary = c.http.get(f"/api/replay/{sid}/0").json()
        assert summary["matches"] is True
        frame = c.http.get(f"/api/replay/{sid}/0/frame/3.jpg")
        assert frame.status_code == 200 and frame.headers["content-type"] == "image/jpeg"
        assert c.http.get(f"/api/replay/{sid}/0/frame/99999.jpg").status_code == 404
        assert c.http.get("/api/replay/nosuch/0").status_code == 404

    rows = list(csv.DictReader(io.StringIO(study_csv)))
    assert list(rows[0].keys()) == CONSOLE_COLUMNS
    for col in ("participant", "condition", "block", "episode_id", "success", "spl", "steps", "human_steps",
                "interaction_rate", "help_requests", "mean_response_s", "max_response_s", "started_at", "ended_at"):
        assert col in rows[0]
    assert len(rows) == 2 * 2 * 2  # participants x conditions x episodes
    assert {(r["participant"], r["condition"]) for r in rows} == {(p, c) for p in ("p1", "p2")
                                                                  for c in ("manual", "shared")}
    assert all(r["status"] == "finished" for r in rows)
    assert [r["condition"] for r in rows if r["participant"] == "p1"] == ["manual", "manual", "shared", "shared"]
    assert [r["condition"] for r in rows if r["participant"] == "p2"] == ["shared", "shared", "manual", "manual"]
    manual = [r for r in rows if r["condition"] == "manual"]
    assert all(float(r["interaction_rate"]) == 1.0 and r["mean_response_s"] != "" for r in manual)

    # replay every recorded episode from the command line: positions equal the recording
    with _store(db) as store:
        sessions = [s["session_id"] for s in store.sessions() if s["participant"] == "p1"]
        n_steps = len(store.steps(sessions[0], 1))
    res = _cli("replay", "--db", str(db), "--session", sessions[0], "--episode", "1", "--out", str(tmp_path / "rp"),
               "--every", "5")
    assert res.returncode == 0, res.stderr
    assert "trajectory reproduced exactly" in res.stdout
    assert (tmp_path / "rp" / "map.png").exists() and (tmp_path / "rp" / "frame-0000.jpg").exists()
    import json

    rp = json.loads((tmp_path / "rp" / "replay.json").read_text())
    assert rp["matches"] and rp["steps"] == n_steps

    per_step = tmp_path / "steps.csv"
    res = _cli("export", "--db", str(db), "--out", str(per_step), "--participant", "p2", "--steps")
    assert res.returncode == 0, res.stderr
    step_rows = list(csv.DictReader(per_step.open()))
    assert {r["participant"] for r in step_rows} == {"p2"} and len(step_rows) == sum(
        int(r["steps"]) for r in rows if r["participant"] == "p2")


def test_replay_detects_a_tampered_recording(tmp_path):
    """The replay check can fail: move one recorded position and it must say so."""
    from app.console.desk.session import ConsoleSession, plain_plan
    from app.console.recording.replay import load_replay
    from app.scenarios.bundled import pooled_episodes

    db = tmp_path / "r.db"
    store = SessionStore(db)
    session = ConsoleSession(plain_plan(pooled_episodes(EXAMPLE), 1, 0, "expert", "never"), store,
                             scenario=str(EXAMPLE))
    session.set_step_rate(30)
    session.start()
    import time

    deadline = time.time() + 120
    while session.status != "finished" and time.time() < deadline:
        time.sleep(0.05)
    assert session.status == "finished"
    assert load_replay(store, session.session_id, 0).matches
    store._write("UPDATE steps SET x = x + 0.001 WHERE session_id = ? AND step = 3", (session.session_id,))
    assert not load_replay(store, session.session_id, 0).matches
    session.close()
    store.close()
