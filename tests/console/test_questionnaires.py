"""Questionnaires in study sessions: NASA-TLX, SUS and custom items, from the protocol to the
page, the recording, the export and the report. Scores are checked against hand-worked
examples and against a computation written here from the recorded answers (sqlite3,
not the project's code); the page is driven in real Chromium with the keyboard; a real
console process is SIGKILLed with a questionnaire open."""

from __future__ import annotations

import csv
import html
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from app.studies.protocol import StudyError, load_protocol
from app.studies.questionnaires import (
    AnswerError,
    Questionnaire,
    QuestionnaireSpec,
    Schedule,
    raw_tlx,
    sus_score,
    weighted_tlx,
)
from tests.console_harness import EXAMPLE, REPO, ScriptedOperator, browser, console, in_process_console

TLX = ("mental", "physical", "temporal", "performance", "effort", "frustration")


def _protocol(tmp_path: Path, questionnaires: str, conditions: str | None = None, name: str = "qstudy") -> Path:
    conditions = conditions or ("  - {name: first, gate: never, agent: expert}\n"
                                "  - {name: second, gate: never, agent: expert}\n")
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"format: askhelp-study/1\nname: {name}\nscenario: {EXAMPLE}\nepisodes: 1\nseed: 0\n"
                    f"conditions:\n{conditions}order: fixed\nquestionnaires:\n{questionnaires}")
    return path


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True, cwd=REPO,
                          timeout=300)


# -- scoring, by hand -----------------------------------------------------------------------

@pytest.mark.parametrize("ratings, score", [
    ([3] * 10, 50.0),  # odd items (3-1) x 5 = 10, even items (5-3) x 5 = 10: 20 x 2.5
    ([5, 1] * 5, 100.0),  # best possible: 4 x 5 + 4 x 5 = 40
    ([1, 5] * 5, 0.0),
    ([4, 2, 4, 1, 5, 2, 4, 2, 4, 1], 82.5),  # odd 3+3+4+3+3 = 16, even 3+4+3+3+4 = 17: 33 x 2.5
    ([2, 4, 3, 3, 2, 4, 3, 5, 2, 4], 30.0),  # odd 1+2+1+2+1 = 7, even 1+2+1+0+1 = 5: 12 x 2.5
])
def test_sus_score_matches_hand_worked_examples(ratings, score):
    assert sus_score(ratings) == score
    with pytest.raises(ValueError):
        sus_score(ratings[:9])


def test_raw_and_weighted_tlx_match_hand_worked_examples():
    ratings = dict(zip(TLX, (50, 10, 35, 20, 45, 5), strict=True))
    assert raw_tlx(ratings) == pytest.approx(165 / 6)  # 27.5
    weights = dict(zip(TLX, (5, 0, 3, 2, 4, 1), strict=True))  # how often each won its 5 comparisons
    # (50*5 + 10*0 + 35*3 + 20*2 + 45*4 + 5*1) / 15 = (250 + 105 + 40 + 180 + 5) / 15 = 580 / 15
    assert weighted_tlx(ratings, weights) == pytest.approx(580 / 15)
    with pytest.raises(ValueError, match="sum to 15"):
        weighted_tlx(ratings, {**weights, "mental": 4})
    # the weighted form asks the 15 comparisons as choice items and scores them the same way
    q = Questionnaire.from_spec(QuestionnaireSpec(id="tlx", builtin="nasa-tlx", after="condition", weighted=True))
    names = {"mental": "Mental demand", "physical": "Physical demand", "temporal": "Temporal demand",
             "performance": "Performance", "effort": "Effort", "frustration": "Frustration"}
    order = {s: k for k, s in enumerate(("mental", "effort", "temporal", "performance", "frustration", "physical"))}
    answers = {**ratings}
    for item in q.items[6:]:
        a, b = item.id.split("-")[1:]
        answers[item.id] = names[a] if order[a] < order[b] else names[b]  # the earlier in `order` wins
    recorded = q.check(answers)
    assert q.scores(recorded) == {"raw_tlx": pytest.approx(27.5), "weighted_tlx": pytest.approx(580 / 15)}


