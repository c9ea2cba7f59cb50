"""Operator aids, end to end: the goal-bearing dial on the frame (measured from the pixels
Chromium shows), the help-request chime, tab title and desktop notification (observed from
inside the page), the keys overlay, the start view before Start, and the aids in the
protocol, the recording and every CSV export."""

from __future__ import annotations

import csv
import io
import json
import math
import sqlite3
import subprocess
import sys

import cv2
import numpy as np
import pytest

from app.console.drawing.frame import BEARING_ARROW, Dial, FrameSettings
from app.console.recording.store import CONSOLE_COLUMNS, SessionStore
from app.studies.aids import AID_COLUMNS, OperatorAids
from app.studies.protocol import StudyError, load_protocol
from tests.console_harness import EXAMPLE, REPO, border_color, browser, console, open_console_page

pytestmark = pytest.mark.timeout(300)

PROTOCOL = f"""
format: askhelp-study/1
name: aids
scenario: {EXAMPLE}
episodes: [small-flat/000]
seed: 5
conditions:
  - {{name: bearing, gate: always, agent: expert}}
  - {{name: plain, gate: always, agent: expert, operator_aids: {{bearing: false}}}}
order: fixed
blocks: 1
participants: [p1]
"""

NOTICE_PROTOCOL = f"""
format: askhelp-study/1
name: notice
scenario: {EXAMPLE}
episodes: [small-flat/000]
conditions:
  - {{name: drive, gate: always, agent: expert, takeover: "sustained:min=1"}}
order: fixed
participants: [p1]
operator_aids: {{notification: true}}
"""

AUDIO_PROBE = """
window.__audio = [];
const Base = window.AudioContext;
window.AudioContext = class extends Base {
  constructor(...a) { super(...a); window.__ctx = this; }
  createOscillator() {
    const osc = super.createOscillator(), ctx = this, start = osc.start.bind(osc), stop = osc.stop.bind(osc);
    const id = window.__oscillators = (window.__oscillators || 0) + 1;
    osc.start = (...a) => { window.__audio.push({ev: 'start', id, state: ctx.state, t: performance.now()});
                            return start(...a); };
    osc.stop = (...a) => { window.__audio.push({ev: 'stop', id, t: performance.now()}); return stop(...a); };
    osc.addEventListener('ended', () => window.__audio.push({ev: 'ended', id, t: performance.now()}));
    return osc;
  }
};
window.__notes = []; window.__asked = 0;
window.Notification = class {
  constructor(title, opts) { this.title = title; this.closed = false; window.__notes.push(this); }
  close() { this.closed = true; }
  static requestPermission() { window.__asked += 1; window.Notification.permission = 'granted';
                               return Promise.resolve('granted'); }
};
window.Notification.permission = 'default';
document.hasFocus = () => false;  // the operator is looking at another window
"""
"""Records every oscillator the page starts and stops, and stands in for the desktop
notification API (headless Chromium has no notification centre)."""


def _frame(page) -> np.ndarray:
    png = page.locator('img[src^="blob:"]').screenshot()
    return cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(float)


def _arrow_pixels(img: np.ndarray) -> tuple[np.ndarray, Dial]:
    """The dial's pixels of the arrow's colour, as offsets from the dial's centre."""
    s = FrameSettings()
    scale = img.shape[0] / s.display_height
    view_w = round(s.display_height * s.render_width / s.render_height)  # the view, left of the map aid's column
    d = Dial.for_frame(view_w, s.display_height, s.border_px)
    cx, cy, r = d.cx * scale, d.cy * scale, d.radius * scale
    ys, xs = np.mgrid[0:img.shape[0], 0:img.shape[1]]
    near = np.hypot(xs - cx, ys - cy) < 0.95 * r
    amber = np.linalg.norm(img - np.array(BEARING_ARROW, float), axis=2) < 90
    mask = near & amber & (np.hypot(xs - cx, ys - cy) > 0.2 * r)  # the hub tells no direction
    return np.stack([xs[mask] - cx, ys[mask] - cy], axis=1), d


