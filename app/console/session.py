"""A live console session: the step loop with a person as the helper.

The loop runs in its own thread. While the robot drives it steps at the chosen
autonomous rate; when the gate asks for help it waits for the operator's action
(one discrete action per input, as in the paper) and records how long the operator
took to respond. Everything the operator may see or do goes through this class, so
the HTTP routes and the viser page stay thin. It knows nothing of HTTP.
"""

from __future__ import annotations

import math
import threading
import time
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import cv2
import numpy as np

from app.agents import build_agent
from app.console.store import SessionStore
from app.episode import EpisodeRun, StepRecord
from app.gates import build_gate
from app.runner import select_episodes
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv

_MOVES = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
RED = (230, 40, 40)  # the robot drives
BLUE = (40, 110, 255)  # help requested


class NotInHelpMode(RuntimeError):
    """An operator action arrived while the robot, not the operator, is driving."""


class SessionNotRunning(RuntimeError):
    pass


@dataclass
class ConsoleSettings:
    step_rate_hz: float = 4.0
    """Autonomous steps per second (the operator can follow what the robot does)."""
    render_width: int = 320
    render_height: int = 240
    """The display is rendered at this size and scaled up: pybullet's TinyRenderer takes
    ~180 ms at 640x480 but ~45 ms at 320x240, which keeps input-to-frame latency low."""
    display_height: int = 480
    border_px: int = 14