def test_answers_are_checked_item_by_item():
    q = Questionnaire.from_spec(QuestionnaireSpec.model_validate({
        "id": "mine", "after": "condition", "items": [
            {"id": "trust", "type": "likert", "text": "I trusted the robot", "scale": 7, "low": "no", "high": "yes"},
            {"id": "pick", "type": "choice", "text": "Which?", "options": ["A", "B"]},
            {"id": "why", "type": "text", "text": "Why?", "optional": True},
            {"id": "load", "type": "rating", "text": "How hard?"}]}))
    assert q.check({"trust": 7, "pick": "B", "load": 35}) == {"trust": 7, "pick": "B", "why": None, "load": 35}
    with pytest.raises(AnswerError) as err:
        q.check({"trust": 8, "pick": "C", "load": 33, "stray": 1})
    assert err.value.problems == {"stray": "not an item of this questionnaire", "trust": "expected 1 to 7",
                                  "pick": "not one of the options", "load": "expected 0 to 100 in steps of 5"}
    with pytest.raises(AnswerError) as err:
        q.check({"trust": True, "why": "x" * 2001})
    assert set(err.value.problems) == {"trust", "pick", "why", "load"}


def test_schedule_asks_after_each_condition_each_block_and_the_session():
    specs = [QuestionnaireSpec(id="tlx", builtin="nasa-tlx", after="condition"),
             QuestionnaireSpec(id="sus", builtin="sus", after="session"),
             QuestionnaireSpec.model_validate({"id": "pref", "after": "block", "items": [
                 {"id": "p", "type": "choice", "text": "Which did you prefer?", "options": ["a", "b"]}]})]
    s = Schedule.build([(0, "a"), (0, "a"), (0, "b"), (1, "b"), (1, "a")], [Questionnaire.from_spec(q) for q in specs])
    assert [d.key for d in s.due] == ["tlx@b0:a", "tlx@b0:b", "pref@b0", "tlx@b1:b", "tlx@b1:a", "pref@b1",
                                      "sus@session"]
    assert [d.key for d in s.before(2)] == ["tlx@b0:a", "tlx@b0:b", "pref@b0"]
    assert Schedule.from_json(s.to_json()) == s  # what a resumed session rebuilds from the recording


@pytest.mark.parametrize("questionnaires, where, reason", [
    ("  - {id: tlx, builtin: nasa-tlx2, after: condition}\n", "questionnaires[0].builtin",
     "unknown built-in questionnaire 'nasa-tlx2'"),
    ("  - id: trust\n    after: condition\n    items:\n      - {id: t, type: likert, text: I trusted it, low: never, "
     "high: always}\n", "questionnaires[0].items[0]", "a likert item needs a scale"),
    ("  - {id: tlx, builtin: nasa-tlx, after: condition}\n  - {id: tlx, builtin: sus, after: session}\n",
     "questionnaires", "ids repeat: tlx"),
    ("  - id: trust\n    after: condition\n    items:\n      - {id: t, type: text, text: a}\n"
     "      - {id: t, type: text, text: b}\n", "questionnaires[0]", "item ids repeat: t"),
    ("  - {id: sus, builtin: sus, after: session, weighted: true}\n", "questionnaires[0]",
     "only nasa-tlx has a weighted form"),
    ("  - {id: tlx, builtin: nasa-tlx, after: episode}\n", "questionnaires[0].after", "'condition', 'block' or "
                                                                                      "'session'"),
    ("  - id: pick\n    after: session\n    items:\n      - {id: p, type: choice, text: one, options: [a]}\n",
     "questionnaires[0].items[0]", "at least two options"),
])
def test_malformed_questionnaires_are_rejected_with_file_field_and_reason(tmp_path, questionnaires, where, reason):
    path = _protocol(tmp_path, questionnaires)
    with pytest.raises(StudyError) as err:
        load_protocol(path)
    msg = str(err.value)
    assert str(path) in msg and where in msg and reason in msg, msg
    res = _cli("study", "validate", str(path))
    assert res.returncode != 0 and "Traceback" not in res.stderr and reason in res.stderr, res.stderr


# -- the console, in process ------------------------------------------------------------------

