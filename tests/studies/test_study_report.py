"""The study report (``askhelp study report``, ``GET /api/studies/{name}/report``).

A scripted four-participant study whose answer is known (the operator drives every
step under one condition, a random walker under the other) is run through the real
console server and its real recording; the report's summary.csv must equal an
independent computation from ``askhelp export``, and the page must render in Chromium.
A study in progress, with a crash and a participant who has not started, is recorded
headless into a real SQLite file; damaged recordings and degenerate statistics get
messages, never tracebacks.
"""

from __future__ import annotations

import io
import shutil
import sqlite3
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from app.console.recording.store import SessionStore
from app.episode.records import EpisodeRecord
from app.studies import stats
from app.studies.analysis import SUMMARY_COLUMNS, StudyNotRecorded
from app.studies.protocol import load_protocol
from app.studies.report import build_report
from tests.console_harness import EXAMPLE, REPO, ScriptedOperator, browser, console
from tests.study_recording import record_participant

PROTOCOL = f"""
format: askhelp-study/1
name: knownanswer
scenario: {EXAMPLE}
episodes: 2
seed: 3
conditions:
  - {{name: manual, gate: always, agent: expert}}
  - {{name: robot, gate: never, agent: random}}
order: latin-square
participants: [p1, p2, p3, p4]
"""
"""Under ``manual`` the operator drives every step and reaches the goal; under ``robot``
a uniform random walker (``stop`` included) drives alone and never does."""


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *map(str, args)], capture_output=True, text=True,
                          cwd=REPO, timeout=300)


def independent_summary(export_csv: str) -> pd.DataFrame:
    """summary.csv computed again from the per-episode export, with pandas: finished
    attempts only; per participant and condition the mean of each metric (response
    time pooled over answered help requests); then over participants the mean, the
    sample sd, and the percentile bootstrap of stats.bootstrap_mean's documented
    procedure (participants in id order, a fresh default_rng(0), 10,000 resamples)."""
    df = pd.read_csv(io.StringIO(export_csv))
    fin = df[df.status == "finished"].copy()
    fin["success"] = fin.success.astype(float)
    fin["weighted"] = fin.mean_response_s * fin.help_responses
    by = fin.groupby(["condition", "participant"])
    per = by.agg(success=("success", "mean"), spl=("spl", "mean"), interaction_rate=("interaction_rate", "mean"),
                 handovers=("help_requests", "mean"), operator_seconds=("operator_seconds", "mean"),
                 n=("success", "size"))
    answered = fin[fin.help_responses > 0].groupby(["condition", "participant"])
    per["response_s"] = answered.weighted.sum() / answered.help_responses.sum()
    per["n_response"] = answered.size()
    rows = []
    for cond in ("manual", "robot"):
        for metric in ("success", "spl", "interaction_rate", "handovers", "operator_seconds", "response_s"):
            sub = per.loc[cond] if cond in per.index.get_level_values(0) else per.iloc[:0]
            vals = sub[metric].dropna().sort_index()
            n_eps = sub.loc[vals.index, "n_response" if metric == "response_s" else "n"].sum()
            x = vals.to_numpy(float)
            low = high = np.nan
            if len(x) > 1:
                idx = np.random.default_rng(0).integers(0, len(x), size=(10_000, len(x)))
                low, high = np.percentile(x[idx].mean(axis=1), [2.5, 97.5])
            rows.append({"condition": cond, "metric": metric, "mean": x.mean() if len(x) else np.nan,
                         "ci_low": low, "ci_high": high, "n_participants": len(x), "n_episodes": int(n_eps),
                         "sd": x.std(ddof=1) if len(x) > 1 else np.nan})
    return pd.DataFrame(rows)


