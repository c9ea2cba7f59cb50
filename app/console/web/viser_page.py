"""The viser side of the console: the egocentric frame, the fleet's tiles and the HUD.

Every page (viser client) has its own: an operator's page shows the robot *they* are on
in its large view and HUD (a control room has several operators on one fleet), and
every page the fleet's tiles. The operator a page is comes with its connection
(``?operator=`` on the page, passed on by the console's proxy).

viser shows what the operator needs to see (the frame with its red or blue border,
the HUD, the key map) as images and text in its side panel, never on its 3D canvas:
the page's script moves the images where the operator looks (the large view, and in a
fleet a tile per robot beside it). Everything that changes the session (start, pause,
skip, taking a robot, the operator's actions) goes through the FastAPI routes instead.

viser itself checks no ``Host``, ``Origin`` or token, so no page ever reaches it
directly: its server listens on 127.0.0.1 only, whatever address the console is bound
to, and lets in only connections that show the secret the console's own ``/viser``
proxy sends (:mod:`app.console.web.routes.viser_proxy`, where the web rules are checked). Any
other connection, a page of another origin on this machine included, is closed before
viser sends it anything.
"""

from __future__ import annotations

import contextlib
import io
import secrets
import threading

import numpy as np
import viser

from app.console.desk.desk import OperatorDesk
from app.console.drawing.frame import TILE_SIZE
from app.console.web.keymap import help_markdown
from app.fleets.operator_names import BadOperatorName, check_operator
from app.sim.config import SimConfig


def _hud(state: dict) -> str:
    fleet = _fleet_lines(state)
    if state.get("status") == "idle":
        return "  \n".join(fleet + ["**Ready.** Press *Start* to begin the session."])
    mode = "**HELP REQUESTED: you drive**" if state.get("help_requested") else "**robot driving** (input ignored)"
    lines = fleet + [mode, "",
             f"episode **{state.get('episode_number', 0)} / {state.get('episodes_total', 0)}** "
             f"({state.get('episode_id', '')}), status *{state.get('status')}*"]
    if "position" in state:
        px, py = state["position"]
        gx, gy = state["goal"]
        lines += [f"position ({px:.2f}, {py:.2f}) m, heading {state['heading_deg']:.0f}°",
                  f"goal ({gx:.2f}, {gy:.2f}) m, distance **{state['distance_to_goal']:.2f} m**",
                  f"steps **{state['steps']}**, interaction rate **{state['interaction_rate']:.2f}**"]
    last = state.get("last_episode")
    if last:
        lines += ["", f"last episode {last['episode_id']}: {'success' if last['success'] else 'failure'}, "
                      f"SPL {last['spl']:.2f}, {last['steps']} steps, {last['human_steps']} by you "
                      f"({last['status']})"]
    if state.get("error"):
        lines += ["", f"error: {state['error']}"]
    return "  \n".join(lines)


def _fleet_lines(state: dict) -> list[str]:
    """With several robots: which one the large view shows, and who waits."""
    robots = state.get("robots") or []
    if len(robots) < 2:
        return []
    queue = state.get("queue") or []
    driven = state.get("driven")
    on = f"**robot {state.get('robot')}** of {len(robots)}" + (" (you are on it)" if driven == state.get("robot")
                                                                 else "")
    waits = (f"waiting for you: {', '.join(f'robot {k}' for k in queue)} (Tab takes the next)" if queue
             else "no robot is waiting")
    return [on, waits, ""]


VISER_HOST = "127.0.0.1"
PROXY_HEADER = "x-askhelp-viser"
"""The header in which the console's proxy shows the viser server its secret."""
OPERATOR_HEADER = "x-askhelp-operator"
"""The header in which the proxy names the operator whose page this is."""
TILES_EVERY_S = 0.24
"""How often the fleet's strip of tiles is sent (each tile its robot's latest frame): a
little faster than a robot's default 4 steps/s, so a tile misses none of its frames."""
_LARGE, _HUD, _KEYS, _TILES = 1.0, 2.0, 3.0, 10.0
"""The order of a page's elements: the page's script finds the large view first among
viser's images, then the strip of tiles."""


