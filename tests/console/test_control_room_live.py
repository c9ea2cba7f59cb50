"""Acceptance, live: two operators on two pages serve a 4-robot console in Chromium.

A real console process, two pages of a real headless Chromium (``?operator=alice`` and
``?operator=bob``). Each page shows the robot its operator is on; both press a key at
the same moment, and bob clicks alice's robot's tile at that moment too; no robot is
driven by both. Each page's steps CSV names the operator of every step they gave. Then
bob's page closes: his robot goes back to the head of the queue, and alice's Tab takes it."""

from __future__ import annotations

import csv
import io
import time

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.slow, pytest.mark.timeout(300)]

PRESS_AT = """([code, at]) => setTimeout(() => {
    window.dispatchEvent(new KeyboardEvent("keydown", {code, key: code, bubbles: true}));
    window.dispatchEvent(new KeyboardEvent("keyup", {code, key: code, bubbles: true}));
}, Math.max(0, at - Date.now()))"""
"""Press a key at the wall-clock moment ``at`` (ms): two pages pressing at one moment."""
CLICK_AT = """([robot, at]) => setTimeout(() => {
    document.querySelector(`#askhelp-tiles .askhelp-tile[data-robot="${robot}"]`).click();
}, Math.max(0, at - Date.now()))"""


def _page(b, c, name: str):
    page = b.new_page(viewport={"width": 1280, "height": 800})
    page.goto(f"{c.url}/?operator={name}")
    page.wait_for_function("document.querySelectorAll('[data-askhelp-tile]').length === 4", timeout=30000)
    page.wait_for_function(f"window.askhelpState && window.askhelpState.operator === '{name}'", timeout=30000)
    return page


def _steps_csv(page) -> list[dict]:
    text = page.evaluate("fetch('/api/steps.csv').then((r) => r.text())")
    return list(csv.DictReader(io.StringIO(text)))


def _tile(st: dict, k: int) -> dict:
    return next(t for t in st["robots"] if t["robot"] == k)


def test_two_operators_on_two_pages_serve_four_robots(tmp_path):
    from tests.console_harness import browser, console

    with console(tmp_path, gate="always", episodes=8, step_rate=4, extra=["--robots", "4"]) as c, \
            browser() as b:
        alice, bob = _page(b, c, "alice"), _page(b, c, "bob")
        assert c.state()["operator_names"] == ["alice", "bob"]
        assert "alice" in alice.inner_text("#askhelp-operator") and "bob" in alice.inner_text("#askhelp-operator")
        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: all(t["help_requested"] for t in s["robots"])
                        and {t["driven_by"] for t in s["robots"]} >= {"alice", "bob"}, what="both on a robot")
        on = {t["driven_by"]: t["robot"] for t in st["robots"] if t["driven_by"]}
        ra, rb = on["alice"], on["bob"]
        assert ra != rb
        for page, mine in ((alice, ra), (bob, rb)):  # each page's large view and mode are its own robot's
            page.wait_for_function(f"window.askhelpState.driven === {mine} && window.askhelpState.help_requested")
            assert page.inner_text("#askhelp-mode").startswith(f"HELP REQUESTED: you drive robot {mine}")
            assert page.get_attribute(f'.askhelp-tile[data-robot="{mine}"]', "data-driven") == "true"
        assert bob.get_attribute(f'.askhelp-tile[data-robot="{ra}"]', "data-driven-by") == "alice"

        # The same moment: alice and bob press ArrowUp, and bob clicks alice's robot's tile.
        at = int(time.time() * 1000) + 700
        alice.evaluate(PRESS_AT, ["ArrowUp", at])
        bob.evaluate(PRESS_AT, ["ArrowUp", at])
        bob.evaluate(CLICK_AT, [ra, at])
        st = c.wait_for(lambda s: _tile(s, ra)["steps"] == 1 and _tile(s, rb)["steps"] == 1,
                        what="one step on each operator's robot")
        bob.wait_for_function("document.querySelector('#askhelp-note').textContent.includes('driven by alice')",
                              timeout=5000)
        time.sleep(1.0)
        st = c.state()
        assert _tile(st, ra)["steps"] == 1 and _tile(st, rb)["steps"] == 1  # one press, one step, each
        assert _tile(st, ra)["driven_by"] == "alice" and _tile(st, rb)["driven_by"] == "bob"  # the click took nothing
        others = [k for k in (1, 2, 3, 4) if k not in (ra, rb)]
        assert all(_tile(st, k)["steps"] == 0 and _tile(st, k)["waiting"] for k in others)

        # Each page's CSV: every step an operator gave names them, on their robot only.
        for page in (alice, bob):
            rows = [r for r in _steps_csv(page) if r["actor"] == "human"]
            assert {(int(r["robot"]), r["operator"]) for r in rows} == {(ra, "alice"), (rb, "bob")}

        # Bob's page closes: his robot goes to the head of the queue, and alice's Tab takes it.
        bob.close()
        st = c.wait_for(lambda s: s["operator_names"] == ["alice"] and _tile(s, rb)["driven_by"] is None,
                        what="bob gone")
        assert st["queue"][0] == rb  # ahead of the robots that have waited since the start
        alice.wait_for_function(f"window.askhelpState.queue[0] === {rb}")
        alice.keyboard.press("Tab")
        c.wait_for(lambda s: _tile(s, rb)["driven_by"] == "alice", what="alice to take bob's robot")
        alice.wait_for_function(f"window.askhelpState.driven === {rb} && window.askhelpState.help_requested")
        alice.keyboard.press("ArrowLeft")
        c.wait_for(lambda s: _tile(s, rb)["steps"] == 2, what="alice's step on bob's robot")
        rows = [r for r in _steps_csv(alice) if r["actor"] == "human" and int(r["robot"]) == rb]
        assert [r["operator"] for r in rows] == ["bob", "alice"]