@pytest.mark.slow
@pytest.mark.browser
def test_a_scripted_study_through_the_server_gives_the_known_answer(tmp_path):
    studies = tmp_path / "studies"
    studies.mkdir()
    proto = studies / "knownanswer.yaml"
    proto.write_text(PROTOCOL)
    db, out = tmp_path / "study.db", tmp_path / "report"
    with console(tmp_path, scenario=None, db=db, step_rate=30,
                 extra=["--protocol", str(proto), "--participant", "p1", "--studies", str(studies)]) as c:
        op = ScriptedOperator(c, EXAMPLE)
        for k, who in enumerate(("p1", "p2", "p3", "p4")):
            if k:
                r = c.post("/api/coordinator/session", json={"protocol": "knownanswer", "participant": who})
                assert r.status_code == 200, r.text
            assert c.post("/api/session/start").status_code == 200
            op.drive(lambda s: s["status"] == "finished", timeout=240)

        # the command line reads the live recording (read-only) while the console holds it
        res = _cli("study", "report", "--db", db, "--study", "knownanswer", "--out", out, "--protocol", proto)
        assert res.returncode == 0, res.stderr
        assert "16 finished episode(s) from 4 of 4 participant(s); 0 planned episode(s) missing" in res.stdout
        res = _cli("export", "--db", db, "--study", "knownanswer", "--out", tmp_path / "episodes.csv")
        assert res.returncode == 0, res.stderr

        page = c.http.get("/api/studies/knownanswer/report", timeout=180)  # built on demand: seconds, more on a busy machine
        assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
        assert page.text == (out / "report.html").read_text()  # the same bytes from the page and the CLI
        missing = c.http.get("/api/studies/nosuch/report")
        assert missing.status_code == 404 and "no sessions of study 'nosuch'" in missing.json()["detail"]

        with browser() as b:
            coordinator = b.new_page()
            coordinator.goto(c.url + "/coordinator")
            coordinator.wait_for_function("document.getElementById('report').getAttribute('href') !== '#'")
            href = coordinator.get_attribute("#report", "href")
            assert href == "/api/studies/knownanswer/report"
            report = b.new_page(viewport={"width": 1200, "height": 900})
            errors: list[str] = []
            report.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            report.on("pageerror", lambda e: errors.append(str(e)))
            report.goto(c.url + href)
            report.wait_for_load_state("load")
            images = report.evaluate("[...document.images].map(i => i.complete && i.naturalWidth > 0)")
            assert images == [True, True]  # the condition plot and the response times, embedded
            assert report.locator("h1").inner_text() == "Study report: knownanswer"
            report.screenshot(path=str(tmp_path / "study-report.png"), full_page=True)
            assert not errors, errors

    got = pd.read_csv(out / "summary.csv")
    assert list(got.columns) == SUMMARY_COLUMNS
    want = independent_summary((tmp_path / "episodes.csv").read_text())
    assert list(zip(got.condition, got.metric, strict=True)) == list(zip(want.condition, want.metric, strict=True))
    for col in ("mean", "ci_low", "ci_high", "sd"):
        assert np.allclose(got[col].to_numpy(float), want[col].to_numpy(float), atol=2e-6, equal_nan=True), col
    for col in ("n_participants", "n_episodes"):
        assert got[col].tolist() == want[col].tolist(), col

    s = got.set_index(["condition", "metric"])
    assert s.loc[("manual", "success"), "ci_low"] > s.loc[("robot", "success"), "ci_high"]  # the known answer
    assert s.loc[("manual", "success"), "mean"] == 1.0 and s.loc[("robot", "success"), "mean"] == 0.0
    assert s.loc[("manual", "operator_seconds"), "ci_low"] > s.loc[("robot", "operator_seconds"), "ci_high"]
    assert s.loc[("manual", "response_s"), "n_participants"] == 4
    assert s.loc[("robot", "response_s"), "n_participants"] == 0  # the robot never asked

    html = (out / "report.html").read_text()
    assert "Complete: 4 participant(s), 16 finished episode(s)" in html
    # every participant differs by the same +100 points: the exact test's smallest p for n = 4
    assert "Wilcoxon signed-rank, exact by sign flips (tied ranks)" in html and "0.125" in html
    assert "no two-sided p below 0.125 is possible" in html
    # the mixed model cannot be fitted to outcomes without variance: a note, not a traceback
    assert "cannot be fitted (singular)" in html
    assert "no participant has values under both conditions" in html  # response time: the robot never asked


def _protocol(tmp_path, text: str = PROTOCOL):
    path = tmp_path / "knownanswer.yaml"
    path.write_text(text)
    return load_protocol(path)


def test_a_study_in_progress_says_what_is_missing_and_leaves_crashed_attempts_out(tmp_path):
    proto = _protocol(tmp_path)
    db = tmp_path / "study.db"
    store = SessionStore(db)
    record_participant(store, proto, "p1")
    # p2 (robot, then manual): three episodes finished, the fourth cut short by a crash after 2 steps
    record_participant(store, proto, "p2", episodes=3, crash_after_steps=2)
    # a participant the protocol does not list, with a name a browser would run
    odd = "<img src=x onerror=alert(1)>"
    store.start_session("odd", str(proto.scenario_path), "expert", "always", odd, "knownanswer",
                        [{"episode_id": "small-flat/0", "condition": "manual", "block": 0}])
    store.start_episode("odd", 0, "small-flat/0", "manual", 0)
    store.finish_episode("odd", 0, 1, EpisodeRecord("small-flat/0", "small-flat", "val", 0, "expert", "always",
                                                    "human", success=True, spl=0.5, steps=40, human_steps=40,
                                                    interaction_rate=1.0, help_requests=1, operator_seconds=24.3))
    store.close()

    ro = SessionStore.open_readonly(db)
    try:
        report = build_report(ro, "knownanswer", proto)
        bare = build_report(ro, "knownanswer")  # without the protocol: only who is recorded
        with pytest.raises(StudyNotRecorded, match="no sessions of study 'other'"):
            build_report(ro, "other")
    finally:
        ro.close()
    status = {p.participant: p for p in report.analysis.data.participants}
    assert [status[p].finished for p in ("p1", "p2", "p3", "p4")] == [4, 3, 0, 0]
    assert status["p2"].interrupted == 1 and len(status["p2"].missing) == 1
    assert status["p2"].missing[0][1] == "manual" and status["p2"].sequence == ("robot", "manual")
    assert not status["p3"].started and len(status["p3"].missing) == 4
    assert status[odd].finished == 1
    assert "p3" not in {p.participant for p in bare.analysis.data.participants}
    assert any("no protocol file" in n for n in bare.analysis.notes)

    summary = {(r["condition"], r["metric"]): r for r in report.analysis.summary}
    manual = summary[("manual", "success")]
    assert manual["n_participants"] == 3 and manual["n_episodes"] == 2 + 1 + 1  # the crashed attempt is not in
    html = report.html
    assert "In progress" in html and "not started" in html and "1 cut short by a crash" in html
    assert "1 attempt(s) cut short by a crash are left out" in html
    assert "manual: 1" in html  # p2's missing episode, by condition
    assert "&lt;img src=x onerror=alert(1)&gt;" in html and odd not in html

    res = _cli("study", "report", "--db", db, "--study", "knownanswer", "--out", tmp_path / "out", "--protocol",
               tmp_path / "knownanswer.yaml")
    assert res.returncode == 0, res.stderr
    assert "8 finished episode(s) from 3 of 5 participant(s); 9 planned episode(s) missing, 1 attempt(s) left out" \
        in res.stdout
    assert (tmp_path / "out" / "report.html").read_text() == html