class _PageView:
    """One page's elements (on its viser client) and what they show now."""

    def __init__(self, client: viser.ClientHandle, operator: str) -> None:
        self.client, self.operator = client, operator
        gui = client.gui
        blank = np.zeros((SimConfig.display_height, SimConfig.display_width, 3), np.uint8)
        self.image = gui.add_image(blank, format="jpeg", jpeg_quality=85, label=None, order=_LARGE)
        self.hud = gui.add_markdown("**Ready.**", order=_HUD)
        self.keymap = gui.add_markdown(help_markdown(), order=_KEYS)
        self.shown_frame: tuple[str, int] | None = None
        self.shown_hud = ""
        self.hud_key: tuple | None = None
        self.strip: viser.GuiImageHandle | None = None
        """The fleet's tiles side by side in one image (none for a console of one): the
        page crops each robot's tile out of it (its k-th 192-pixel column), so the page
        decodes one image per batch instead of one per robot step."""
        self.strip_sessions: list[str] = []
        self.tile_frames: dict[str, int] = {}
        self._pixels: np.ndarray | None = None

    def sync_tiles(self, robots: list) -> None:
        """One strip of tiles for a fleet; rebuilt when the coordinator starts another."""
        ids = [r.session_id for r in robots] if len(robots) > 1 else []
        if ids == self.strip_sessions:
            return
        if self.strip is not None:
            self.strip.remove()
            self.strip = None
        self.strip_sessions, self.tile_frames = ids, {}
        self._pixels = np.zeros((TILE_SIZE[1], TILE_SIZE[0] * len(ids), 3), np.uint8) if ids else None
        if ids:
            self.strip = self.client.gui.add_image(self._pixels, format="jpeg", jpeg_quality=80, label=None,
                                                   order=_TILES)
        self.keymap.content = help_markdown(fleet=bool(ids))

    def refresh_tiles(self, robots: list) -> None:
        """The strip, if any robot showed a new frame since the last call."""
        self.sync_tiles(robots)
        if self.strip is None or self._pixels is None:
            return
        changed = False
        w = TILE_SIZE[0]
        for k, (session_id, r) in enumerate(zip(self.strip_sessions, robots, strict=True)):
            seq, tile = r.camera.tile()
            if tile is not None and self.tile_frames.get(session_id) != seq:
                self._pixels[:, k * w:(k + 1) * w] = tile
                self.tile_frames[session_id] = seq
                changed = True
        if changed:
            self.strip.image = self._pixels

    def refresh(self, desk: OperatorDesk, robots: list) -> None:
        """The large view and the HUD, sent at once (the operator waits for this frame)."""
        if len(robots) != len(self.strip_sessions) and (len(robots) > 1 or self.strip_sessions):
            self.sync_tiles(robots)
        robot = desk.shown(self.operator)
        seq, frame = robot.frame()
        # Frames are numbered per robot: another session's frame 1 is a new frame too.
        if frame is not None and (robot.session_id, seq) != self.shown_frame:
            self.image.image = frame
            self.shown_frame = (robot.session_id, seq)
        # The HUD describes the shown robot and the queue: a robot only a tile shows
        # moving changes neither, and the desk's state need not be built for it.
        queue = tuple(r.number for r in desk.waiting())
        key = (robot.session_id, seq, robot.status, robot.help_requested, queue, desk.operators)
        if key != self.hud_key:
            self.hud_key = key
            hud = _hud(desk.state(self.operator))
            if hud != self.shown_hud:
                self.hud.content = hud
                self.shown_hud = hud
        # Send now rather than at the end of viser's ~16 ms batching window.
        self.client.flush()


