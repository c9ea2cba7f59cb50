"""The console against hostile pages and strangers, in the real server and the real
browser: a reflected-script URL, a page of another origin that tries to drive or watch, a
DNS-rebinding ``Host``, every port the console opens, reading without a token off
loopback, the token's way into a cookie, and the log file that must not hold it."""

from __future__ import annotations

import asyncio
import contextlib
import http.server
import json
import re
import socket
import ssl
import subprocess
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import msgspec
import pytest
import viser
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect
from websockets.typing import Subprotocol

from app.console.web.limits import INPUT_BURST, INPUTS_PER_S, MAX_BODY_BYTES, Pace
from app.tools.logs import log_file_beside
from tests.console_harness import EXAMPLE, browser, console, free_port, open_console_page

VISER_CAMERA = msgspec.msgpack.encode({
    "type": "ViewerCameraMessage", "wxyz": [1.0, 0.0, 0.0, 0.0], "position": [0.0, 0.0, 0.0], "fov": 1.0,
    "near": 0.01, "far": 100.0, "image_height": 480, "image_width": 640, "look_at": [0.0, 0.0, 1.0],
    "up_direction": [0.0, -1.0, 0.0]})
"""viser's page's first message: its camera (viser counts a page connected, and gives it
its content, from then on)."""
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


@pytest.mark.browser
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


@pytest.mark.browser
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


@pytest.mark.browser
def test_the_console_page_itself_still_drives(asking_console):
    c = asking_console
    before = asking(c)["steps"]
    with browser() as b:
        page = open_console_page(b, c)
        page.wait_for_function("window.askhelpState && window.askhelpState.help_requested === true", timeout=20000)
        page.keyboard.press("ArrowLeft")
        c.wait_for(lambda s: s["steps"] > before, what="the page's key press to move the robot")


# -- off loopback: two rights, two secrets, every port ------------------------------------------

DRIVE, VIEW = "drive-token-0123456789abcdef", "viewer-token-0123456789abcdef"
STUDY = "secstudy"


@pytest.fixture(scope="module")
def open_console(tmp_path_factory):
    """A console bound to every interface (``--host 0.0.0.0``; every request of these tests
    still goes to 127.0.0.1), under a study protocol, with both tokens given. Its first
    episode is played to the end, then the session is paused in the second, so that every
    read route (replays, exports, the study's report, the live map) has data to answer."""
    tmp = tmp_path_factory.mktemp("open")
    studies = tmp / "studies"
    studies.mkdir()
    protocol = studies / f"{STUDY}.yaml"
    protocol.write_text(f"format: askhelp-study/1\nname: {STUDY}\nscenario: {EXAMPLE}\nepisodes: 3\n"
                        f"conditions: [{{name: a, gate: never, agent: expert}}]\norder: fixed\n")
    with console(tmp, scenario=None, host="0.0.0.0", token=DRIVE, viewer_token=VIEW, step_rate=30,
                 extra=["--protocol", str(protocol), "--participant", "p1", "--studies", str(studies)]) as c:
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s.get("last_episode") is not None, timeout=60, what="the first episode's end")
        assert c.post("/api/session/pause").status_code == 200
        yield c


def _listening(pid: int) -> dict[int, str]:
    """The TCP ports process ``pid`` listens on, each with its bound address (``ss -ltnp``)."""
    out = subprocess.run(["ss", "-ltnpH"], capture_output=True, text=True, check=True).stdout
    ports = {}
    for line in out.splitlines():
        if f"pid={pid}," in line:
            local = line.split()[3]
            address, port = local.rsplit(":", 1)
            ports[int(port)] = address
    return ports


def _data_gets(c) -> list[str]:
    """Every GET of the OpenAPI document that answers session, participant or study data,
    with real ids filled in."""
    spec = c.http.get("/openapi.json").json()
    session = c.state()["session_id"]
    fill = {"session_id": session, "index": "0", "k": "0", "name": STUDY}
    out = []
    for path, ops in spec["paths"].items():
        if "get" in ops and path != "/api/health":
            out.append(re.sub(r"\{(\w+)\}", lambda m: fill[m.group(1)], path))
    return out


def _drive_routes(c) -> list[tuple[str, str]]:
    spec = c.http.get("/openapi.json").json()
    return [(method, path) for path, ops in spec["paths"].items() for method in ops if method in ("post", "put")]


BODIES = {"/api/action": {"action": "turn_left"}, "/api/session/step-rate": {"hz": 2.0}, "/api/desk/take": {},
          "/api/coordinator/session": {"protocol": STUDY, "participant": "p2"}}


