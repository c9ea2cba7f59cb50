"""What the operator sees while helping, in a real Chromium against a real console: the
robot's own map beside the frame (and not when a protocol condition turns it off), and
the view rendered sharp once the robot has stood still for half a second."""

from __future__ import annotations

import csv
import io
import math

import cv2
import numpy as np
import pytest

from app.console.drawing.frame import FrameSettings, decorate
from app.console.drawing.sensed_map import FREE_RGB, UNKNOWN_RGB, panel_size
from app.scenarios.bundled import pooled_episodes
from app.sim.config import SimConfig
from app.sim.simulator import Simulator
from tests.console_harness import EXAMPLE, browser, console, open_console_page

pytestmark = [pytest.mark.timeout(300), pytest.mark.browser]

PROTOCOL = f"""
format: askhelp-study/1
name: view
scenario: {EXAMPLE}
episodes: [small-flat/000]
seed: 5
conditions:
  - {{name: mapped, gate: always, agent: expert, takeover: "sustained:min=1"}}
  - {{name: unmapped, gate: always, agent: expert, takeover: "sustained:min=1", operator_aids: {{map: false}}}}
order: fixed
blocks: 1
participants: [p1]
"""

FRAMES = "window.__frames = 0; new MutationObserver(() => window.__frames++).observe(" \
         "document.querySelector('img[src^=\"blob:\"]'), {attributes: true, attributeFilter: ['src']});"


def _shown(page) -> np.ndarray:
    """The frame as the page holds it (its own pixels, not the screen's scaling)."""
    data = page.evaluate("""async () => {
        const img = document.querySelector('img[src^="blob:"]');
        const c = document.createElement('canvas'); c.width = img.naturalWidth; c.height = img.naturalHeight;
        c.getContext('2d').drawImage(img, 0, 0);
        return c.toDataURL('image/png');
    }""")
    png = np.frombuffer(__import__("base64").b64decode(data.split(",", 1)[1]), np.uint8)
    return cv2.imdecode(png, cv2.IMREAD_COLOR)[:, :, ::-1].astype(int)


def _act(c, page, action: str) -> dict:
    n = page.evaluate("window.__frames")
    r = c.post("/api/action", json={"action": action})
    assert r.status_code == 200 and r.json()["recorded"], r.text
    page.wait_for_function(f"window.__frames > {n}", timeout=10000)
    return c.state()


def _share(img: np.ndarray, rgb: tuple[int, int, int]) -> float:
    return float((np.abs(img - np.array(rgb)).sum(axis=2) < 12).mean())


def test_the_map_is_beside_the_frame_moves_with_the_robot_and_is_off_when_the_protocol_says(tmp_path):
    path = tmp_path / "view.yaml"
    path.write_text(PROTOCOL)
    s = FrameSettings()
    view_w, side = round(s.display_height * s.render_width / s.render_height), panel_size(s.display_height)
    with console(tmp_path, scenario=None, extra=["--protocol", str(path), "--participant", "p1"]) as c, \
            browser() as b:
        page = open_console_page(b, c)
        page.evaluate(FRAMES)
        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: s.get("help_requested"), what="help")
        assert st["operator_aids"]["map"] is True
        # the sharp view: at the start pose (exact: the episode's own), stood still for well
        # over half a second, the frame is a 480x360 render, not the fast one scaled up
        page.wait_for_timeout(1200)
        still = _shown(page)[:, :view_w]
        ep = {e.episode_id: e for e in pooled_episodes(EXAMPLE)}[st["episode_id"]]
        sim = Simulator(SimConfig())
        try:
            sim.load_scene(ep.scene, ep.scene_key)
            pose = (*ep.start, math.radians(ep.start_heading_deg))
            sharp = decorate(sim.render(s.sharp_width, s.sharp_height, pose=pose), "help", s, None).astype(int)
            fast = decorate(sim.render(s.render_width, s.render_height, pose=pose), "help", s, None).astype(int)
        finally:
            sim.close()
        inner = (slice(60, s.display_height - 40), slice(40, view_w - 140))  # clear of the banner and the dial
        seen, detail = (still - fast)[inner].ravel(), (sharp - fast)[inner].ravel()
        assert np.abs(detail).mean() > 0.05  # the two renders differ at all
        # what the page shows differs from the fast view as the sharp render does (JPEG's noise
        # keeps it well below 1: 0.33 here, against 0.006 with the fast view left on the page)
        assert np.corrcoef(seen, detail)[0, 1] > 0.2
        assert np.abs(still - sharp)[inner].mean() < np.abs(still - fast)[inner].mean()

        first = _shown(page)
        assert first.shape[:2] == (s.display_height, view_w + side), first.shape
        column = first[:side, view_w:]
        assert _share(column, FREE_RGB) > 0.05 and _share(column, UNKNOWN_RGB) > 0.2
        for a in ["turn_left"] * 9 + ["move_forward"] * 3:
            _act(c, page, a)
        page.wait_for_timeout(300)
        later = _shown(page)
        moved = np.abs(later[:side, view_w:] - column).sum(axis=2) > 30
        assert moved.mean() > 0.02  # the map grew and the robot's mark moved
        assert _share(later[:side, view_w:], FREE_RGB) > _share(column, FREE_RGB)

        _act(c, page, "stop")
        st = c.wait_for(lambda s: s.get("episode_number") == 2 and s.get("help_requested"), what="episode 2")
        assert st["operator_aids"]["map"] is False and st["condition"] == "unmapped"
        page.wait_for_timeout(300)
        _act(c, page, "turn_left")
        assert _shown(page).shape[:2] == (s.display_height, view_w)  # no map beside it
        _act(c, page, "stop")
        c.wait_for(lambda s: s["status"] == "finished", what="the session's end")
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/episodes.csv").text)))
    assert [(r["condition"], r["aid_map"]) for r in rows] == [("mapped", "True"), ("unmapped", "False")]