def decorate(frame: np.ndarray, help_requested: bool, settings: ConsoleSettings) -> np.ndarray:
    """Scale to the display size and draw the border (and the help banner) into the pixels."""
    h = settings.display_height
    w = int(round(frame.shape[1] * h / frame.shape[0]))
    img = cv2.resize(frame, (w, h), interpolation=cv2.INTER_LINEAR)
    color = BLUE if help_requested else RED
    b = settings.border_px
    img[:b], img[-b:], img[:, :b], img[:, -b:] = color, color, color, color
    if help_requested:
        cv2.rectangle(img, (b, b), (w - b, b + 44), BLUE, -1)
        cv2.putText(img, "HELP REQUESTED", (w // 2 - 150, b + 32), cv2.FONT_HERSHEY_SIMPLEX, 1.0, (255, 255, 255),
                    2, cv2.LINE_AA)
    return img


class ConsoleSession:
    def __init__(self, episodes: Sequence[Episode], agent: str, gate: str, store: SessionStore,
                 n_episodes: int | None = None, seed: int = 0, config: SimConfig | None = None,
                 settings: ConsoleSettings | None = None, session_id: str | None = None,
                 scenario_label: str = "") -> None:
        self.config = config or SimConfig()
        self.settings = settings or ConsoleSettings()
        self.plan = select_episodes(list(episodes), n_episodes or len(episodes), seed)
        self.agent_spec, self.gate_spec = agent, gate
        self.agent = build_agent(agent, self.config)
        self.gate = build_gate(gate, self.config)
        self.store = store
        self.session_id = session_id or uuid.uuid4().hex[:12]
        self.env = PointNavEnv([self.plan[0][0]], self.config)
        self._cv = threading.Condition()
        self._status = "idle"  # idle | running | paused | finished | stopped
        self._run: EpisodeRun | None = None
        self._index = -1
        self._pending_action: Action | None = None
        self._help_since: float | None = None
        self._first_response_pending = False
        self._skip = False
        self._last_summary: dict | None = None
        self._frame: np.ndarray | None = None
        self._frame_seq = 0
        self._views: dict[tuple[float, float, float], np.ndarray] = {}
        self._last_human_action: Action | None = None
        self._listeners: list[Callable[[], None]] = []
        self._thread: threading.Thread | None = None
        self._error: str | None = None
        store.start_session(self.session_id, scenario_label, agent, gate)

    # -- control ---------------------------------------------------------------------
    def add_listener(self, fn: Callable[[], None]) -> None:
        """Called (from the loop thread) after every new frame or state change."""
        self._listeners.append(fn)

    def start(self) -> None:
        with self._cv:
            if self._status in ("running", "paused"):
                return
            if self._status in ("finished", "stopped"):
                raise SessionNotRunning(f"session {self.session_id} is {self._status}")
            self._status = "running"
            self._thread = threading.Thread(target=self._loop, name=f"console-{self.session_id}", daemon=True)
            self._thread.start()
            self._cv.notify_all()

    def pause(self) -> None:
        with self._cv:
            if self._status == "running":
                self._status = "paused"
                self._cv.notify_all()
        self._notify()

    def resume(self) -> None:
        with self._cv:
            if self._status == "paused":
                self._status = "running"
                self._cv.notify_all()
        self._notify()

    def skip(self) -> None:
        """End the current episode now (recorded as skipped) and go on to the next."""
        with self._cv:
            self._skip = True
            self._cv.notify_all()

    def stop(self) -> None:
        with self._cv:
            if self._status not in ("finished", "stopped"):
                self._status = "stopped"
            self._cv.notify_all()
        if self._thread and self._thread is not threading.current_thread():
            self._thread.join(timeout=5)
        self.store.end_session(self.session_id)
        self._notify()

    def set_step_rate(self, hz: float) -> None:
        if not (0.2 <= hz <= 30):
            raise ValueError("step rate must be between 0.2 and 30 steps per second")
        with self._cv:
            self.settings = replace(self.settings, step_rate_hz=float(hz))
            self._cv.notify_all()

    def submit_action(self, action: Action | str | int) -> None:
        """The operator's input. Refused unless help is being requested right now."""
        act = Action.parse(action)
        with self._cv:
            if self._status != "running" or self._run is None or self._help_since is None:
                raise NotInHelpMode("the robot is not asking for help: input is ignored")
            self._pending_action = act
            self._cv.notify_all()

    # -- reading -----------------------------------------------------------------------
    @property
    def help_requested(self) -> bool:
        return self._help_since is not None

    def frame(self) -> tuple[int, np.ndarray | None]:
        return self._frame_seq, self._frame

    def state(self) -> dict:
        with self._cv:
            run = self._run
            st = {"session_id": self.session_id, "status": self._status, "mode": "help" if self.help_requested
                  else "autonomous", "help_requested": self.help_requested, "episode_number": self._index + 1,
                  "episodes_total": len(self.plan), "agent": self.agent_spec, "gate": self.gate_spec,
                  "step_rate_hz": self.settings.step_rate_hz, "frame_seq": self._frame_seq,
                  "last_episode": self._last_summary, "error": self._error}
            if run is not None:
                rec = run.record
                x, y = self.env.sim.position
                st.update({"episode_id": run.episode.episode_id, "position": [round(x, 3), round(y, 3)],
                           "heading_deg": round(math.degrees(self.env.sim.heading), 1),
                           "goal": list(run.episode.goal),
                           "distance_to_goal": round(float(run.observation["pointgoal_with_gps_compass"][0]), 3),
                           "steps": rec.steps, "human_steps": rec.human_steps,
                           "interaction_rate": round(rec.human_steps / rec.steps, 3) if rec.steps else 0.0})
            return st

    # -- the loop ----------------------------------------------------------------------
    def _notify(self) -> None:
        for fn in list(self._listeners):
            try:
                fn()
            except Exception:  # a broken listener must not stop the robot
                pass

    def _pose(self) -> tuple[float, float, float]:
        sim = self.env.sim
        return (*sim.position, sim.heading)

    def _view(self, pose: tuple[float, float, float]) -> np.ndarray:
        """The display render at ``pose``, from the cache of views rendered ahead."""
        raw = self._views.get(pose)
        if raw is None:
            raw = self.env.sim.render(self.settings.render_width, self.settings.render_height, pose=pose)
            self._views[pose] = raw
        return raw

    def _publish(self, help_requested: bool) -> None:
        pose = self._pose()
        raw = self._view(pose)
        self._views = {pose: raw}  # views rendered ahead from the last pose are stale now
        self._frame = decorate(raw, help_requested, self.settings)
        self._frame_seq += 1
        self._notify()

    def _render_ahead(self) -> bool:
        """While the operator decides, render the view one of their next moves would show
        (the last move first, since held keys repeat it), so the frame is ready the moment
        the input arrives: rendering is most of the key-to-frame latency. Returns False
        when every candidate is rendered."""
        order = [self._last_human_action] if self._last_human_action in _MOVES else []
        order += [a for a in _MOVES if a not in order]
        for act in order:
            pose = self.env.sim.peek(act)
            if pose not in self._views:
                self._view(pose)
                return True
        return False

    def _begin_next(self) -> bool:
        self._index += 1
        if self._index >= len(self.plan):
            return False
        ep, seed = self.plan[self._index]
        self._run = EpisodeRun(self.env, ep, seed, self.agent, self.gate, helper_name="human")
        self.store.start_episode(self.session_id, self._index, ep.episode_id)
        self._help_since = None
        return True

    def _finish_episode(self, status: str) -> None:
        run = self._run
        assert run is not None
        self.store.finish_episode(self.session_id, self._index, run.record, status=status)
        self._last_summary = {**{k: v for k, v in run.record.row().items()
                                 if k in ("episode_id", "success", "spl", "steps", "human_steps",
                                          "interaction_rate", "help_requests")}, "status": status}

    def _loop(self) -> None:
        try:
            self._loop_body()
        except Exception as exc:  # keep the server alive; show the operator what broke
            with self._cv:
                self._error = f"{exc.__class__.__name__}: {exc}"
                self._status = "stopped"
            self._notify()

    def _loop_body(self) -> None:
        if self._run is None and not self._begin_next():
            return
        self._publish(False)
        next_tick = time.monotonic()
        while True:
            with self._cv:
                while self._status == "paused":
                    self._cv.wait(0.1)
                if self._status in ("stopped", "finished"):
                    return
                if self._skip:
                    self._skip = False
                    self._help_since = None
                    self._pending_action = None
                    self._finish_episode("skipped")
                    if not self._begin_next():
                        self._status = "finished"
                        self._notify()
                        return
                    publish_now = True
                else:
                    publish_now = False
            if publish_now:
                self._publish(False)
            run = self._run
            decision = run.decide()
            response = None
            if decision.help_requested:
                with self._cv:
                    if self._help_since is None:
                        self._help_since = time.monotonic()
                        self._first_response_pending = True
                        entering = True
                    else:
                        entering = False
                if entering:
                    self._publish(True)
                ahead = True
                with self._cv:
                    while (self._pending_action is None and self._status == "running" and not self._skip):
                        if ahead:
                            self._cv.release()
                            try:
                                ahead = self._render_ahead()
                            finally:
                                self._cv.acquire()
                        else:
                            self._cv.wait(0.1)
                    if self._pending_action is None:
                        continue  # paused, stopped or skipped while waiting
                    action = self._pending_action
                    self._pending_action = None
                    self._last_human_action = action
                    if self._first_response_pending:
                        response = time.monotonic() - self._help_since
                        self._first_response_pending = False
                step = run.execute(action)
                next_tick = time.monotonic()
                self._after_step(step, response, help_shown=True)
                continue
            else:
                with self._cv:
                    self._help_since = None
                    delay = next_tick - time.monotonic()
                    if delay > 0:
                        self._cv.wait(delay)
                    if self._status != "running" or self._skip:
                        continue
                step = run.execute(None)
                next_tick = max(next_tick + 1.0 / self.settings.step_rate_hz, time.monotonic())
                self._after_step(step, None, help_shown=False)

    def _after_step(self, step: StepRecord, response: float | None, help_shown: bool) -> None:
        """Record the step, show the moved view at once (with the border of the mode it
        was taken in), then ask the gate about the next step and redraw the border only if
        the mode changed: the nav forward pass and the gate stay off the operator's
        key-to-frame path."""
        self.store.record_step(self.session_id, self._index, step, response)
        run = self._run
        assert run is not None
        if not run.done:
            self._publish(help_shown)
        if run.done:
            with self._cv:
                self._help_since = None
                self._finish_episode("finished")
                more = self._begin_next()
                if not more:
                    self._status = "finished"
            self._publish(False)
            if not more:
                self.store.end_session(self.session_id)
            return
        nxt = run.decide()
        with self._cv:
            if not nxt.help_requested:
                self._help_since = None
            elif self._help_since is None:
                self._help_since = time.monotonic()
                self._first_response_pending = True
        if nxt.help_requested != help_shown:
            self._publish(nxt.help_requested)

    def close(self) -> None:
        self.stop()
        self.env.close()