def test_off_loopback_reading_needs_a_token_and_the_viewer_cannot_drive(open_console):
    c = open_console
    gets = _data_gets(c)
    assert {"/api/state", "/api/episodes.csv", "/api/export.csv", "/api/coordinator/progress", "/api/sessions",
            f"/api/studies/{STUDY}/report"} <= set(gets), gets
    for path in gets:
        bare = c.http.get(path)
        assert bare.status_code == 401, (path, bare.status_code)
        assert c.state()["session_id"] not in bare.text
        viewer = c.http.get(path, headers={"x-askhelp-token": VIEW})
        assert viewer.status_code == 200, (path, viewer.status_code, viewer.text[:200])
        assert c.http.get(path, params={"token": VIEW}).status_code == 200, path
        assert c.http.get(path, params={"token": "not-" + VIEW}).status_code == 401, path
    # the health check answers everyone, but names the session only to a reader
    assert c.http.get("/api/health").json() == {"status": "ok"}
    assert c.http.get("/api/health", headers={"x-askhelp-token": VIEW}).json()["session"] == c.state()["session_id"]

    before = c.state()
    drives = _drive_routes(c)
    assert ("post", "/api/action") in drives and ("post", "/api/coordinator/end") in drives
    for method, path in drives:
        body = BODIES.get(path)
        assert c.http.request(method, path, json=body).status_code == 401, path
        r = c.http.request(method, path, json=body, headers={"x-askhelp-token": VIEW})
        assert r.status_code == 403 and "watching only" in r.json()["detail"], (path, r.status_code)
    after = c.state()
    assert (after["status"], after["session_id"], after["steps"]) == (before["status"], before["session_id"],
                                                                     before["steps"])

    # the WebSockets: nothing without a token; a viewer watches and cannot drive
    for path in ("/ws", "/viser"):
        with pytest.raises(InvalidStatus) as refused:
            connect(f"ws://127.0.0.1:{c.port}{path}").close()
        assert refused.value.response.status_code == 403
    with connect(f"ws://127.0.0.1:{c.port}/ws", additional_headers={"x-askhelp-token": VIEW}) as ws:
        st = json.loads(ws.recv(timeout=10))
        assert st["may_drive"] is False and st["session_id"] == before["session_id"]
        ws.send(json.dumps({"type": "action", "action": "turn_left"}))
        while (reply := json.loads(ws.recv(timeout=10))).get("type") != "error":
            pass
        assert "watching only" in reply["detail"]


def test_every_port_the_console_opens_gives_a_foreign_page_nothing(open_console):
    """Every port the console process listens on, with a foreign ``Origin`` and with a
    foreign ``Host`` (and the driving token besides): not one byte of a frame or of the
    state. viser's own port is bound to loopback although the console is bound to every
    interface."""
    c = open_console
    ports = _listening(c.proc.pid)
    assert ports == {c.port: "0.0.0.0", c.viser_port: "127.0.0.1"}, ports
    session = c.state()["session_id"]
    token = {"x-askhelp-token": DRIVE}
    protocol = [Subprotocol(f"viser-v{viser.__version__}")]

    def received(url: str, host: str | None = None, **kw) -> int:
        """Bytes of messages a WebSocket client gets before it is refused or closed; with
        ``host``, the handshake names that ``Host`` (a rebinding page's name) while the
        connection still goes to 127.0.0.1."""
        got = 0
        if host is not None:
            port = int(url.rsplit(":", 1)[1].split("/")[0])
            kw["sock"] = socket.create_connection(("127.0.0.1", port))
            url = url.replace("127.0.0.1", host, 1)
        try:
            with connect(url, open_timeout=10, subprotocols=protocol, **kw) as ws:
                with contextlib.suppress(ConnectionClosed):
                    ws.send(VISER_CAMERA)  # what viser's page sends first (it then gets its content)
                while True:
                    got += len(ws.recv(timeout=5))
        except InvalidStatus as exc:
            assert exc.response.status_code in (400, 403), exc.response.status_code
        except (ConnectionClosed, TimeoutError):
            pass
        return got

    for port in ports:
        for path in ("/", "/ws", "/viser"):
            url = f"ws://127.0.0.1:{port}{path}"
            assert received(url, origin="http://evil.example", additional_headers=token) == 0, (port, path)
            assert received(url, host="evil.example", additional_headers=token) == 0, (port, path)
        for path in ("/api/state", "/api/episodes.csv", "/"):
            r = c.http.get(f"http://127.0.0.1:{port}{path}", headers={**token, "host": f"evil.example:{port}"})
            assert session not in r.text and "frame_seq" not in r.text, (port, path, r.status_code)
            if port == c.port:
                assert r.status_code == 400
    # viser's port takes no one but the console's own proxy, whatever they send
    assert received(f"ws://127.0.0.1:{c.viser_port}") == 0
    assert received(f"ws://127.0.0.1:{c.viser_port}", additional_headers={"x-askhelp-viser": "guess"}) == 0
    # and through the console's origin, with a right, viser's frames do flow
    assert received(f"ws://127.0.0.1:{c.port}/viser", origin=f"http://127.0.0.1:{c.port}",
                    additional_headers={"x-askhelp-token": VIEW}) > 10_000