def test_the_next_condition_waits_for_the_questionnaire_and_a_page_is_recorded_once(tmp_path):
    path = _protocol(tmp_path, "  - {id: tlx, builtin: nasa-tlx, after: condition}\n")
    db = tmp_path / "q.db"
    with in_process_console(tmp_path, scenario=None, db=db, step_rate=30, protocol=path, participant="p1",
                            studies=tmp_path) as c:
        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: s.get("questionnaire"), what="the first questionnaire", timeout=90)
        q = st["questionnaire"]
        assert (q["key"], q["condition"], q["number"], q["of"]) == ("tlx@b0:first", "first", 1, 2)
        assert [i["id"] for i in q["items"]] == list(TLX)
        assert st["status"] == "paused" and st["pause_reason"].startswith("questionnaire")
        # the page's Resume cannot skip it, and a page with items missing is refused, nothing written
        c.post("/api/session/resume")
        assert c.state()["status"] == "paused" and c.state()["condition"] == "first"
        r = c.post("/api/questionnaire", json={"key": q["key"], "answers": {"mental": 50, "physical": 12}})
        assert r.status_code == 422
        assert r.json()["problems"] == {"physical": "expected 0 to 100 in steps of 5", "temporal": "required",
                                        "performance": "required", "effort": "required", "frustration": "required"}
        assert c.post("/api/questionnaire", json={"key": "tlx@b0:second", "answers": {}}).status_code == 409
        time.sleep(0.5)
        assert c.state()["condition"] == "first"  # still waiting
        with sqlite3.connect(db) as raw:
            assert raw.execute("SELECT COUNT(*) FROM questionnaire_pages").fetchone()[0] == 0
        answers = dict(zip(TLX, (50, 10, 35, 20, 45, 5), strict=True))
        r = c.post("/api/questionnaire", json={"key": q["key"], "answers": answers})
        assert r.status_code == 200 and r.json() == {"key": q["key"], "recorded": True, "written": True}
        again = c.post("/api/questionnaire", json={"key": q["key"], "answers": answers})  # a double click
        assert again.status_code == 200 and again.json()["written"] is False
        st = c.wait_for(lambda s: (s.get("questionnaire") or {}).get("key") == "tlx@b0:second",
                        what="the second questionnaire", timeout=90)
        r = c.post("/api/questionnaire", json={"key": "tlx@b0:second", "answers": {k: 100 for k in TLX}})
        assert r.status_code == 200
        c.wait_for(lambda s: s["status"] == "finished", what="the session to finish", timeout=90)
    with sqlite3.connect(db) as raw:
        assert raw.execute("SELECT due_key, COUNT(*) FROM questionnaire_pages GROUP BY due_key ORDER BY 1").fetchall() \
            == [("tlx@b0:first", 1), ("tlx@b0:second", 1)]
        assert raw.execute("SELECT COUNT(*) FROM questionnaire_answers").fetchone()[0] == 12


# -- a participant in Chromium, the export and the report --------------------------------------

def _answer_by_keyboard(page, picks: list[int], submit: bool = True) -> None:
    """Answer radio-button items in order with the keyboard alone: Space picks the first
    choice, each ArrowRight the next one, Tab goes on (finally to the Submit button)."""
    for j in picks:
        page.keyboard.press("Space")
        for _ in range(j):
            page.keyboard.press("ArrowRight")
        page.keyboard.press("Tab")
    if submit:
        page.keyboard.press("Enter")


def _independent_scores(db: Path) -> dict[str, dict[str, float]]:
    """Every page's scores, from the raw answers in the file, by the instruments' rules."""
    out: dict[str, dict[str, float]] = {}
    with sqlite3.connect(db) as raw:
        rows = raw.execute("SELECT a.due_key, a.item, a.value, p.kind FROM questionnaire_answers a JOIN "
                           "questionnaire_pages p ON p.fleet = a.fleet AND p.due_key = a.due_key").fetchall()
    pages: dict[str, dict] = {}
    for key, item, value, kind in rows:
        pages.setdefault(key, {"kind": kind})[item] = int(value)
    for key, p in pages.items():
        if p["kind"] == "nasa-tlx":
            out[key] = {"raw_tlx": sum(p[s] for s in TLX) / 6}
        elif p["kind"] == "sus":
            out[key] = {"sus": 2.5 * sum((p[f"sus{k}"] - 1) if k % 2 else (5 - p[f"sus{k}"]) for k in range(1, 11))}
    return out


