"""The console against hostile pages, in the real server and the real browser: a
reflected-script URL, a page of another origin that tries to drive, a DNS-rebinding
``Host``."""

from __future__ import annotations

import contextlib
import http.server
import json
import threading
import time
from collections.abc import Iterator

import httpx
import pytest
from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

from tests.console_harness import browser, console, free_port, open_console_page

INJECTION = "</script><script>alert(1)</script>"


@pytest.fixture(scope="module")
def asking_console(tmp_path_factory):
    """A console whose robot asks for help at every step and waits for the operator."""
    with console(tmp_path_factory.mktemp("sec"), gate="always", agent="expert", episodes=2, step_rate=10) as c:
        # An operator's connection held open throughout, so that pages the tests open and
        # close do not pause the session as a dropped operator page would.
        with connect(f"ws://127.0.0.1:{c.port}/ws") as operator:
            drain = threading.Thread(target=lambda: [None for _ in operator], daemon=True)
            drain.start()
            assert c.post("/api/session/start").status_code == 200
            yield c


def asking(c) -> dict:
    """The state once the robot is asking and waiting (a page that closed while help was
    requested paused the session: resume it)."""
    if c.state()["status"] == "paused":
        assert c.post("/api/session/resume").status_code == 200
    return c.wait_for(lambda s: s.get("help_requested") and s["status"] == "running", what="help requested")


@contextlib.contextmanager
def hostile_site(html: str) -> Iterator[str]:
    """A page served from another origin (another loopback port)."""
    body = html.encode()

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (http.server's name)
            self.send_response(200)
            self.send_header("content-type", "text/html")
            self.send_header("content-length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args) -> None:
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", free_port()), Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


def test_reflected_token_runs_no_script(asking_console):
    c = asking_console
    raw = c.http.get("/", params={"token": INJECTION}).text
    assert INJECTION not in raw and "alert(1)" not in raw
    with browser() as b:
        page = b.new_page()
        dialogs: list[str] = []
        page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
        page.goto(c.url + "/?token=" + httpx.QueryParams({"t": INJECTION})["t"].replace("<", "%3C").replace(">", "%3E"))
        page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        page.wait_for_timeout(500)
        assert dialogs == []
        assert page.locator("script", has_text="alert(1)").count() == 0


def test_foreign_origin_can_neither_post_nor_drive(asking_console):
    c = asking_console
    before = asking(c)
    foreign = {"origin": "http://evil.example"}
    for path in ("/api/session/pause", "/api/session/skip", "/api/session/stop", "/api/coordinator/end"):
        r = c.http.post(path, headers=foreign)
        assert r.status_code == 403, (path, r.status_code, r.text)
    r = c.http.post("/api/action", json={"action": "move_forward"}, headers=foreign)
    assert r.status_code == 403
    r = c.http.put("/api/session/step-rate", json={"hz": 2.0}, headers={"origin": "null"})
    assert r.status_code == 403
    with pytest.raises(InvalidStatus) as refused:
        connect(f"ws://127.0.0.1:{c.port}/ws", origin="http://evil.example").close()
    assert refused.value.response.status_code == 403
    after = c.state()
    assert (after["status"], after["position"], after["steps"], after["step_rate_hz"]) == \
        (before["status"], before["position"], before["steps"], before["step_rate_hz"])

    # the same from the console's own origin works
    own = {"origin": c.url}
    r = c.http.post("/api/action", json={"action": "turn_left"}, headers=own)
    assert r.status_code == 200 and r.json()["recorded"] is True
    with connect(f"ws://127.0.0.1:{c.port}/ws", origin=c.url) as ws:
        assert json.loads(ws.recv(timeout=10))["session_id"] == before["session_id"]
        ws.send(json.dumps({"type": "action", "action": "turn_right"}))
        while (reply := json.loads(ws.recv(timeout=10))).get("type") not in ("ack", "ignored", "error"):
            pass
        assert reply["type"] == "ack" and reply["recorded"] is True
    assert c.state()["steps"] == before["steps"] + 2


def test_hostile_page_in_the_browser_moves_nothing(asking_console):
    """A real page of another origin, open in the operator's browser, fires every kind of
    cross-site request it can: simple form-style POSTs, a text/plain action, a WebSocket."""
    c = asking_console
    before = asking(c)
    target = f"127.0.0.1:{c.port}"
    html = f"""<!doctype html><title>hostile</title><script>
    window.results = {{ws: "pending"}};
    for (const p of ["/api/session/pause", "/api/session/skip"]) {{
      fetch("http://{target}" + p, {{method: "POST", mode: "no-cors"}}).catch(() => {{}});
    }}
    fetch("http://{target}/api/action", {{method: "POST", mode: "no-cors", headers: {{"content-type": "text/plain"}},
          body: JSON.stringify({{action: "move_forward"}})}}).catch(() => {{}});
    const ws = new WebSocket("ws://{target}/ws");
    ws.onopen = () => {{ window.results.ws = "open"; ws.send(JSON.stringify({{type: "action", action: "move_forward"}})); }};
    ws.onclose = () => {{ if (window.results.ws === "pending") window.results.ws = "refused"; }};
    </script>"""
    with hostile_site(html) as url, browser() as b:
        page = b.new_page()
        page.goto(url)
        page.wait_for_function("window.results.ws !== 'pending'", timeout=15000)
        assert page.evaluate("window.results.ws") == "refused"
        time.sleep(0.5)
    after = c.state()
    assert (after["status"], after["position"], after["steps"], after["episode_number"]) == \
        (before["status"], before["position"], before["steps"], before["episode_number"])


def test_foreign_host_is_refused(asking_console):
    c = asking_console
    for path in ("/api/export.csv", "/api/episodes.csv", "/api/state", "/"):
        r = c.http.get(path, headers={"host": f"evil.example:{c.port}"})
        assert r.status_code == 400, (path, r.status_code)
    assert c.http.get("/api/state", headers={"host": f"localhost:{c.port}"}).status_code == 200


def test_the_console_page_itself_still_drives(asking_console):
    c = asking_console
    before = asking(c)["steps"]
    with browser() as b:
        page = open_console_page(b, c)
        page.wait_for_function("window.askhelpState && window.askhelpState.help_requested === true", timeout=20000)
        page.keyboard.press("ArrowLeft")
        c.wait_for(lambda s: s["steps"] > before, what="the page's key press to move the robot")
