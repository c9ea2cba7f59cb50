"""The viser side of the console: the egocentric frame, the fleet's tiles and the HUD.

viser shows what the operator needs to see (the frame with its red or blue border,
the HUD, the key map) as images and text in its side panel, never on its 3D canvas:
the page's script moves the images where the operator looks (the large view, and in a
fleet a tile per robot beside it). Everything that changes the session (start, pause,
skip, taking a robot, the operator's actions) goes through the FastAPI routes instead.

viser itself checks no ``Host``, ``Origin`` or token, so no page ever reaches it
directly: its server listens on 127.0.0.1 only, whatever address the console is bound
to, and lets in only connections that show the secret the console's own ``/viser``
proxy sends (:mod:`app.console.viser_proxy`, where the web rules are checked). Any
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

from app.console.desk import OperatorDesk
from app.console.frame import TILE_SIZE
from app.console.keymap import help_markdown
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


class ConsoleUI:
    """The viser page's content, on a viser server only the console's proxy can reach.
    ``port`` 0: any free port."""

    def __init__(self, port: int = 0, secret: str | None = None) -> None:
        self.secret = secret or secrets.token_urlsafe(32)
        # viser prints a banner with its own address whatever ``verbose`` says; no one is
        # to open that address (the console's link is the one to open), so it is not shown.
        with contextlib.redirect_stdout(io.StringIO()):
            self.server = viser.ViserServer(host=VISER_HOST, port=port, label="askhelp console", verbose=False)
        self._admit_only_the_proxy()
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_logo=False)
        blank = np.zeros((SimConfig.display_height, SimConfig.display_width, 3), np.uint8)
        self.image = self.server.gui.add_image(blank, format="jpeg", jpeg_quality=85, label=None)
        self.hud = self.server.gui.add_markdown("**Ready.**")
        self.keymap = self.server.gui.add_markdown(help_markdown())
        self._desk: OperatorDesk | None = None
        self._lock = threading.Lock()
        self._shown_frame: tuple[str, int] | None = None
        self._shown_hud = ""
        self._hud_key: tuple | None = None
        self._tiles: list[tuple[str, viser.GuiImageHandle]] = []
        """A fleet's tile images, one per robot in order (none for a console of one),
        each with the session it shows. Created after the large view, so the page's
        script finds them after it among viser's images."""
        self._tile_frames: dict[str, int] = {}

    @property
    def port(self) -> int:
        return self.server.get_port()

    def _admit_only_the_proxy(self) -> None:
        """Close every viser connection that does not show the proxy's secret, before its
        first message. viser runs its connect callbacks before it starts sending (the
        backlog of frames and the HUD included), and keeps the connection, with the
        handshake's headers, where this callback can read them; registered before any
        content exists, so a connection that slipped in earlier would have been sent
        nothing anyway."""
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

    def attach(self, desk: OperatorDesk) -> None:
        """Show the desk's robot from now on, whichever robot that is."""
        self._desk = desk
        desk.add_listener(self.refresh)
        self.refresh()

    def refresh(self) -> None:
        desk = self._desk
        if desk is None:
            return
        with self._lock:
            robots = desk.robots
            self._sync_tiles(robots)
            for (session_id, handle), r in zip(self._tiles, robots if self._tiles else [], strict=True):
                seq, tile = r.camera.tile()
                if tile is not None and self._tile_frames.get(session_id) != seq:
                    handle.image = tile
                    self._tile_frames[session_id] = seq
            robot = desk.shown()
            seq, frame = robot.frame()
            # Frames are numbered per robot: another session's frame 1 is a new frame too.
            if frame is not None and (robot.session_id, seq) != self._shown_frame:
                self.image.image = frame
                self._shown_frame = (robot.session_id, seq)
            # The HUD describes the shown robot and the queue: a robot only a tile shows
            # moving changes neither, and the desk's state need not be built for it.
            queue = tuple(r.number for r in desk.waiting())
            key = (robot.session_id, seq, robot.status, robot.help_requested, queue, desk.operators)
            if key != self._hud_key:
                self._hud_key = key
                hud = _hud(desk.state())
                if hud != self._shown_hud:
                    self.hud.content = hud
                    self._shown_hud = hud
            # Send now rather than at the end of viser's ~16 ms batching window.
            self.server.flush()

    def _sync_tiles(self, robots: list) -> None:
        """One tile image per robot of a fleet; rebuilt when the coordinator starts another."""
        ids = [r.session_id for r in robots] if len(robots) > 1 else []
        if ids == [sid for sid, _ in self._tiles]:
            return
        for _, handle in self._tiles:
            handle.remove()
        self._tile_frames = {}
        blank = np.zeros((TILE_SIZE[1], TILE_SIZE[0], 3), np.uint8)
        self._tiles = [(sid, self.server.gui.add_image(blank, format="jpeg", jpeg_quality=80, label=None))
                       for sid in ids]
        self.keymap.content = help_markdown(fleet=bool(ids))

    def stop(self) -> None:
        self.server.stop()