@pytest.mark.slow
@pytest.mark.browser
def test_a_participant_answers_tlx_after_each_condition_and_sus_at_the_end_in_chromium(tmp_path):
    conditions = ("  - {name: robot, gate: never, agent: expert}\n"
                  "  - {name: manual, gate: always, agent: expert}\n")
    path = _protocol(tmp_path, "  - {id: tlx, builtin: nasa-tlx, after: condition}\n"
                               "  - {id: sus, builtin: sus, after: session}\n", conditions)
    db = tmp_path / "q.db"
    tlx1, tlx2, sus = [10, 2, 7, 4, 9, 1], [16, 4, 12, 8, 14, 6], [3, 1, 3, 0, 4, 1, 3, 1, 3, 0]
    with console(tmp_path, scenario=None, db=db, step_rate=30,
                 extra=["--protocol", str(path), "--participant", "p1"]) as c, browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 900})
        page.goto(c.url + "/")
        page.wait_for_function("window.askhelpState !== undefined", timeout=90000)
        assert c.post("/api/session/start").status_code == 200
        page.wait_for_selector("#askhelp-questionnaire:not([hidden]) legend", timeout=90000)
        assert "NASA" in page.inner_text("#askhelp-questionnaire h2")
        # three of six answered, then Submit: refused on the page, nothing sent on, the robot waits
        _answer_by_keyboard(page, tlx1[:3], submit=False)
        for _ in range(3):
            page.keyboard.press("Tab")  # past the three unanswered groups to the Submit button
        page.keyboard.press("Enter")
        page.wait_for_selector(".askhelp-q-item[data-problem='true']")
        marked = page.eval_on_selector_all(".askhelp-q-item[data-problem='true']", "els => els.map(e => e.dataset.item)")
        assert marked == ["performance", "effort", "frustration"]
        assert "3 items still need an answer" in page.inner_text(".askhelp-q-status")
        st = c.state()
        assert st["questionnaire"]["key"] == "tlx@b0:robot" and st["status"] == "paused"
        # the focus went to the first missing item: answer the rest there
        _answer_by_keyboard(page, tlx1[3:])
        page.wait_for_function("document.querySelector('#askhelp-questionnaire').dataset.recorded === 'tlx@b0:robot'")
        # the second condition: the operator drives every step (a scripted participant's hands)
        op = ScriptedOperator(c, EXAMPLE)
        op.drive(lambda s: (s.get("questionnaire") or {}).get("key") == "tlx@b0:manual", timeout=120)
        page.wait_for_function("window.askhelpState.questionnaire && "
                               "window.askhelpState.questionnaire.key === 'tlx@b0:manual'")
        page.wait_for_timeout(300)
        _answer_by_keyboard(page, tlx2)
        page.wait_for_function("window.askhelpState.questionnaire && "
                               "window.askhelpState.questionnaire.key === 'sus@session'", timeout=30000)
        page.wait_for_timeout(300)
        assert "System Usability Scale" in page.inner_text("#askhelp-questionnaire h2")
        assert c.state()["fleet_status"] == "paused"  # the session ends only once SUS is answered
        _answer_by_keyboard(page, sus)
        c.wait_for(lambda s: s["status"] == "finished", what="the session to finish", timeout=90)
        page.wait_for_function("document.querySelector('#askhelp-questionnaire').hidden === true")

    expected = {"tlx@b0:robot": {"raw_tlx": 27.5}, "tlx@b0:manual": {"raw_tlx": 50.0}, "sus@session": {"sus": 82.5}}
    assert _independent_scores(db) == expected  # the keys pressed are what the file holds
    out = tmp_path / "q.csv"
    res = _cli("export", "--db", str(db), "--out", str(out), "--questionnaires")
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(out.open()))
    answers = [(r["due_key"], r["item"], r["value"]) for r in rows if r["row"] == "answer"]
    assert answers[:6] == [("tlx@b0:robot", s, str(5 * j)) for s, j in zip(TLX, tlx1, strict=True)]
    assert [a[2] for a in answers if a[0] == "sus@session"] == [str(j + 1) for j in sus]
    scores = {(r["due_key"], r["item"]): float(r["value"]) for r in rows if r["row"] == "score"}
    assert scores == {(k, name): v for k, d in expected.items() for name, v in d.items()}
    assert {r["participant"] for r in rows} == {"p1"} and {r["protocol"] for r in rows} == {"qstudy"}
    assert {r["condition"] for r in rows if r["due_key"].startswith("tlx")} == {"robot", "manual"}

    res = _cli("study", "report", "--db", str(db), "--study", "qstudy", "--protocol", str(path),
               "--out", str(tmp_path / "report"))
    assert res.returncode == 0, res.stderr
    summary = {(r["condition"], r["metric"]): r for r in csv.DictReader((tmp_path / "report" / "summary.csv").open())}
    assert float(summary[("robot", "raw_tlx")]["mean"]) == 27.5
    assert float(summary[("manual", "raw_tlx")]["mean"]) == 50.0
    assert float(summary[("session", "sus")]["mean"]) == 82.5
    page_html = (tmp_path / "report" / "report.html").read_text()
    assert "What participants said" in page_html and "published average" in page_html


