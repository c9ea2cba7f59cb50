"""Make the docs' console pictures (the README shows one): the operator page in each state, its aids, and the coordinator view.

Run from the repository root: ``python docs/screenshots.py``. It starts a real console on the
bundled default scenario with the shipped policies, opens it in headless Chromium and writes
docs/console-autonomous.png, docs/console-help.png, docs/coordinator.png, docs/console-aids.png
(a takeover: the goal-bearing dial on the frame, the robot's map beside it, the takeover's running time),
docs/console-keys.png (the keys overlay, ``?``) and docs/console-fleet.png (three robots, two
of them waiting in the help queue). ``python docs/screenshots.py fleet`` writes only the last.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.console_harness import browser, console, open_console_page  # noqa: E402

DOCS = Path(__file__).resolve().parent


def fleet(b, tmp: Path) -> None:
    """Three robots on the default scenario, every one asking: the operator drives the first
    to ask, the other two wait in the queue, standing still."""
    with console(tmp, scenario=None, gate=None, step_rate=4, extra=["--robots", "3", "--gate", "always"]) as c:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.goto(c.url + "/")
        page.wait_for_function("document.querySelectorAll('[data-askhelp-tile]').length === 3", timeout=30000)
        c.post("/api/session/start")
        c.wait_for(lambda s: len(s.get("queue", [])) == 2, what="two robots waiting")
        for key in ["KeyW", "KeyW", "KeyD", "KeyW"]:
            page.keyboard.press(key)
            page.wait_for_timeout(300)
        page.wait_for_timeout(2500)  # the waiting times show whole seconds
        page.screenshot(path=str(DOCS / "console-fleet.png"))
        page.close()


def main() -> None:
    only_fleet = sys.argv[1:] == ["fleet"]
    with tempfile.TemporaryDirectory() as d, browser() as b:
        tmp = Path(d)
        fleet(b, tmp)
        if only_fleet:
            print("wrote docs/console-fleet.png")
            return
        # the robot driving: the shipped policies on the default scenario, the gate never asking
        with console(tmp, scenario=None, gate=None, step_rate=4, extra=["--gate", "never"]) as c:
            page = open_console_page(b, c)
            c.post("/api/session/start")
            c.wait_for(lambda s: s.get("steps", 0) >= 6, what="a few autonomous steps")
            page.wait_for_timeout(400)
            page.screenshot(path=str(DOCS / "console-autonomous.png"))
            page.close()
        # help requested: the same scenario, the gate asking at once
        with console(tmp, scenario=None, gate=None, step_rate=4, extra=["--gate", "always"]) as c:
            page = open_console_page(b, c)
            c.post("/api/session/start")
            c.wait_for(lambda s: s.get("help_requested"), what="help")
            for key in ["KeyW", "KeyW", "KeyA", "KeyW"]:
                page.keyboard.press(key)
                page.wait_for_timeout(300)
            page.screenshot(path=str(DOCS / "console-help.png"))
            # the coordinator view of the same session
            coord = b.new_page(viewport={"width": 1280, "height": 900})
            coord.goto(c.url + "/coordinator")
            coord.wait_for_function("document.getElementById('map').naturalWidth > 0", timeout=20000)
            coord.wait_for_timeout(1200)
            coord.screenshot(path=str(DOCS / "coordinator.png"))
        # a sustained takeover: the operator drives towards the goal the dial points at
        with console(tmp, scenario=None, gate=None, step_rate=4,
                     extra=["--gate", "always", "--takeover", "sustained:min=4"]) as c:
            page = open_console_page(b, c)
            c.post("/api/session/start")
            c.wait_for(lambda s: s.get("help_requested"), what="help")
            for key in ["KeyD", "KeyD", "KeyD", "KeyD", "KeyD", "KeyW"]:
                page.keyboard.press(key)
                page.wait_for_timeout(300)
            page.wait_for_timeout(2200)  # the takeover's running time shows whole seconds
            frame_and_panel = {"x": 0, "y": 0, "width": 896, "height": 760}  # the frame, the map beside it, the panel
            page.screenshot(path=str(DOCS / "console-aids.png"), clip=frame_and_panel)
            page.keyboard.press("?")
            page.wait_for_timeout(200)
            page.screenshot(path=str(DOCS / "console-keys.png"), clip=frame_and_panel)
    print("wrote docs/console-autonomous.png, docs/console-help.png, docs/coordinator.png, docs/console-aids.png, "
          "docs/console-keys.png, docs/console-fleet.png")


if __name__ == "__main__":
    main()