def test_a_damaged_or_empty_recording_gets_a_message_not_a_traceback(tmp_path):
    proto = _protocol(tmp_path)
    good = tmp_path / "good.db"
    store = SessionStore(good)
    record_participant(store, proto, "p1", episodes=2)
    store.close()
    empty = tmp_path / "empty.db"
    SessionStore(empty).close()  # a recording with nothing in it
    junk = tmp_path / "junk.db"
    junk.write_bytes(bytes(range(256)) * 16)
    truncated = tmp_path / "truncated.db"
    truncated.write_bytes(good.read_bytes()[: len(good.read_bytes()) // 2])
    broken_row = tmp_path / "broken-row.db"
    shutil.copy(good, broken_row)
    with sqlite3.connect(broken_row) as db:
        db.execute("UPDATE episodes SET row_json = '{not json' WHERE episode_index = 1")
    cases = [
        (tmp_path / "nowhere.db", "no such recording"),
        (junk, "not an askhelp recording"),
        (truncated, "database disk image is malformed"),
        (empty, "no sessions of study 'knownanswer' (it holds no study sessions)"),
        (broken_row, "the recording is damaged and cannot be read"),
    ]
    for db, message in cases:
        res = _cli("study", "report", "--db", db, "--study", "knownanswer", "--out", tmp_path / "out")
        assert res.returncode == 1, (db, res.stdout, res.stderr)
        assert message in res.stderr and "Traceback" not in res.stderr, (db, res.stderr)
    assert not (tmp_path / "out").exists()


# -- the statistics on degenerate data -------------------------------------------------------

def test_degenerate_data_gives_notes_instead_of_p_values():
    assert stats.wilcoxon_paired([], []).note == "no participant has values under both conditions"
    zero = stats.wilcoxon_paired([0.5, 0.5, 0.5], [0.5, 0.5, 0.5])
    assert zero.p is None and "differences are zero" in zero.note
    same = stats.wilcoxon_paired([1, 1, 1, 1], [0, 0, 0, 0])
    assert same.p == pytest.approx(0.125) and "tied ranks" in same.test and "only their sign" in same.note
    exact = stats.wilcoxon_paired([3, 5, 9, 2, 4, 8, 7], [1, 2, 3, 2.5, 0, 1, 2])
    assert exact.test == "Wilcoxon signed-rank, exact" and exact.p == pytest.approx(0.03125)

    one = stats.bootstrap_mean([0.7])
    assert one.value == 0.7 and one.lo is None and "one participant" in one.note
    assert stats.bootstrap_mean([]).value is None
    again = [stats.bootstrap_mean([0.2, 0.4, 0.9, 0.5]) for _ in range(2)]
    assert again[0] == again[1] and again[0].lo < 0.5 < again[0].hi  # fixed seed: the same interval

    singular = stats.mixed_success(["a", "a", "b", "b"], ["x", "y", "x", "y"], [1, 0, 1, 0], "y", "x")
    assert singular.p is None and singular.estimate == 1.0 and "singular" in singular.note
    alone = stats.mixed_success(["a", "a"], ["x", "y"], [1, 0], "y", "x")
    assert alone.p is None and "fewer than two participants" in alone.note
    rng = np.random.default_rng(1)
    people = [f"p{i}" for i in range(6) for _ in range(12)]
    conds = ["x", "y"] * 36
    success = [float(rng.random() < (0.8 if c == "x" else 0.3)) for c in conds]
    fit = stats.mixed_success(people, conds, success, "y", "x")
    assert fit.p is not None and 0.2 < fit.estimate < 0.8 and "Wald z with 6 participants" in fit.note

    flat = stats.repeated_measures([[1, 1, 1], [1, 1, 1], [1, 1, 1]], ["1st", "2nd", "3rd"])
    assert flat.p is None and "same value at every level" in flat.note
    assert stats.holm([0.01, None, 0.04]) == [pytest.approx(0.02), None, pytest.approx(0.04)]