# -- a crash with a questionnaire open --------------------------------------------------------

@pytest.mark.slow
@pytest.mark.browser
def test_sigkill_with_a_questionnaire_open_keeps_every_submitted_page_and_resume_asks_the_rest(tmp_path):
    path = _protocol(tmp_path, "  - {id: tlx, builtin: nasa-tlx, after: condition}\n"
                               "  - id: trust\n    after: condition\n    items:\n"
                               "      - {id: trust, type: likert, text: I trusted the robot to ask when it needed "
                               "help, scale: 7, low: Not at all, high: Completely}\n"
                               "      - {id: note, type: text, text: \"Anything else?\", optional: true}\n")
    db = tmp_path / "q.db"
    with console(tmp_path, scenario=None, db=db, step_rate=30,
                 extra=["--protocol", str(path), "--participant", "p1"]) as c, browser() as b:
        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: s.get("questionnaire"), what="the first questionnaire", timeout=90)
        r = c.post("/api/questionnaire", json={"key": "tlx@b0:first", "answers": {k: 40 for k in TLX}})
        assert r.status_code == 200 and r.json()["written"]
        c.wait_for(lambda s: (s.get("questionnaire") or {}).get("key") == "trust@b0:first", what="the second page", timeout=90)
        page = b.new_page(viewport={"width": 1280, "height": 900})
        page.goto(c.url + "/")
        page.wait_for_selector("#askhelp-questionnaire:not([hidden]) legend", timeout=90000)
        assert "I trusted the robot" in page.inner_text("#askhelp-questionnaire")
        sid = st["session_id"]
        c.proc.send_signal(signal.SIGKILL)  # the participant is on the trust page
        c.proc.wait(timeout=10)
    with sqlite3.connect(db) as raw:
        assert raw.execute("SELECT due_key FROM questionnaire_pages").fetchall() == [("tlx@b0:first",)]
        assert raw.execute("SELECT item, value FROM questionnaire_answers ORDER BY position").fetchall() == [
            (s, "40") for s in TLX]

    with console(tmp_path, scenario=None, db=db, step_rate=30, extra=["--resume", "latest"]) as c, browser() as b:
        st = c.state()
        assert st["session_id"] == sid and st["questionnaire"]["key"] == "trust@b0:first"
        page = b.new_page(viewport={"width": 1280, "height": 900})

        def late(route) -> None:  # the questionnaire's script arrives after the page's first push
            time.sleep(2.0)
            route.continue_()

        page.route("**/static/questionnaire.js", late)
        page.goto(c.url + "/")
        page.wait_for_selector("#askhelp-questionnaire:not([hidden]) legend", timeout=90000)
        assert "I trusted the robot" in page.inner_text("#askhelp-questionnaire")
        page.keyboard.press("Space")
        for _ in range(5):
            page.keyboard.press("ArrowRight")  # 6 of 7
        page.keyboard.press("Tab")
        page.keyboard.type("it asked at the doors")
        page.keyboard.press("Tab")
        page.keyboard.press("Enter")
        c.wait_for(lambda s: s.get("questionnaire") is None, what="the trust page to be recorded", timeout=90)
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: (s.get("questionnaire") or {}).get("key") == "tlx@b0:second", what="the next condition", timeout=90)
        assert c.post("/api/questionnaire", json={"key": "tlx@b0:second", "answers": {k: 60 for k in TLX}}).is_success
        c.wait_for(lambda s: (s.get("questionnaire") or {}).get("key") == "trust@b0:second", what="its trust page", timeout=90)
        assert c.post("/api/questionnaire", json={"key": "trust@b0:second", "answers": {"trust": 3}}).is_success
        c.wait_for(lambda s: s["status"] == "finished", what="the session to finish", timeout=90)
    with sqlite3.connect(db) as raw:
        pages = raw.execute("SELECT due_key, COUNT(*) FROM questionnaire_pages GROUP BY due_key ORDER BY 1").fetchall()
        assert pages == [("tlx@b0:first", 1), ("tlx@b0:second", 1), ("trust@b0:first", 1), ("trust@b0:second", 1)]
        answers = dict(raw.execute("SELECT due_key || '/' || item, value FROM questionnaire_answers").fetchall())
        assert len(answers) == 6 + 6 + 2 + 2
        assert answers["trust@b0:first/trust"] == "6" and answers["trust@b0:first/note"] == '"it asked at the doors"'
        assert answers["trust@b0:second/note"] is None
        episodes = raw.execute("SELECT episode_index, status FROM episodes ORDER BY 1, attempt").fetchall()
        assert episodes == [(0, "finished"), (1, "finished")]  # nothing played twice either