def arrow_angle_deg(img: np.ndarray) -> float:
    """The arrow's direction fitted from the frame's pixels, in the sensor's convention
    (degrees counter-clockwise from straight ahead, which is up): the mean offset of the
    arrow's pixels points from the hub along the shaft towards the head."""
    pts, _ = _arrow_pixels(img)
    assert len(pts) > 40, f"no bearing arrow on the frame ({len(pts)} amber pixels)"
    dx, dy = pts.mean(axis=0)
    return math.degrees(math.atan2(-dx, -dy))


def _angle_gap(a: float, b: float) -> float:
    return abs((a - b + 180) % 360 - 180)


FRAMES = "window.__frames = 0; new MutationObserver(() => window.__frames++).observe(" \
         "document.querySelector('img[src^=\"blob:\"]'), {attributes: true, attributeFilter: ['src']});"


def _act(c, page, action: str) -> dict:
    """One operator action through the API; returns the state once the page shows its frame."""
    n = page.evaluate("window.__frames")
    r = c.post("/api/action", json={"action": action})
    assert r.status_code == 200 and r.json()["recorded"], r.text
    page.wait_for_function(f"window.__frames > {n}", timeout=10000)
    page.wait_for_timeout(150)
    return c.state()


@pytest.mark.slow
@pytest.mark.browser
def test_bearing_arrow_matches_the_sensor_and_is_off_when_the_protocol_says(tmp_path):
    path = tmp_path / "aids.yaml"
    path.write_text(PROTOCOL)
    with console(tmp_path, scenario=None, extra=["--protocol", str(path), "--participant", "p1"]) as c, \
            browser() as b:
        page = open_console_page(b, c)
        # before Start: the first episode's start view, grey-bordered, with its bearing
        st = c.state()
        assert st["status"] == "idle" and st["operator_aids"]["bearing"] is True
        grey = border_color(page)
        assert max(grey) - min(grey) < 20 and 100 < grey[0] < 160, grey
        ready_angle = arrow_angle_deg(_frame(page))
        ep = load_protocol(path).plan("p1")[0].episode
        sensor = math.degrees(math.atan2(ep.goal[1] - ep.start[1], ep.goal[0] - ep.start[0])) - ep.start_heading_deg
        assert _angle_gap(ready_angle, sensor) < 5, (ready_angle, sensor)

        page.evaluate(FRAMES)
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s.get("help_requested"), what="help")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.wait_for_timeout(300)
        # a set of poses all round the dial: turns of 10 degrees, and a few steps forward
        measured = []
        for actions in ([], ["turn_left"] * 4, ["turn_left"] * 5, ["move_forward"] * 2, ["turn_left"] * 7,
                        ["turn_right"] * 14, ["turn_right"] * 6, ["move_forward"], ["turn_right"] * 5):
            for a in actions:
                st = _act(c, page, a)
            st = c.state()
            got = arrow_angle_deg(_frame(page))
            measured.append((got, st["goal_angle_deg"]))
            assert _angle_gap(got, st["goal_angle_deg"]) < 5, (got, st)
        spread = sorted(s for _, s in measured)
        assert spread[-1] - spread[0] > 150, spread  # the poses cover much of the dial, ahead and behind

        # the second condition turns the bearing off: no arrow on its frames
        st = _act(c, page, "stop")
        st = c.wait_for(lambda s: s.get("episode_number") == 2 and s.get("help_requested"), what="episode 2")
        assert st["operator_aids"]["bearing"] is False and st["condition"] == "plain"
        page.wait_for_timeout(300)
        for a in ("turn_left", "move_forward"):
            _act(c, page, a)
            pts, _ = _arrow_pixels(_frame(page))
            assert len(pts) < 15, len(pts)
        _act(c, page, "stop")
        c.wait_for(lambda s: s["status"] == "finished", what="the session's end")

        # the aids in every per-episode export, and in the replay's frames
        api_csv = c.http.get("/api/episodes.csv").text
        study_csv = c.http.get("/api/export.csv", params={"study": "aids"}).text
        sid = c.state()["session_id"]
        replayed = [c.http.get(f"/api/replay/{sid}/{i}/frame/0.jpg").content for i in (0, 1)]
    out = tmp_path / "export.csv"
    res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(c.db), "--out", str(out)],
                         capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 0, res.stderr
    assert api_csv == study_csv == out.read_text()
    rows = list(csv.DictReader(io.StringIO(api_csv)))
    assert list(rows[0]) == CONSOLE_COLUMNS and set(AID_COLUMNS) <= set(rows[0])
    assert [(r["condition"], r["aid_bearing"], r["aid_sound"], r["aid_title"], r["aid_notification"])
            for r in rows] == [("bearing", "True", "True", "True", "False"), ("plain", "False", "True", "True", "False")]
    frames = [cv2.imdecode(np.frombuffer(j, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(float) for j in replayed]
    assert _angle_gap(arrow_angle_deg(frames[0]), ready_angle) < 5
    assert len(_arrow_pixels(frames[1])[0]) < 15


@pytest.mark.slow
@pytest.mark.browser
def test_help_request_titles_the_tab_chimes_and_notifies_until_it_ends(tmp_path):
    """The chime is observed from the page's own AudioContext, the notification through a
    stand-in for the browser's API; the takeover's running time and the keys overlay too."""
    path = tmp_path / "notice.yaml"
    path.write_text(NOTICE_PROTOCOL)
    with console(tmp_path, scenario=None, extra=["--protocol", str(path), "--participant", "p1"]) as c, \
            browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.add_init_script(AUDIO_PROBE)
        page.goto(c.url + "/")
        page.wait_for_function("window.askhelpState !== undefined && window.askhelpState.operator_aids", timeout=30000)
        calm_title = page.title()
        calm_icon = page.evaluate("document.querySelector(\"link[rel~='icon']\").href")
        assert calm_title == "askhelp console"
        # the keys overlay: ? shows it and hides it, Esc closes it
        overlay = "document.getElementById('askhelp-keys').hidden"
        assert page.evaluate(overlay) is True
        page.keyboard.press("?")
        assert page.evaluate(overlay) is False
        text = page.inner_text("#askhelp-keys")
        assert "move forward" in text and "hand control back" in text and "mute" in text
        page.keyboard.press("?")
        assert page.evaluate(overlay) is True
        page.keyboard.press("?")
        page.keyboard.press("Escape")
        assert page.evaluate(overlay) is True

        # The operator's first key press or click unlocks the page's audio and asks for
        # notifications (once; here the ? above).
        page.click("#askhelp-start")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.wait_for_function("window.__audio.some(e => e.ev === 'start')", timeout=5000)
        starts = [e for e in page.evaluate("window.__audio") if e["ev"] == "start"]
        assert all(e["state"] == "running" for e in starts), starts
        assert "HELP REQUESTED" in page.title()
        assert page.evaluate("document.querySelector(\"link[rel~='icon']\").href") != calm_icon
        notes = page.evaluate("window.__notes.map(n => [n.title, n.closed])")
        assert notes == [["askhelp: help requested", False]]
        # the takeover's running time while the operator drives
        page.wait_for_function("/· \\d+ s$/.test(document.querySelector('#askhelp-mode').textContent)")
        assert "R hands back" in page.inner_text("#askhelp-mode")

        # muted, the unanswered request does not chime again; unmuted, the repeat would resume
        page.keyboard.press("KeyM")
        assert "muted" in page.inner_text("#askhelp-mute")
        n = len(page.evaluate("window.__audio"))
        page.wait_for_timeout(4500)
        assert not [e for e in page.evaluate("window.__audio")[n:] if e["ev"] == "start"]
        page.keyboard.press("KeyM")
        assert page.evaluate("localStorage.getItem('askhelp-muted')") == "0"

        # the request ends (the operator stops the last episode): title, icon, sound and notification stop
        page.keyboard.press("Space")
        c.wait_for(lambda s: s["status"] == "finished", what="the session's end")
        page.wait_for_function("!document.title.includes('HELP')", timeout=5000)
        assert page.title() == calm_title
        assert page.evaluate("document.querySelector(\"link[rel~='icon']\").href") == calm_icon
        assert page.evaluate("window.__notes.map(n => n.closed)") == [True]
        n = len(page.evaluate("window.__audio"))
        page.wait_for_timeout(4500)  # longer than the chime's repeat
        log = page.evaluate("window.__audio")
        assert not [e for e in log[n:] if e["ev"] == "start"], log[n:]
        started = {e["id"] for e in log if e["ev"] == "start"}
        assert started and started <= {e["id"] for e in log if e["ev"] == "ended"}  # nothing still sounding
        assert page.evaluate("window.__ctx.state") == "suspended"
        assert page.evaluate("window.__asked") == 1


# -- the protocol option, the recording --------------------------------------------------------

@pytest.mark.parametrize("aids, where, reason", [
    ("{sond: false}", "operator_aids", "unknown aid 'sond'"),
    ("{bearing: maybe}", "operator_aids.bearing", "valid boolean"),
    ("[bearing]", "operator_aids", "valid dictionary"),
])
def test_protocol_refuses_an_unknown_or_malformed_aid(tmp_path, aids, where, reason):
    path = tmp_path / "study.yaml"
    path.write_text(PROTOCOL + f"operator_aids: {aids}\n")
    with pytest.raises(StudyError) as err:
        load_protocol(path)
    msg = str(err.value)
    assert str(path) in msg and f"{where}:" in msg and reason in msg, msg
    res = subprocess.run([sys.executable, "-m", "app.cli", "study", "validate", str(path)], capture_output=True,
                         text=True, timeout=120, cwd=REPO)
    assert res.returncode != 0 and "Traceback" not in res.stderr
    assert str(path) in res.stderr and where in res.stderr and reason in res.stderr, res.stderr


def test_condition_aids_override_the_protocols_and_validate_prints_them(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(PROTOCOL + "operator_aids: {notification: true, sound: false}\n")
    proto = load_protocol(path)
    by_condition = {it.condition: it.aids for it in proto.plan("p1")}
    assert by_condition == {"bearing": OperatorAids(notification=True, sound=False),
                            "plain": OperatorAids(bearing=False, notification=True, sound=False)}
    assert proto.plan("p1")[0].spec()["operator_aids"] == by_condition["bearing"].model_dump()
    bad = path.with_name("bad.yaml")
    bad.write_text(PROTOCOL.replace("operator_aids: {bearing: false}", "operator_aids: {bearin: false}"))
    with pytest.raises(StudyError, match=r"conditions\[1\]\.operator_aids: unknown aid 'bearin'"):
        load_protocol(bad)
    res = subprocess.run([sys.executable, "-m", "app.cli", "study", "validate", str(path)], capture_output=True,
                         text=True, timeout=120, cwd=REPO)
    assert res.returncode == 0, res.stderr
    assert "operator aids under plain: title, map, notification" in res.stdout, res.stdout


def test_a_format_2_recording_exports_with_empty_aid_columns_and_migrates(tmp_path):
    """Recordings made before the aids existed stay readable, and a console may go on writing them."""
    db = tmp_path / "old.db"
    con = sqlite3.connect(db)
    from app.console.recording import store as store_module

    con.executescript(store_module.SCHEMA.replace(" operator_aids TEXT,", ""))
    con.execute("PRAGMA user_version = 2")
    con.execute("INSERT INTO sessions (session_id, started_at, scenario, agent, gate) VALUES ('s', 1.0, 'x', 'a', 'g')")
    con.execute("INSERT INTO episodes (session_id, episode_index, attempt, episode_id, started_at, ended_at, status, "
                "row_json) VALUES ('s', 0, 1, 'x/000', 1.0, 2.0, 'finished', ?)", (json.dumps({"steps": 3}),))
    con.commit()
    con.close()
    ro = SessionStore.open_readonly(db)
    rows = ro.episodes("s")
    ro.close()
    assert len(rows) == 1 and not any(c in rows[0] for c in AID_COLUMNS)
    out = tmp_path / "old.csv"
    res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(db), "--out", str(out)],
                         capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 0, res.stderr
    row = next(csv.DictReader(out.open()))
    assert [row[c] for c in AID_COLUMNS] == [""] * len(AID_COLUMNS) and row["steps"] == "3"
    rw = SessionStore(db)  # a console opening it for writing migrates it
    rw.start_episode("s", 1, "x/001", aids=OperatorAids(bearing=False))
    assert rw.episode_aids("s", 1, 1) == OperatorAids(bearing=False) and rw.episode_aids("s", 0, 1) is None
    rw.close()
    assert sqlite3.connect(db).execute("PRAGMA user_version").fetchone()[0] == store_module.SCHEMA_VERSION
