"""Crash safety and diagnosability: atomic checkpoint writes under SIGKILL, read-only
export of recordings (clean and left by a killed writer), ISO 8601 UTC timestamps in the
CSVs, a session-loop error logged with its traceback and shown to the operator, and
the global ``--log-level`` option. Real files, real processes, no mocks."""

from __future__ import annotations

import csv
import json
import random
import signal
import sqlite3
import subprocess
import sys
import time
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from app.console.recording.store import CONSOLE_COLUMNS, STEP_COLUMNS, RecordingError, SessionStore
from app.tools.logs import log_file_beside
from tests.console_harness import EXAMPLE, REPO, browser, console, open_console_page


def _cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True, cwd=REPO,
                          timeout=timeout, check=False)


# -- (a) checkpoints survive a SIGKILL mid-write ------------------------------------------

CHECKPOINT_WRITER = r"""
import sys
from pathlib import Path

import torch

from policies.checkpoint_io import write_tagged

path = Path(sys.argv[1])
weights = torch.zeros(8_000_000)  # 32 MB: a write takes long enough to be interrupted
n = int(sys.argv[2])
while True:
    n += 1
    weights.fill_(n)
    write_tagged(path, "askhelp-test/1", {"n": n}, {"w": weights}, {"n": n}, {"note": "kept"})
    print(n, flush=True)
"""


@pytest.mark.slow
def test_sigkill_during_checkpoint_writes_leaves_the_previous_checkpoint_whole(tmp_path):
    import torch

    from policies.checkpoint_io import read_tagged

    path = tmp_path / "ckpt" / "nav.pt"
    card = path.with_suffix(".json")
    rng = random.Random(1234)
    acked, interrupted_writes = 0, 0
    for _ in range(4):
        temps_before = set(path.parent.glob(".*.tmp")) if path.parent.exists() else set()
        proc = subprocess.Popen([sys.executable, "-c", CHECKPOINT_WRITER, str(path), str(acked)], cwd=REPO,
                                stdout=subprocess.PIPE, text=True)
        acked = int(proc.stdout.readline())  # one complete write of this process is on disk
        time.sleep(rng.uniform(0.05, 1.0))
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        acked = max([acked] + [int(line) for line in proc.stdout.read().split()])
        proc.stdout.close()
        interrupted_writes += bool(set(path.parent.glob(".*.tmp")) - temps_before)

        ck = read_tagged(path, "askhelp-test/1", "the test's writer")
        n = ck["record"]["n"]
        assert acked <= n <= acked + 1  # every acknowledged write is there; at most one newer
        assert torch.equal(ck["state_dict"]["w"], torch.full((8_000_000,), float(n)))  # not a mix of two writes
        meta = json.loads(card.read_text())
        assert meta["training"]["n"] in (n, n - 1) and meta["note"] == "kept"
        acked = n
    # the kills did land inside writes (a temporary file was cut short), not only between them
    assert interrupted_writes >= 1
    assert sorted(p.name for p in path.parent.iterdir() if not p.name.startswith(".")) == ["nav.json", "nav.pt"]


# -- (b, d) read-only export, ISO 8601 timestamps ---------------------------------------------

RECORDING_WRITER = r"""
import sys
import time

from app.console.recording.store import SessionStore
from app.episode.records import EpisodeRecord, StepRecord

store = SessionStore(sys.argv[1])
store.start_session("s1", "small-flat", "expert", "always", participant="p1")
for index in range(3):
    attempt = store.start_episode("s1", index, f"small-flat/{index:03d}")
    rec = EpisodeRecord(episode_id=f"small-flat/{index:03d}", scenario="small-flat", split="val", seed=index,
                        agent="expert", gate="always", helper="human")
    for k in range(1, 6):
        store.record_step("s1", index, attempt, StepRecord(k, 1.0 + k, 2.0, 0.5, "move_forward", "human", True,
                                                           False, 3.0 - k / 10, 0.0), 0.25 if k == 1 else None)
        rec.steps = rec.human_steps = k
    if index < 2:  # the last attempt stays open, as a crash leaves it
        store.finish_episode("s1", index, attempt, rec)
print("committed", flush=True)
if sys.argv[2] == "close":
    store.close()
else:
    time.sleep(600)
"""