@pytest.mark.slow
@pytest.mark.browser
def test_the_token_becomes_a_strict_httponly_cookie_and_leaves_the_url(open_console):
    c = open_console
    with browser() as b:
        ctx = b.new_context()
        page = ctx.new_page()
        page.goto(f"{c.url}/?token={DRIVE}")
        page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        page.wait_for_selector('img[src^="blob:"]', timeout=30000)  # viser's frame, through /viser
        assert "token" not in page.url and DRIVE not in page.url, page.url
        assert page.evaluate("window.askhelpState.may_drive") is True
        (cookie,) = [k for k in ctx.cookies() if k["name"] == "askhelp-session"]
        assert cookie["httpOnly"] is True and cookie["sameSite"] == "Strict" and DRIVE not in cookie["value"]
        assert "askhelp-session" not in page.evaluate("document.cookie")
        assert DRIVE not in page.content()
        # the page's own requests carry the cookie: it drives
        status = page.evaluate("fetch('/api/session/resume', {method: 'POST'}).then((r) => r.status)")
        assert status == 200
        assert page.evaluate("fetch('/api/episodes.csv').then((r) => r.status)") == 200

        viewer = b.new_context().new_page()
        viewer.goto(f"{c.url}/?token={VIEW}")
        viewer.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        assert "token" not in viewer.url and viewer.evaluate("window.askhelpState.may_drive") is False
        assert viewer.evaluate("fetch('/api/session/pause', {method: 'POST'}).then((r) => r.status)") == 403
        assert viewer.evaluate("fetch('/api/state').then((r) => r.status)") == 200

        stranger = b.new_context().new_page()
        stranger.goto(f"{c.url}/")
        stranger.wait_for_function("document.querySelector('#askhelp-mode') && document.querySelector("
                                   "'#askhelp-mode').textContent.includes('needs its link')", timeout=30000)
        assert stranger.evaluate("fetch('/api/state').then((r) => r.status)") == 401
        assert stranger.evaluate("window.askhelpState") is None

        wrong = b.new_context().new_page()
        assert wrong.goto(f"{c.url}/?token=not-{DRIVE}").status == 401
    c.post("/api/session/pause")


def test_no_token_reaches_the_log_file(tmp_path):
    """Generated tokens, the most talkative log level (uvicorn's access lines, with their
    query strings, go to the log file too), and requests that carry the tokens in every
    way there is: the links appear on the terminal, and ``<db>.log`` has none of it."""
    with console(tmp_path, gate="never", host="0.0.0.0", before=["--log-level", "debug"]) as c:
        out = next(tmp_path.glob(f"console-{c.port}.out"))
        deadline = time.time() + 20
        while "viewer link" not in out.read_text() and time.time() < deadline:
            time.sleep(0.2)
        terminal = out.read_text()
        drive = re.search(r"driving link .*\?token=(\S+)", terminal).group(1)
        view = re.search(r"viewer link .*\?token=(\S+)", terminal).group(1)
        assert drive != view and len(drive) >= 16
        assert c.http.get("/api/state", params={"token": drive}).status_code == 200
        assert c.http.get("/api/state", headers={"x-askhelp-token": view}).status_code == 200
        assert c.http.get("/api/state", params={"token": "x" + drive}).status_code == 401
        first = c.http.get("/", params={"token": drive})
        assert first.status_code == 303 and "token" not in first.headers["location"]
        cookie = first.cookies["askhelp-session"]
        assert c.http.get("/api/state", headers={"cookie": f"askhelp-session={cookie}"}).status_code == 200
        with connect(f"ws://127.0.0.1:{c.port}/ws?token={drive}") as ws:
            json.loads(ws.recv(timeout=10))
        log = log_file_beside(c.db)
    text = log.read_text()
    assert "askhelp console: open" in text and "?token=…" in text  # the URL, masked
    assert "/api/state" in text  # uvicorn's access lines did reach the file
    for secret in (drive, view, cookie):
        assert secret not in text
    assert drive in terminal  # shown once, for the operator


