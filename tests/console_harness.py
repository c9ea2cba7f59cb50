"""Starting a real console process and a real headless Chromium, for tests and benchmarks."""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import httpx

CHROMIUM = os.environ.get("ASKHELP_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
REPO = Path(__file__).resolve().parent.parent
EXAMPLE = REPO / "scenarios" / "examples" / "small-flat.yaml"
FAKE_GAMEPAD = """
    window.__pad = {index: 0, id: 'test pad', connected: true, mapping: 'standard', axes: [0, 0, 0, 0],
                    buttons: Array.from({length: 17}, () => ({pressed: false, value: 0}))};
    navigator.getGamepads = () => [window.__pad];
"""
"""A standard-mapping gamepad a test presses by setting ``window.__pad.buttons[i]`` (an
init script, so the page's own polling sees it from the start)."""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Console:
    """A running console. ``http`` sends no token (what a stranger sends); ``state``,
    ``get`` and ``post`` send the driving token when the console has one."""

    def __init__(self, proc: subprocess.Popen | None, port: int, viser_port: int, db: Path, token: str | None,
                 viewer_token: str | None = None, http: httpx.Client | None = None) -> None:
        self.proc, self.port, self.viser_port, self.db, self.token = proc, port, viser_port, db, token
        self.viewer_token = viewer_token
        self.url = f"http://127.0.0.1:{port}"
        self.http = http or httpx.Client(base_url=self.url, timeout=10)

    def _auth(self, kw: dict) -> dict:
        headers = dict(kw.pop("headers", {}))
        if self.token:
            headers.setdefault("x-askhelp-token", self.token)
        return headers

    def state(self) -> dict:
        return self.get("/api/state").json()

    def get(self, path: str, **kw) -> httpx.Response:
        return self.http.get(path, headers=self._auth(kw), **kw)

    def post(self, path: str, **kw) -> httpx.Response:
        return self.http.post(path, headers=self._auth(kw), **kw)

    def wait_for(self, predicate, timeout: float = 20.0, what: str = "condition") -> dict:
        deadline = time.time() + timeout
        st = self.state()
        while time.time() < deadline:
            st = self.state()
            if predicate(st):
                return st
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {what}; last state {st}")


@contextlib.contextmanager
def console(tmp_path: Path, gate: str | None = None, agent: str = "expert", host: str = "127.0.0.1",
            step_rate: float = 4.0, episodes: int = 3, token: str | None = None, scenario: Path | None = EXAMPLE,
            db: Path | None = None, extra: list[str] | None = None, repo: Path = REPO,
            viewer_token: str | None = None, before: list[str] | None = None,
            start_timeout: float = 180.0) -> Iterator[Console]:
    """A console process. ``scenario=None`` (with ``extra`` such as ``--resume ID`` or
    ``--protocol FILE --participant P``) leaves the session to those options. ``repo``: the
    checkout whose code runs it (a benchmark's older version to compare with); ``before``:
    the command's global options (``--log-level debug``); ``start_timeout``: how long it may
    take to answer (a fleet of Ray actors, each importing torch in a new process, takes longer;
    on a machine another job keeps busy, a console's start alone can pass a minute, and one
    that dies is reported at once whatever the limit)."""
    port, vport = free_port(), free_port()
    db = db or tmp_path / f"console-{port}.db"
    cmd = [sys.executable, "-m", "app.cli", *(before or []), "console", "--host", host, "--port", str(port), "--viser-port", str(vport),
           "--db", str(db), "--step-rate", str(step_rate)]
    if scenario is not None:
        cmd += ["--scenario", str(scenario), "--agent", agent, "--gate", gate or "always", "--episodes", str(episodes)]
    if token:
        cmd += ["--token", token]
    if viewer_token:
        cmd += ["--viewer-token", viewer_token]
    cmd += extra or []
    out = tmp_path / f"console-{port}.out"  # not .log: the console itself logs to <db>.log
    log = open(out, "w")
    env = None if repo == REPO else {**os.environ, "PYTHONPATH": str(repo)}
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=repo, env=env)
    c = Console(proc, port, vport, db, token, viewer_token)
    try:
        wait_until_up(proc, c.http, out, timeout=start_timeout)
        yield c
    finally:
        stop_process(proc)
        log.close()


