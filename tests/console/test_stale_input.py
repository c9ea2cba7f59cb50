"""Stale input, in the real server and a real Chromium: an action that acted on a view the
robot has since left on its own is refused, the page says why over the fresh frame, and
the per-request CSV counts it; the operator's own quick presses, held keys and gamepad
presses move the robot on every press."""

from __future__ import annotations

import csv
import io
import json

import pytest

from tests.console_harness import FAKE_GAMEPAD, browser, console

pytestmark = pytest.mark.timeout(300)

def _is_state(message: str | bytes) -> bool:
    """A state push (not a reply to the page's own message)."""
    try:
        data = json.loads(message)
    except ValueError:
        return False
    return isinstance(data, dict) and "type" not in data


class SlowLink:
    """The page's /ws, routed through Playwright: while ``hold`` is on, the state pushes
    wait (a page on a slow link, still showing an older view); the replies to the page's
    own messages do not. ``release`` delivers the latest push held back."""

    def __init__(self) -> None:
        self.on = False
        self._page_side = None
        self._held: str | bytes | None = None

    def route(self, ws) -> None:
        server = ws.connect_to_server()
        self._page_side = ws
        ws.on_message(lambda m: server.send(m))
        server.on_message(self._down)

    def _down(self, message: str | bytes) -> None:
        if self.on and _is_state(message):
            self._held = message
        else:
            self._page_side.send(message)

    def hold(self) -> None:
        self.on = True

    def release(self) -> None:
        self.on = False
        if self._held is not None:
            self._page_side.send(self._held)
            self._held = None


def _page(b, c):
    """The console's page, on a :class:`SlowLink`."""
    page = b.new_page(viewport={"width": 1280, "height": 800})
    page.add_init_script(FAKE_GAMEPAD)
    held = SlowLink()
    page.route_web_socket("**/ws", held.route)
    page.goto(c.url + "/")
    page.wait_for_selector('img[src^="blob:"]', timeout=30000)
    page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
    return page, held


def _caught_up(page, c) -> dict:
    """Until the page has been sent the server's latest frame, as an operator who looks."""
    st = c.state()
    page.wait_for_function(f"window.askhelpState.frame_seq >= {st['frame_seq']} && "
                           "window.askhelpState.help_requested === true", timeout=10000)
    return st


def _press_and_count(c, press, n_expected: int, what: str) -> dict:
    before = c.state()["steps"]
    press()
    return c.wait_for(lambda s: s["steps"] >= before + n_expected, what=what)


@pytest.mark.browser
def test_an_action_on_a_view_the_robot_left_on_its_own_is_refused(tmp_path):
    with console(tmp_path, gate="always", episodes=1, step_rate=10,
                 extra=["--takeover", "sustained:min=1"]) as c, browser() as b:
        page, held = _page(b, c)
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s.get("help_requested") and s["takeover"]["open"], what="a takeover")
        _caught_up(page, c)
        _press_and_count(c, lambda: page.keyboard.press("KeyA"), 1, "the operator's step")

        # The page stops being told: it shows the view before the robot's own next step.
        _caught_up(page, c)
        held.hold()
        shown = page.evaluate("window.askhelpState.frame_seq")
        view = page.get_attribute('img[src^="blob:"]', "src")
        assert c.post("/api/hand-back").status_code == 200
        moved = c.wait_for(lambda s: s["human_steps"] == 1 and s["steps"] == 2 and s["help_requested"],
                           what="the robot's own step and its next request")
        assert moved["frame_seq"] > shown and page.evaluate("window.askhelpState.frame_seq") == shown
        page.keyboard.press("KeyD")
        page.wait_for_selector("#askhelp-stale:not([hidden])", timeout=10000)
        why = page.inner_text("#askhelp-stale")
        assert "moved on its own" in why and f"frame {shown}" in why, why
        assert c.state()["steps"] == 2  # refused: the robot did not move
        page.wait_for_function(f"document.querySelector('img[src^=\"blob:\"]').src !== {json.dumps(view)}")

        # Once the page has the fresh frame, the same key drives.
        held.release()
        _caught_up(page, c)
        _press_and_count(c, lambda: page.keyboard.press("KeyD"), 1, "the operator's step on the fresh view")
        # A script that names a stale frame is refused the same way; one that names none is not checked.
        r = c.post("/api/action", json={"action": "turn_left", "frame": shown})
        assert r.status_code == 409 and "moved on its own" in r.json()["detail"]
        assert c.post("/api/action", json={"action": "turn_left"}).status_code == 200
        assert c.post("/api/hand-back").status_code == 200  # the request closes: its record is written
        c.wait_for(lambda s: s["steps"] >= 5, what="the robot's step after the hand-back")
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/export.csv", params={"requests": "true"}).text)))
    assert [int(r["stale_inputs"]) for r in rows[:2]] == [0, 2], rows
    assert "stale_inputs" in rows[0]


@pytest.mark.slow
@pytest.mark.browser
def test_the_operators_own_quick_presses_held_keys_and_gamepad_move_on_every_press(tmp_path):
    with console(tmp_path, gate="always", episodes=1, step_rate=10,
                 extra=["--takeover", "sustained:min=1"]) as c, browser() as b:
        page, _ = _page(b, c)
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s.get("help_requested"), what="a request")
        _caught_up(page, c)
        # The robot moves on its own first (a hand-back), and the operator looks at the new view.
        _press_and_count(c, lambda: page.keyboard.press("KeyA"), 1, "a first step")
        assert c.post("/api/hand-back").status_code == 200
        c.wait_for(lambda s: s["steps"] == 2 and s["help_requested"], what="the robot's own step")
        _caught_up(page, c)

        def quick() -> None:
            for key in ("KeyA", "KeyD") * 3:  # six presses, none waiting for its frame
                page.keyboard.press(key)

        st = _press_and_count(c, quick, 6, "six quick presses")
        assert st["steps"] == 8 and st["human_steps"] == 7

        def hold() -> None:
            page.keyboard.down("ArrowLeft")
            page.wait_for_timeout(1600)  # the press, then a repeat every 250 ms (a loaded page's timers run late)
            page.keyboard.up("ArrowLeft")

        st = _press_and_count(c, hold, 4, "a held key's repeats")
        page.wait_for_timeout(300)
        held_steps = c.state()["steps"] - 8
        assert held_steps >= 4

        def pad() -> None:
            for _ in range(3):
                page.evaluate("window.__pad.buttons[15] = {pressed: true, value: 1}")  # d-pad right
                page.wait_for_timeout(120)
                page.evaluate("window.__pad.buttons[15] = {pressed: false, value: 0}")
                page.wait_for_timeout(120)

        _press_and_count(c, pad, 3, "three gamepad presses")
        page.wait_for_timeout(300)
        st = c.state()
        assert st["steps"] == 8 + held_steps + 3 and st["human_steps"] == st["steps"] - 1
        assert page.is_hidden("#askhelp-stale")
        c.post("/api/session/stop")
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/export.csv", params={"requests": "true"}).text)))
    assert rows and all(r["stale_inputs"] == "0" for r in rows), rows