@contextlib.contextmanager
def tls_terminator(target: int, tmp: Path) -> Iterator[int]:
    """A TLS-terminating reverse proxy on another loopback port, as an HTTPS deployment puts
    in front of the console: TLS from the browser, plain TCP on to ``target``. Its
    certificate is a fresh self-signed one (``openssl``)."""
    cert, key = tmp / "proxy.crt", tmp / "proxy.key"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj", "/CN=127.0.0.1",
                    "-addext", "subjectAltName=IP:127.0.0.1", "-keyout", str(key), "-out", str(cert)],
                   check=True, capture_output=True, timeout=60)
    tls = ssl.SSLContext(ssl.PROTOCOL_TLS_SERVER)
    tls.load_cert_chain(cert, key)
    loop = asyncio.new_event_loop()

    async def pipe(reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        try:
            while data := await reader.read(65536):
                writer.write(data)
                await writer.drain()
        except (ConnectionError, ssl.SSLError):
            pass
        finally:
            writer.close()

    async def handle(reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        up_reader, up_writer = await asyncio.open_connection("127.0.0.1", target)
        await asyncio.gather(pipe(reader, up_writer), pipe(up_reader, writer), return_exceptions=True)

    server = loop.run_until_complete(asyncio.start_server(handle, "127.0.0.1", 0, ssl=tls))
    thread = threading.Thread(target=loop.run_forever, daemon=True)
    thread.start()
    try:
        yield server.sockets[0].getsockname()[1]
    finally:
        loop.call_soon_threadsafe(loop.stop)
        thread.join(timeout=5)
        server.close()


@pytest.mark.browser
def test_the_page_works_behind_an_https_reverse_proxy(open_console, tmp_path):
    """Behind TLS the page asks for ``wss://`` of its own origin for both WebSockets (its
    state and viser's frames), and everything arrives through the proxy."""
    c = open_console
    with tls_terminator(c.port, tmp_path) as port, browser() as b:
        page = b.new_context(ignore_https_errors=True).new_page()
        sockets: list[str] = []
        page.on("websocket", lambda ws: sockets.append(ws.url))
        page.goto(f"https://127.0.0.1:{port}/?token={DRIVE}")
        page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
        page.wait_for_selector('img[src^="blob:"]', timeout=30000)
        assert page.url.startswith(f"https://127.0.0.1:{port}/") and "token" not in page.url
        assert page.evaluate("window.askhelpState.may_drive") is True
        assert sorted(sockets) == [f"wss://127.0.0.1:{port}/viser", f"wss://127.0.0.1:{port}/ws"], sockets
        assert page.evaluate("fetch('/api/state').then((r) => r.status)") == 200


# -- limits ----------------------------------------------------------------------------------

def test_a_body_too_large_is_refused_before_any_route_reads_it(asking_console):
    c = asking_console
    before = asking(c)["steps"]
    big = json.dumps({"action": "turn_left", "pad": "x" * (MAX_BODY_BYTES + 1)})
    r = c.post("/api/action", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and "larger than" in r.json()["detail"]

    def chunks():
        for _ in range(20):
            yield b"x" * 1024  # sent in chunks, with no content-length

    r = c.post("/api/action", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413
    assert c.state()["steps"] == before
    assert c.http.get("/api/health").status_code == 200


def test_inputs_faster_than_a_person_are_slowed_one_sender_at_a_time(asking_console):
    """A burst passes at once; past it each input waits its turn, one a little longer than
    the one before. A script flooding the WebSocket is answered, every message in order,
    and moves nothing it should not; meanwhile another client is served."""
    pace = Pace(per_s=INPUTS_PER_S, burst=INPUT_BURST)
    delays = [pace.delay() for _ in range(INPUT_BURST + 5)]
    assert delays[:INPUT_BURST] == [0.0] * INPUT_BURST
    assert all(b > a > 0 for a, b in zip(delays[INPUT_BURST:], delays[INPUT_BURST + 1:]))

    c = asking_console
    before = asking(c)["steps"]
    flood = INPUT_BURST + 10
    with connect(f"ws://127.0.0.1:{c.port}/ws") as ws:
        json.loads(ws.recv(timeout=10))
        for _ in range(flood):
            ws.send(json.dumps({"type": "hand_back"}))  # moves nothing: per-step help has no takeover
        assert c.http.get("/api/health").status_code == 200  # another client, while the flood waits
        replies = []
        while len(replies) < flood:
            msg = json.loads(ws.recv(timeout=30))
            if "type" in msg:
                replies.append(msg["type"])
    assert replies == ["ignored"] * flood
    assert c.state()["steps"] == before