def _record(db: Path, mode: str) -> subprocess.Popen:
    proc = subprocess.Popen([sys.executable, "-c", RECORDING_WRITER, str(db), mode], cwd=REPO,
                            stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "committed"
    return proc


def _fingerprint(*paths: Path) -> list[tuple[bytes, int]]:
    return [(p.read_bytes(), p.stat().st_mtime_ns) for p in paths]


def _assert_iso_utc(value: str) -> datetime:
    assert value.endswith("+00:00"), value
    t = datetime.fromisoformat(value)
    assert t.utcoffset() == timedelta(0)
    return t


def test_export_opens_the_recording_read_only_with_iso_timestamps(tmp_path):
    db = tmp_path / "rec.db"
    _record(db, "close").wait(timeout=30)
    assert not (tmp_path / "rec.db-wal").exists()  # closed cleanly: every row is in the main file
    before = _fingerprint(db)
    time.sleep(0.05)  # an mtime change would show
    res = _cli("export", "--db", str(db), "--out", str(tmp_path / "episodes.csv"))
    assert res.returncode == 0, res.stderr
    res = _cli("export", "--db", str(db), "--out", str(tmp_path / "steps.csv"), "--steps")
    assert res.returncode == 0, res.stderr
    assert _fingerprint(db) == before

    rows = list(csv.DictReader((tmp_path / "episodes.csv").open()))
    assert list(rows[0]) == CONSOLE_COLUMNS and CONSOLE_COLUMNS[-2:] == ["started_at_unix", "ended_at_unix"]
    assert len(rows) == 2 and all(r["status"] == "finished" for r in rows)
    for r in rows:
        t0, t1 = _assert_iso_utc(r["started_at"]), _assert_iso_utc(r["ended_at"])
        assert t0 <= t1
        assert t0.timestamp() == pytest.approx(float(r["started_at_unix"]), abs=1e-6)
        assert t1.timestamp() == pytest.approx(float(r["ended_at_unix"]), abs=1e-6)
        assert abs(time.time() - t0.timestamp()) < 300
    steps = list(csv.DictReader((tmp_path / "steps.csv").open()))
    assert list(steps[0]) == STEP_COLUMNS and STEP_COLUMNS[-1] == "t_unix"
    assert len(steps) == 15
    for s in steps:
        assert _assert_iso_utc(s["t"]).timestamp() == pytest.approx(float(s["t_unix"]), abs=1e-6)

    with pytest.raises(RecordingError, match="read-only"):
        SessionStore(db, readonly=True).start_session("s2", "x", "expert", "never")


def test_export_after_the_writer_is_killed_sees_every_committed_row(tmp_path):
    db = tmp_path / "rec.db"
    proc = _record(db, "stay")
    try:
        live = tmp_path / "live.csv"
        res = _cli("export", "--db", str(db), "--out", str(live), "--steps")  # while the writer holds it
        assert res.returncode == 0, res.stderr
        assert len(list(csv.DictReader(live.open()))) == 15
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    wal = tmp_path / "rec.db-wal"
    assert wal.exists() and wal.stat().st_size > 0  # the committed rows are (partly) only in the WAL
    before = _fingerprint(db, wal)
    res = _cli("export", "--db", str(db), "--out", str(tmp_path / "steps.csv"), "--steps")
    assert res.returncode == 0, res.stderr
    res = _cli("export", "--db", str(db), "--out", str(tmp_path / "episodes.csv"))
    assert res.returncode == 0, res.stderr
    assert _fingerprint(db, wal) == before  # nothing checkpointed, nothing marked interrupted
    steps = list(csv.DictReader((tmp_path / "steps.csv").open()))
    assert len(steps) == 15 and {s["episode_index"] for s in steps} == {"0", "1", "2"}
    episodes = list(csv.DictReader((tmp_path / "episodes.csv").open()))
    assert [(r["episode_index"], r["status"]) for r in episodes] == [("0", "finished"), ("1", "finished")]


def test_export_of_a_file_that_is_not_a_recording_fails_in_one_line(tmp_path):
    junk = tmp_path / "notes.db"
    junk.write_text("these are not the recordings you are looking for\n" * 200)
    other = tmp_path / "other.db"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE things (x)")
    con.commit()
    con.close()
    missing = tmp_path / "missing.db"
    for path, reason in ((junk, "not an askhelp recording"), (other, "not an askhelp recording"),
                         (missing, "no such recording")):
        before = _fingerprint(path) if path.exists() else None
        for cmd in (["export", "--db", str(path), "--out", str(tmp_path / "x.csv")],
                    ["replay", "--db", str(path), "--session", "s1", "--episode", "0"]):
            res = _cli(*cmd)
            assert res.returncode == 1, (cmd, res.stderr)
            lines = res.stderr.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith("error: ") and reason in lines[0], res.stderr
        assert (_fingerprint(path) if path.exists() else None) == before
    assert not missing.exists() and not (tmp_path / "x.csv").exists()


# -- (c) an error in the session loop ----------------------------------------------------------

BROKEN = """
format: askhelp-scenario/1
name: walled-goal
split: val
scene:
  size: [10.0, 8.0]
  walls:
    - [[0, 0], [10, 0]]
    - [[10, 0], [10, 8]]
    - [[10, 8], [0, 8]]
    - [[0, 8], [0, 0]]
    - [[8.0, 6.0], [9.0, 6.0]]
    - [[9.0, 6.0], [9.0, 7.0]]
    - [[9.0, 7.0], [8.0, 7.0]]
    - [[8.0, 7.0], [8.0, 6.0]]
episodes:
  - {start: [1.0, 1.0], start_heading_deg: 0, goal: [3.0, 1.0]}
  - {start: [1.0, 1.0], start_heading_deg: 0, goal: [8.5, 6.5]}
"""
"""The second episode's goal is free space walled in on all sides: the file loads (the
loader checks form, not reachability), and the episode fails when the session loop
starts it, as a scenario edited by hand can."""


@pytest.mark.slow
@pytest.mark.browser
def test_session_loop_error_is_logged_with_traceback_and_shown(tmp_path):
    from app.scenarios.loader import load_scenario
    from app.scenarios.sampling import select_episodes

    scenario = tmp_path / "walled-goal.yaml"
    scenario.write_text(BROKEN)
    eps = load_scenario(scenario).episodes
    seed = next(s for s in range(50) if select_episodes(eps, 2, s)[0][0].episode_id == eps[0].episode_id)
    db = tmp_path / "broken.db"
    with console(tmp_path, gate="never", agent="expert", episodes=2, step_rate=30, scenario=scenario, db=db,
                 extra=["--seed", str(seed)]) as c, browser() as b:
        page = open_console_page(b, c)
        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: s["status"] == "stopped", timeout=60, what="the session loop to fail")
        assert st["error"].startswith("ScenarioError: ") and "is not reachable" in st["error"]
        assert st["last_episode"]["status"] == "finished"  # the first episode was played to its end
        page.wait_for_function("!document.querySelector('#askhelp-error').hidden", timeout=15000)
        assert "is not reachable" in page.inner_text("#askhelp-error")
        log = log_file_beside(db).read_text()
        assert log_file_beside(db) == tmp_path / "broken.log"
    assert "askhelp console: open http://127.0.0.1:" in log  # the start-up lines, in the file too
    assert "ERROR app.console.robot.session_state" in log and "the session loop failed" in log
    assert "Traceback (most recent call last)" in log and "ScenarioError: episode" in log
    stamp = log.splitlines()[0].split(" ", 1)[0]
    assert _assert_iso_utc(stamp)


# -- (e) the global --log-level ------------------------------------------------------------------

def test_log_level_option(tmp_path):
    db = tmp_path / "rec.db"
    _record(db, "close").wait(timeout=30)
    res = _cli("--log-level", "debug", "export", "--db", str(db), "--out", str(tmp_path / "x.csv"))
    assert res.returncode == 0, res.stderr
    assert "debug: app.console.recording.store: opened" in res.stderr and "read-only" in res.stderr
    assert res.stdout.startswith("wrote ")  # logs stay off stdout
    res = _cli("--log-level", "warning", "export", "--db", str(db), "--out", str(tmp_path / "x.csv"))
    assert res.returncode == 0 and "debug:" not in res.stderr
    res = _cli("--log-level", "loud", "scenarios", "validate", str(EXAMPLE))
    assert res.returncode == 2 and "Traceback" not in res.stderr