class ConsoleUI:
    """The pages' content, on a viser server only the console's proxy can reach.
    ``port`` 0: any free port."""

    def __init__(self, port: int = 0, secret: str | None = None) -> None:
        self.secret = secret or secrets.token_urlsafe(32)
        # viser prints a banner with its own address whatever ``verbose`` says; no one is
        # to open that address (the console's link is the one to open), so it is not shown.
        with contextlib.redirect_stdout(io.StringIO()):
            self.server = viser.ViserServer(host=VISER_HOST, port=port, label="askhelp console", verbose=False)
        self._admitted: dict[int, str] = {}
        """The connections the proxy made, each with the operator it named."""
        self._admit_only_the_proxy()
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_logo=False)
        self._desk: OperatorDesk | None = None
        self._lock = threading.Lock()
        self._views: dict[int, _PageView] = {}
        self._stopped = threading.Event()
        self.server.on_client_connect(self._page_opened)
        self.server.on_client_disconnect(self._page_closed)

    @property
    def port(self) -> int:
        return self.server.get_port()

    def _admit_only_the_proxy(self) -> None:
        """Close every viser connection that does not show the proxy's secret, before its
        first message. viser runs its connect callbacks before it starts sending, and
        keeps the connection, with the handshake's headers, where this callback can read
        them; a page's own content is made only once viser counts it connected (after its
        first message), for a connection let in here."""
        infra = self.server._websock_server
        expected = self.secret.encode()

        @infra.on_client_connect
        async def admit(conn: viser.infra.WebsockClientConnection) -> None:
            connection = infra._live_connections.get(conn.client_id)
            if connection is None:
                return
            request = connection.request
            given = request.headers.get(PROXY_HEADER, "") if request is not None else ""
            if not secrets.compare_digest(given.encode("utf-8", "replace"), expected):
                await connection.close(1008, "only the console's own proxy may connect")
                return
            try:
                operator = check_operator(request.headers.get(OPERATOR_HEADER, ""))
            except BadOperatorName:
                await connection.close(1008, "not an operator's name")
                return
            self._admitted[conn.client_id] = operator

        @infra.on_client_disconnect
        async def forget(conn: viser.infra.WebsockClientConnection) -> None:
            self._admitted.pop(conn.client_id, None)

    def _page_opened(self, client: viser.ClientHandle) -> None:
        operator = self._admitted.get(client.client_id)
        if operator is None:
            return  # not a connection of the proxy's (already closed)
        with self._lock:
            self._views[client.client_id] = _PageView(client, operator)
        self.refresh()

    def _page_closed(self, client: viser.ClientHandle) -> None:
        with self._lock:
            self._views.pop(client.client_id, None)

    def attach(self, desk: OperatorDesk) -> None:
        """Show the desk's robots from now on, whichever robots they are."""
        self._desk = desk
        desk.add_listener(self.refresh)
        self.refresh()
        threading.Thread(target=self._tick_tiles, name="console-tiles", daemon=True).start()

    def refresh(self) -> None:
        """The pages' large views and HUDs (after any robot's new frame or state)."""
        desk = self._desk
        if desk is None:
            return
        with self._lock:
            robots = desk.robots
            for view in list(self._views.values()):
                view.refresh(desk, robots)

    def _tick_tiles(self) -> None:
        """The fleet's tiles, every :data:`TILES_EVERY_S`, all at once: each robot's tile
        still shows every frame at the default 4 steps/s, and the page gets one batch
        of images a tick instead of one message per robot step, which keeps its
        thread free for the frame its operator waits for."""
        while not self._stopped.wait(TILES_EVERY_S):
            desk = self._desk
            if desk is None:
                continue
            robots = desk.robots
            if len(robots) < 2:
                continue
            with self._lock:
                for view in list(self._views.values()):
                    view.refresh_tiles(robots)

    def stop(self) -> None:
        self._stopped.set()
        self.server.stop()
