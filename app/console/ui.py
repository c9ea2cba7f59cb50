"""The viser side of the console: the egocentric frame and the HUD.

viser shows what the operator needs to see (the frame with its red or blue border,
the HUD, the key map). Everything that changes the session (start, pause, skip, the
operator's actions) goes through the FastAPI routes instead, where the driving token
is checked: viser itself has no authentication.
"""

from __future__ import annotations

import threading

import numpy as np
import viser

from app.console.desk import OperatorDesk
from app.console.keymap import help_markdown
from app.sim.config import SimConfig


def _hud(state: dict) -> str:
    if state.get("status") == "idle":
        return "**Ready.** Press *Start* to begin the session."
    mode = "**HELP REQUESTED: you drive**" if state.get("help_requested") else "**robot driving** (input ignored)"
    lines = [mode, "",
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


class ConsoleUI:
    def __init__(self, host: str, port: int) -> None:
        self.server = viser.ViserServer(host=host, port=port, label="askhelp console", verbose=False)
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_logo=False)
        blank = np.zeros((SimConfig.display_height, SimConfig.display_width, 3), np.uint8)
        self.image = self.server.gui.add_image(blank, format="jpeg", jpeg_quality=85, label=None)
        self.hud = self.server.gui.add_markdown("**Ready.**")
        self.keymap = self.server.gui.add_markdown(help_markdown())
        self._desk: OperatorDesk | None = None
        self._lock = threading.Lock()
        self._shown_frame: tuple[str, int] | None = None
        self._shown_hud = ""

    @property
    def port(self) -> int:
        return self.server.get_port()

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
            robot = desk.shown()
            seq, frame = robot.frame()
            # Frames are numbered per robot: another session's frame 1 is a new frame too.
            if frame is not None and (robot.session_id, seq) != self._shown_frame:
                self.image.image = frame
                self._shown_frame = (robot.session_id, seq)
            hud = _hud(desk.state())
            if hud != self._shown_hud:
                self.hud.content = hud
                self._shown_hud = hud
            # Send now rather than at the end of viser's ~16 ms batching window.
            self.server.flush()

    def stop(self) -> None:
        self.server.stop()
