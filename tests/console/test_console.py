"""The operator console end to end: real uvicorn + viser servers in their own process,
a real headless Chromium, a real SQLite file."""

from __future__ import annotations

import csv
import io
import sqlite3
import subprocess
import sys
import time

import pytest

from tests.console_harness import FAKE_GAMEPAD, border_color, browser, console, open_console_page

pytestmark = pytest.mark.timeout(300)


def is_red(c):
    return c[0] > 170 and c[1] < 110 and c[2] < 110


def is_blue(c):
    return c[2] > 170 and c[0] < 110


@pytest.mark.slow
@pytest.mark.browser
def test_red_border_while_autonomous_and_input_is_ignored(tmp_path):
    with console(tmp_path, gate="never", step_rate=0.25) as c, browser() as b:
        page = open_console_page(b, c)
        assert c.post("/api/session/start").status_code == 200
        page.wait_for_function("window.askhelpState.status === 'running' && window.askhelpState.steps >= 0")
        page.wait_for_timeout(800)
        assert is_red(border_color(page)), border_color(page)
        assert page.inner_text("#askhelp-mode").startswith("ROBOT DRIVING")
        before = c.state()
        for key in ("ArrowUp", "KeyA", "ArrowRight", "Space"):
            page.keyboard.press(key)
        page.wait_for_timeout(300)
        after = c.state()
        assert after["human_steps"] == 0 and before["human_steps"] == 0
        if after["steps"] == before["steps"]:  # the robot itself did not step in between
            assert after["position"] == before["position"] and after["heading_deg"] == before["heading_deg"]
        assert "ignored" in page.inner_text("#askhelp-note")
        assert c.post("/api/action", json={"action": "move_forward"}).status_code == 409


@pytest.mark.browser
def test_blue_border_and_keyboard_drives_when_help_is_requested(tmp_path):
    with console(tmp_path, gate="always") as c, browser() as b:
        page = open_console_page(b, c)
        c.post("/api/session/start")
        st = c.wait_for(lambda s: s.get("help_requested"), what="help request")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.wait_for_timeout(500)
        assert is_blue(border_color(page)), border_color(page)
        assert page.inner_text("#askhelp-mode").startswith("HELP REQUESTED")
        page.keyboard.press("KeyA")  # turn left: heading changes by 10 degrees
        st2 = c.wait_for(lambda s: s["steps"] == st["steps"] + 1, what="a human step")
        assert st2["human_steps"] == 1
        assert abs(((st2["heading_deg"] - st["heading_deg"]) + 180) % 360 - 180 - 10) < 1e-6
        page.keyboard.press("ArrowUp")
        st3 = c.wait_for(lambda s: s["steps"] == st["steps"] + 2, what="a second human step")
        assert st3["position"] != st2["position"]


@pytest.mark.browser
def test_gamepad_drives_when_help_is_requested(tmp_path):
    with console(tmp_path, gate="always") as c, browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        # A fake standard-mapping gamepad whose d-pad "up" (button 12) the test can press.
        page.add_init_script(FAKE_GAMEPAD)
        page.goto(c.url + "/")
        page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        c.post("/api/session/start")
        st = c.wait_for(lambda s: s.get("help_requested"), what="help request")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.evaluate("window.__pad.buttons[12] = {pressed: true, value: 1}")
        page.wait_for_timeout(120)
        page.evaluate("window.__pad.buttons[12] = {pressed: false, value: 0}")
        st2 = c.wait_for(lambda s: s["steps"] >= st["steps"] + 1, what="a gamepad step")
        assert st2["human_steps"] >= 1 and st2["position"] != st["position"]