@contextlib.contextmanager
def in_process_console(tmp_path: Path, gate: str | None = None, agent: str = "expert", step_rate: float = 4.0,
                       episodes: int = 3, token: str | None = None, scenario: Path | None = EXAMPLE,
                       db: Path | None = None, **options) -> Iterator[Console]:
    """The console's app in this process, reached through FastAPI's ``TestClient``: the
    same desk, robots, recording and routes as :func:`console` builds (``build_console``
    and ``create_app``, as ``askhelp console`` calls them), without a process to start or
    a port to serve. For API and recording tests, where the process boundary is not the
    point; ``options``: any other :class:`~app.console.settings.ConsoleOptions` field."""
    from fastapi.testclient import TestClient

    from app.console.settings import ConsoleOptions
    from app.console.web.api import create_app
    from app.console.web.server import build_console, study_session_factory

    db = db or tmp_path / f"console-{free_port()}.db"
    given = {"scenario": scenario, "agent": agent, "gate": gate or "always", "episodes": episodes} if scenario else {}
    opts = ConsoleOptions(db=db, step_rate_hz=step_rate, token=token, **given, **options)
    desk, ui, ctx = build_console(opts)
    try:
        app = create_app(ctx, study_session_factory(opts, ctx.store), opts.studies)
        with TestClient(app, base_url="http://127.0.0.1:8000") as client:
            yield Console(None, 8000, ui.port, db, token, opts.viewer_token, http=client)
    finally:
        desk.close()
        ui.stop()
        ctx.store.close()


def wait_until_up(proc: subprocess.Popen, http: httpx.Client, output: Path, timeout: float = 60.0) -> None:
    """Until the console answers ``/api/health``; its output in the error if it dies or never does."""
    deadline = time.time() + timeout
    while True:
        with contextlib.suppress(httpx.HTTPError):
            if http.get("/api/health").status_code == 200:
                return
        if proc.poll() is not None or time.time() > deadline:
            raise RuntimeError("console did not start:\n" + output.read_text())
        time.sleep(0.2)


def stop_process(proc: subprocess.Popen, timeout: float = 15.0) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


@contextlib.contextmanager
def browser() -> Iterator[object]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()


def open_console_page(b, c: Console, query: str = ""):
    """The console's page; on a console with a token, opened with the driving link (the
    first visit trades it for the session cookie)."""
    page = b.new_page(viewport={"width": 1280, "height": 800})
    if c.token and not query:
        query = f"?token={c.token}"
    page.goto(c.url + "/" + query)
    page.wait_for_selector('img[src^="blob:"]', timeout=30000)
    page.wait_for_function("window.askhelpState !== undefined", timeout=30000)
    return page


def border_color(page) -> tuple[int, int, int]:
    """Mean colour of the frame's left border strip, as the browser shows it."""
    import cv2
    import numpy as np

    png = page.locator('img[src^="blob:"]').screenshot()
    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(float)
    strip = img[img.shape[0] // 3: 2 * img.shape[0] // 3, 2:9]
    return tuple(int(v) for v in strip.reshape(-1, 3).mean(0))


class ScriptedOperator:
    """A stand-in operator that drives through the REST API whenever help is requested:
    the shortest-path expert, fed the pose the console's state reports."""

    def __init__(self, c: Console, scenario: Path) -> None:
        from app.scenarios.bundled import pooled_episodes

        self.c = c
        self.by_id = {e.episode_id: e for e in pooled_episodes(scenario)}
        self._experts: dict = {}
        self.receipts: list[dict] = []

    def _expert(self, episode_id: str):
        from app.expert import ShortestPathExpert
        from app.scenarios.navgrid import navgrid_for
        from app.sim.config import SimConfig

        if episode_id not in self._experts:
            ep, cfg = self.by_id[episode_id], SimConfig()
            grid = navgrid_for(ep.scene, ep.scene_key, cfg.agent_radius_m, cfg.grid_resolution_m)
            self._experts[episode_id] = ShortestPathExpert(grid, ep.goal, cfg)
        return self._experts[episode_id]

    def act_once(self, st: dict | None = None) -> dict | None:
        """One action if help is requested now; returns the receipt (None if not asked)."""
        import math

        st = st or self.c.state()
        if not (st.get("help_requested") and st.get("status") == "running" and "position" in st):
            return None
        action = self._expert(st["episode_id"]).act(tuple(st["position"]), math.radians(st["heading_deg"]))
        r = self.c.post("/api/action", json={"action": action.name.lower()})
        if r.status_code == 409:
            return None  # the robot took over in between
        r.raise_for_status()
        receipt = {**r.json(), "episode_number": st["episode_number"], "attempt": st["attempt"]}
        self.receipts.append(receipt)
        return receipt

    def drive(self, until, timeout: float = 120.0) -> dict:
        deadline = time.time() + timeout
        while time.time() < deadline:
            st = self.c.state()
            if until(st):
                return st
            if self.act_once(st) is None:
                time.sleep(0.02)
        raise AssertionError(f"scripted operator timed out; last state {self.c.state()}")