# -- the report of a scripted study -------------------------------------------------------------

def test_report_scores_per_condition_with_intervals_and_names_a_missing_questionnaire(tmp_path):
    from app.console.questionnaires.records import QuestionnaireRecords
    from app.console.recording.store import SessionStore
    from app.studies import stats
    from app.studies.report import build_report
    from tests.study_recording import record_study

    path = tmp_path / "q3.yaml"
    path.write_text(f"format: askhelp-study/1\nname: q3\nscenario: {EXAMPLE}\nepisodes: 1\nseed: 0\n"
                    "conditions:\n  - {name: a, gate: never, agent: expert}\n"
                    "  - {name: b, gate: always, agent: expert}\n"
                    "order: latin-square\nparticipants: [p1, p2, p3, p4]\n"
                    "questionnaires:\n  - {id: tlx, builtin: nasa-tlx, after: condition}\n"
                    "  - {id: sus, builtin: sus, after: session}\n")
    proto = load_protocol(path)
    db = record_study(tmp_path / "q3.db", proto)
    with sqlite3.connect(db) as raw:  # p4 never answered SUS
        raw.execute("DELETE FROM questionnaire_answers WHERE due_key = 'sus@session' AND fleet IN "
                    "(SELECT session_id FROM sessions WHERE participant = 'p4')")
        raw.execute("DELETE FROM questionnaire_pages WHERE due_key = 'sus@session' AND participant = 'p4'")
    store = SessionStore.open_readonly(db)
    try:
        report = build_report(store, "q3", proto, "", QuestionnaireRecords(store).pages(protocol="q3"))
    finally:
        store.close()
    q = report.questionnaires
    assert q is not None and q.scores == ["raw_tlx"]
    # independently: each participant's raw TLX per condition from the file, then the documented bootstrap
    with sqlite3.connect(db) as raw:
        got = raw.execute("SELECT p.participant, p.condition, a.item, a.value FROM questionnaire_answers a JOIN "
                          "questionnaire_pages p ON p.fleet = a.fleet AND p.due_key = a.due_key "
                          "WHERE p.kind = 'nasa-tlx'").fetchall()
    per: dict[tuple[str, str], list[int]] = {}
    for who, cond, _, value in got:
        per.setdefault((who, cond), []).append(int(value))
    for cond in ("a", "b"):
        values = np.array([np.mean(per[(w, cond)]) for w in sorted({w for w, _ in per})])
        idx = np.random.default_rng(stats.BOOTSTRAP_SEED).integers(0, len(values), (stats.BOOTSTRAP_RESAMPLES,
                                                                                     len(values)))
        lo, hi = np.percentile(values[idx].mean(axis=1), [2.5, 97.5])
        iv = q.intervals[("raw_tlx", cond)]
        assert (iv.value, iv.lo, iv.hi, iv.n) == (pytest.approx(values.mean()), pytest.approx(lo),
                                                   pytest.approx(hi), 4)
    # the scripted participants drove every step of b and none of a: more workload under b
    assert q.intervals[("raw_tlx", "b")].value > q.intervals[("raw_tlx", "a")].value
    (cmp,) = q.comparisons
    assert (cmp.a, cmp.b, cmp.result.n) == ("a", "b", 4) and cmp.result.test.startswith("Wilcoxon")
    (sus,) = q.overall
    assert sus[0] == "sus" and sus[1] == "session" and sus[2].n == 3
    missing = "questionnaire 'sus' is missing for participant p4, who finished the session"
    assert missing in q.notes and html.escape(missing) in report.html
    assert "raw TLX" in report.html and report.summary_csv.count("raw_tlx") == 2