@pytest.mark.browser
def test_page_takes_step_rate_bounds_and_keys_from_the_server(tmp_path):
    """The slider's range is the one the API enforces, and the page drives with the key
    map the server hands it (the one the side panel's table is rendered from)."""
    from app.console.settings import STEP_RATE
    from app.console.web import keymap

    with console(tmp_path, gate="always") as c, browser() as b:
        page = open_console_page(b, c)
        hz = c.http.get("/openapi.json").json()["components"]["schemas"]["StepRateBody"]["properties"]["hz"]
        slider = page.eval_on_selector("#askhelp-rate", "e => [parseFloat(e.min), parseFloat(e.max)]")
        assert slider == [hz["minimum"], hz["maximum"]] == [STEP_RATE.min_hz, STEP_RATE.max_hz]
        for edge, code in ((STEP_RATE.max_hz, 200), (STEP_RATE.max_hz + 0.1, 422), (STEP_RATE.min_hz, 200)):
            assert c.http.put("/api/session/step-rate", json={"hz": edge}).status_code == code, edge
        served = page.evaluate("window.ASKHELP.keymap")
        assert served == keymap.for_page()
        turn_right = next(b for b in served["bindings"] if b["action"] == "turn_right")
        c.post("/api/session/start")
        st = c.wait_for(lambda s: s.get("help_requested"), what="help request")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.keyboard.press(turn_right["keys"][-1])
        st2 = c.wait_for(lambda s: s["steps"] == st["steps"] + 1, what="a human step")
        assert st2["human_steps"] == 1
        assert abs(((st2["heading_deg"] - st["heading_deg"]) + 180) % 360 - 180 + 10) < 1e-6


@pytest.mark.slow
@pytest.mark.browser
def test_csv_identical_from_page_api_and_cli(tmp_path):
    with console(tmp_path, gate="always", episodes=2) as c, browser() as b:
        page = open_console_page(b, c)
        c.post("/api/session/start")
        for _ in range(2):  # each episode: a few human steps, then stop
            st = c.wait_for(lambda s: s.get("help_requested"), what="help request")
            idx = st["episode_number"]
            time.sleep(0.3)  # a measurable response time
            for action in ("turn_left", "move_forward", "stop"):
                s0 = c.state()["steps"]
                assert c.post("/api/action", json={"action": action}).status_code == 200
                c.wait_for(lambda s, s0=s0, idx=idx: s["steps"] > s0 or s["episode_number"] != idx
                           or s["status"] == "finished", what=action)
        c.wait_for(lambda s: s["status"] == "finished", what="session end")
        api_csv = c.http.get("/api/episodes.csv").text
        with page.expect_download() as dl:
            page.click("#askhelp-csv")
        page_csv = open(dl.value.path()).read()
        out = tmp_path / "export.csv"
        res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(c.db), "--out", str(out)],
                             capture_output=True, text=True, timeout=60)
        assert res.returncode == 0, res.stderr
        assert api_csv == page_csv == out.read_text()
        rows = list(csv.DictReader(io.StringIO(api_csv)))
        assert len(rows) == 2
        for r in rows:
            assert r["human_steps"] == "3" and r["status"] == "finished"
            assert float(r["mean_response_s"]) >= 0.25 and int(r["help_responses"]) == 1
        mode = sqlite3.connect(c.db).execute("PRAGMA journal_mode").fetchone()[0]
        assert mode == "wal"


def test_token_required_off_loopback(tmp_path):
    with console(tmp_path, gate="always", host="0.0.0.0", token="s3cret-token") as c:
        for path in ("/api/session/start", "/api/action", "/api/session/pause", "/api/session/skip"):
            r = c.http.post(path, json={"action": "move_forward"})
            assert r.status_code == 401, (path, r.status_code)
        assert c.http.get("/api/state").status_code == 401  # off loopback, even watching needs a token
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s.get("help_requested"), what="help request")
        assert c.http.post("/api/action", json={"action": "turn_left"}).status_code == 401
        assert c.post("/api/action", json={"action": "turn_left"}).status_code == 200


def test_bad_requests_get_clear_4xx(tmp_path):
    from tests.console_harness import in_process_console

    with in_process_console(tmp_path, gate="always") as c:
        assert c.post("/api/action", json={"action": "fly"}).status_code == 422
        assert c.post("/api/action", content=b"not json", headers={"content-type": "application/json"}).status_code == 422
        r = c.http.put("/api/session/step-rate", json={"hz": 1000})
        assert r.status_code == 422
        assert c.http.get("/api/health").json()["status"] == "ok"
