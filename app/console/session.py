"""A live console session: the step loop with a person as the helper.

The loop runs in its own thread. While the robot drives it steps at the chosen
autonomous rate; when the gate asks for help it waits for the operator's action
(one discrete action per input, as in the paper) and records how long the operator
took to respond. Everything the operator may see or do goes through this class, so
the HTTP routes and the viser page stay thin. It knows nothing of HTTP.
"""

from __future__ import annotations

import json
import logging
import math
import threading
import time
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from app import metrics
from app.agents import build_agent
from app.console.frame import FrameMode, FrameSettings, decorate
from app.console.settings import STEP_RATE
from app.console.store import SessionStore
from app.episode import EpisodeRun
from app.gates import build_gate
from app.records import StepRecord
from app.scenarios.loader import Episode, ScenarioError
from app.scenarios.sampling import select_episodes
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.studies.aids import OperatorAids
from app.studies.protocol import PlanItem
from app.takeover import TakeoverConfig

log = logging.getLogger(__name__)

_MOVES = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
_OPERATOR_LEFT = "operator disconnected"
_RENDER_AHEAD_AFTER_S = 0.05
"""Rendering ahead waits this long after a frame is shown: pybullet holds the GIL while it
renders, so an input that follows the frame at once would otherwise wait for a
speculative render before its own."""


class NotInHelpMode(RuntimeError):
    """An operator action arrived while the robot, not the operator, is driving."""


class SessionNotRunning(RuntimeError):
    pass


@dataclass
class ConsoleSettings:
    step_rate_hz: float = STEP_RATE.default_hz
    """Autonomous steps per second (the operator can follow what the robot does)."""
    frame: FrameSettings = field(default_factory=FrameSettings)
    """How the display frame is rendered and drawn (app.console.frame)."""


@dataclass
class ActionTicket:
    """An operator action on its way to the robot. ``done`` is set once the step it
    caused is committed to the recording (``status == "recorded"``, ``step`` its
    number), or once it was dropped unexecuted (skip, pause, stop, or a newer input)."""

    action: Action
    done: threading.Event = field(default_factory=threading.Event)
    status: str = "pending"
    step: int | None = None

    def settle(self, status: str, step: int | None = None) -> None:
        self.status, self.step = status, step
        self.done.set()


def plain_plan(episodes: Sequence[Episode], n: int | None, seed: int, agent: str, gate: str,
               takeover: str = "per-step") -> list[PlanItem]:
    """A session without a protocol: ``n`` episodes drawn with ``seed``, one condition."""
    TakeoverConfig.parse(takeover)  # a bad spec fails here, before the session starts
    return [PlanItem(ep, s, agent, gate, takeover=takeover)
            for ep, s in select_episodes(list(episodes), n or len(episodes), seed)]


class ConsoleSession:
    """One operator's session: a plan of episodes (each with its agent and gate),
    played in order and recorded as it goes. ``resume_from`` continues a recorded
    session: the attempts a crash cut short are marked interrupted and their episodes
    are played again; finished ones are not."""

    def __init__(self, plan: Sequence[PlanItem], store: SessionStore, scenario: str = "",
                 config: SimConfig | None = None, settings: ConsoleSettings | None = None,
                 session_id: str | None = None, participant: str = "", protocol: str = "",
                 resume: bool = False) -> None:
        if not plan:
            raise ValueError("a session needs at least one episode")
        self.config = config or SimConfig()
        self.settings = settings or ConsoleSettings()
        self.plan = list(plan)
        self.participant, self.protocol, self.scenario = participant, protocol, scenario
        self._policies: dict[tuple[str, str], tuple] = {}
        self.store = store
        self.session_id = session_id or uuid.uuid4().hex[:12]
        self.env = PointNavEnv([self.plan[0].episode], self.config)
        self._cv = threading.Condition()
        self._status = "idle"  # idle | running | paused | finished | stopped
        self._pause_reason = ""
        self._run: EpisodeRun | None = None
        self._index = -1
        self._attempt = 0
        self._ticket: ActionTicket | None = None
        self._help_since: float | None = None
        self._first_response_pending = False
        self._skip = False
        self._hand_back = False
        self._last_summary: dict | None = None
        self._frame: np.ndarray | None = None
        self._frame_seq = 0
        self._aids = self.plan[0].aids
        """The aids of the episode being played (or, before the start, of the first)."""
        self._views: dict[tuple[float, float, float], np.ndarray] = {}
        self._published_at = 0.0
        self._last_human_action: Action | None = None
        self._operators = 0
        self._operator_seen = False
        self._listeners: list[Callable[[], None]] = []
        self._broken_listeners: set[int] = set()
        self._thread: threading.Thread | None = None
        self._error: str | None = None
        self.interrupted: list[tuple[int, int]] = []
        if resume:
            self.interrupted = store.mark_interrupted(self.session_id)
            store.reopen_session(self.session_id)
            self._completed = store.completed_indices(self.session_id)
        else:
            first = self.plan[0]
            store.start_session(self.session_id, scenario, first.agent, first.gate, participant, protocol,
                                [it.spec() for it in self.plan])
            self._completed = set()
        self._show_ready()

    @classmethod
    def resume_from(cls, store: SessionStore, session_id: str, **kwargs) -> ConsoleSession:
        """Rebuild a recorded session's plan from the recording and continue it."""
        from app.scenarios.bundled import pooled_episodes

        row = store.session(session_id)
        if row is None:
            raise SessionNotRunning(f"no session {session_id!r} in {store.path}")
        if row["status"] == "finished":
            raise SessionNotRunning(f"session {session_id} is already finished")
        by_id = {e.episode_id: e for e in pooled_episodes(row["scenario"])}
        specs = json.loads(row["plan_json"])
        missing = sorted({s["episode_id"] for s in specs} - set(by_id))
        if missing:
            raise SessionNotRunning(f"session {session_id}: episodes not in {row['scenario']}: {', '.join(missing)}")
        # A plan recorded before the operator aids existed was begun without any: it goes on so.
        plan = [PlanItem(by_id[s["episode_id"]], int(s["seed"]), s["agent"], s["gate"], s["condition"], s["block"],
                         s.get("takeover", "per-step"),
                         OperatorAids.model_validate(s["operator_aids"]) if "operator_aids" in s else OperatorAids.none())
                for s in specs]
        return cls(plan, store, scenario=row["scenario"], session_id=session_id, participant=row["participant"],
                   protocol=row["protocol"], resume=True, **kwargs)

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

    def pause(self, reason: str = "paused") -> None:
        with self._cv:
            if self._status == "running":
                self._status, self._pause_reason = "paused", reason
                self._drop_ticket()
                self._cv.notify_all()
        self._notify()

    def resume(self) -> None:
        with self._cv:
            if self._status == "paused":
                self._status, self._pause_reason = "running", ""
                self._cv.notify_all()
        self._notify()

    def skip(self) -> None:
        """End the current episode now (recorded as skipped) and go on to the next."""
        with self._cv:
            self._skip = True
            self._drop_ticket()
            self._cv.notify_all()

    def hand_back(self) -> str | None:
        """The operator hands control back to the robot (their ``R`` key). Returns why
        not, or None once the session loop has been told: it ends the takeover before
        the next step, and the robot drives that step."""
        with self._cv:
            run = self._run
            if run is None or self._status != "running" or not self.help_requested:
                return "no takeover to hand back: the robot is driving"
            take = run.open_takeover
            if take is None:
                return run.hand_back()  # the reason: per-step help has no takeover
            if not take.may_release(run.takeover_config):
                return f"a takeover lasts at least {run.takeover_config.min_steps} steps"
            self._hand_back = True
            self._cv.notify_all()
        return None

    def stop(self) -> None:
        with self._cv:
            was = self._status
            if self._status not in ("finished", "stopped"):
                self._status = "stopped"
            self._drop_ticket()
            self._cv.notify_all()
        if self._thread and self._thread is not threading.current_thread():
            self._thread.join(timeout=5)
        if was not in ("finished", "stopped"):
            self.store.end_session(self.session_id, "stopped")
        self._notify()

    def set_step_rate(self, hz: float) -> None:
        hz = STEP_RATE.check(hz)
        with self._cv:
            self.settings = replace(self.settings, step_rate_hz=hz)
            self._cv.notify_all()

    def submit_action(self, action: Action | str | int) -> ActionTicket:
        """The operator's input. Refused unless help is being requested right now. A newer
        input replaces one not yet taken (which is settled as dropped)."""
        act = Action.parse(action)
        with self._cv:
            if self._status != "running" or self._run is None or self._help_since is None:
                raise NotInHelpMode("the robot is not asking for help: input is ignored")
            self._drop_ticket()
            self._ticket = ActionTicket(act)
            self._cv.notify_all()
            return self._ticket

    def _drop_ticket(self) -> None:
        if self._ticket is not None:
            self._ticket.settle("dropped")
            self._ticket = None

    # -- operator presence --------------------------------------------------------------
    def operator_joined(self) -> None:
        """A page that may drive connected. If the session paused because the operator
        left while help was requested, it goes on."""
        with self._cv:
            self._operators += 1
            self._operator_seen = True
            if self._status == "paused" and self._pause_reason == _OPERATOR_LEFT:
                self._status, self._pause_reason = "running", ""
            self._cv.notify_all()
        self._notify()

    def operator_left(self) -> None:
        with self._cv:
            self._operators = max(0, self._operators - 1)
            self._cv.notify_all()
        self._notify()

    def _operator_missing(self) -> bool:
        """Only once an operator page has connected: a scripted client driving through
        the REST API alone never needs a page."""
        return self._operator_seen and self._operators == 0

    # -- reading -----------------------------------------------------------------------
    @property
    def help_requested(self) -> bool:
        return self._help_since is not None

    @property
    def status(self) -> str:
        return self._status

    def frame(self) -> tuple[int, np.ndarray | None]:
        return self._frame_seq, self._frame

    def current_item(self) -> PlanItem | None:
        """The item being played; before the start, the one that will be played first."""
        if self._index < 0:
            return next((it for i, it in enumerate(self.plan) if i not in self._completed), None)
        return self.plan[self._index] if self._index < len(self.plan) else None

    def trajectory(self) -> list[tuple[float, float]]:
        """The current episode's positions so far (the coordinator's map; never the operator's)."""
        run = self._run
        if run is None:
            return []
        return [tuple(run.episode.start)] + [(s.x, s.y) for s in list(run.record.trajectory)]

    @property
    def aids(self) -> OperatorAids:
        """The operator aids of the episode being played (before the start: the first's)."""
        return self._aids

    def state(self) -> dict:
        with self._cv:
            run = self._run
            item = self.current_item()
            st = {"session_id": self.session_id, "status": self._status, "pause_reason": self._pause_reason,
                  "mode": "help" if self.help_requested else "autonomous", "help_requested": self.help_requested,
                  "episode_number": self._index + 1, "episodes_total": len(self.plan),
                  "participant": self.participant, "protocol": self.protocol,
                  "condition": item.condition if item else "", "block": item.block if item else 0,
                  "attempt": self._attempt, "agent": item.agent if item else self.plan[0].agent,
                  "gate": item.gate if item else self.plan[0].gate, "operators": self._operators,
                  "step_rate_hz": self.settings.step_rate_hz, "frame_seq": self._frame_seq,
                  "last_episode": self._last_summary, "error": self._error,
                  "takeover": self._takeover_state(run, item), "operator_aids": self._aids.model_dump()}
            if run is not None:
                rec = run.record
                x, y = self.env.sim.position
                distance, angle = (float(v) for v in run.observation["pointgoal_with_gps_compass"])
                st.update({"episode_id": run.episode.episode_id, "position": [round(x, 3), round(y, 3)],
                           "heading_deg": round(math.degrees(self.env.sim.heading), 1),
                           "goal": list(run.episode.goal),
                           "distance_to_goal": round(distance, 3),
                           "goal_angle_deg": round(math.degrees(angle), 1),
                           "steps": rec.steps, "human_steps": rec.human_steps,
                           "interaction_rate": round(metrics.interaction_rate(rec.human_steps, rec.steps), 3)})
            return st

    # -- the loop ----------------------------------------------------------------------
    def _notify(self) -> None:
        """Tell the listeners; a broken one must not stop the robot. Its first failure is
        logged with the traceback; repeats (it is called on every frame) only at DEBUG,
        so one broken page cannot fill the log."""
        for fn in list(self._listeners):
            try:
                fn()
            except Exception:
                if id(fn) in self._broken_listeners:
                    log.debug("session %s: listener %r failed again", self.session_id, fn, exc_info=True)
                else:
                    self._broken_listeners.add(id(fn))
                    log.exception("session %s: listener %r failed (further failures are logged at DEBUG)",
                                  self.session_id, fn)

    def _pose(self) -> tuple[float, float, float]:
        sim = self.env.sim
        return (*sim.position, sim.heading)

    def _view(self, pose: tuple[float, float, float]) -> np.ndarray:
        """The display render at ``pose``, from the cache of views rendered ahead."""
        raw = self._views.get(pose)
        if raw is None:
            raw = self.env.sim.render(self.settings.frame.render_width, self.settings.frame.render_height, pose=pose)
            self._views[pose] = raw
        return raw

    def _draw(self, mode: FrameMode, pointgoal: np.ndarray) -> None:
        """The frame at the current pose, with the bearing the sensor reads there if that aid is on."""
        pose = self._pose()
        raw = self._view(pose)
        self._views = {pose: raw}  # views rendered ahead from the last pose are stale now
        bearing = (float(pointgoal[0]), float(pointgoal[1])) if self._aids.bearing else None
        self._frame = decorate(raw, mode, self.settings.frame, bearing)
        self._frame_seq += 1

    def _show_ready(self) -> None:
        """Before the start, the first episode's start view with a grey border, so the
        operator sees where the robot is instead of a black box."""
        item = self.current_item()
        if item is None:
            return
        try:
            self.env.reset(seed=item.seed, options={"episode": item.episode})
        except ScenarioError as exc:  # the session loop reports it when it reaches the episode
            log.warning("session %s: no start view for %s: %s", self.session_id, item.episode.episode_id, exc)
            return
        self._aids = item.aids
        self._draw("ready", self.env.pointgoal())

    def _publish(self, help_requested: bool) -> None:
        run = self._run
        assert run is not None
        self._draw("help" if help_requested else "autonomous", run.observation["pointgoal_with_gps_compass"])
        self._notify()
        self._published_at = time.monotonic()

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

    def _policies_for(self, item: PlanItem) -> tuple:
        key = (item.agent, item.gate)
        if key not in self._policies:
            self._policies[key] = (build_agent(item.agent, self.config), build_gate(item.gate, self.config))
        return self._policies[key]

    def _takeover_state(self, run: EpisodeRun | None, item: PlanItem | None) -> dict:
        """How help is given in this episode, and the takeover the operator is in."""
        take = run.open_takeover if run is not None else None
        last = run.last_released_by if run is not None else None
        return {"mode": (item or self.plan[0]).takeover,
                "open": take is not None, "steps": take.steps if take else 0,
                "last_released_by": {"helper": "operator"}.get(last, last)}
        # No running time here: the state is pushed whenever it changes, and a clock would
        # change it every tenth of a second; the page keeps the takeover's time itself.

    def _begin_next(self) -> bool:
        self._index += 1
        while self._index in self._completed:
            self._index += 1
        if self._index >= len(self.plan):
            return False
        item = self.plan[self._index]
        agent, gate = self._policies_for(item)
        self._run = EpisodeRun(self.env, item.episode, item.seed, agent, gate, helper_name="human",
                               takeover=TakeoverConfig.parse(item.takeover), scripted_helper=False)
        self._hand_back = False
        self._views = {}  # another scene may share a pose with the last one
        self._aids = item.aids
        self._attempt = self.store.start_episode(self.session_id, self._index, item.episode.episode_id,
                                                 item.condition, item.block, item.aids)
        log.debug("session %s: episode %d/%d (%s, attempt %d), agent %s, gate %s", self.session_id, self._index + 1,
                  len(self.plan), item.episode.episode_id, self._attempt, item.agent, item.gate)
        self._help_since = None
        return True

    def _finish_episode(self, status: str) -> None:
        run = self._run
        assert run is not None
        self.store.finish_episode(self.session_id, self._index, self._attempt, run.record, status=status)
        self._last_summary = {**{k: v for k, v in run.record.row().items()
                                 if k in ("episode_id", "success", "spl", "steps", "human_steps",
                                          "interaction_rate", "help_requests")}, "status": status}
        log.info("session %s: episode %d/%d %s %s: success %s, %d steps (%d by the operator)", self.session_id,
                 self._index + 1, len(self.plan), run.episode.episode_id, status, run.record.success,
                 run.record.steps, run.record.human_steps)

    def _loop(self) -> None:
        try:
            self._loop_body()
        except Exception as exc:  # keep the server alive; show the operator what broke
            log.exception("session %s stopped: the session loop failed in episode %d (attempt %d)",
                          self.session_id, self._index + 1, self._attempt)
            with self._cv:
                self._error = f"{exc.__class__.__name__}: {exc}"
                self._status = "stopped"
            self._notify()

    def _loop_body(self) -> None:
        if self._run is None and not self._begin_next():
            with self._cv:
                self._status = "finished"
            self.store.end_session(self.session_id, "finished")
            self._notify()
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
                    self._drop_ticket()
                    self._finish_episode("skipped")
                    if not self._begin_next():
                        self._status = "finished"
                        self.store.end_session(self.session_id, "finished")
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
                    while self._ticket is None and self._status == "running" and not self._skip \
                            and not self._hand_back:
                        if self._operator_missing():
                            # The operator's page dropped while the robot needs them: wait for
                            # them rather than let anything else drive.
                            self._status, self._pause_reason = "paused", _OPERATOR_LEFT
                            self._cv.notify_all()
                            break
                        grace = self._published_at + _RENDER_AHEAD_AFTER_S - time.monotonic()
                        if ahead and grace <= 0:
                            self._cv.release()
                            try:
                                ahead = self._render_ahead()
                            finally:
                                self._cv.acquire()
                        else:
                            self._cv.wait(grace if ahead else 0.1)
                    if self._hand_back and self._ticket is None:
                        self._hand_back = False
                        if run.hand_back() is None:
                            self._help_since = None
                            self._first_response_pending = False
                    ticket, self._ticket = self._ticket, None
                    if ticket is not None:
                        self._last_human_action = ticket.action
                        if self._first_response_pending:
                            response = time.monotonic() - self._help_since
                            self._first_response_pending = False
                if ticket is None:
                    self._notify()  # the page shows why the robot waits
                    continue  # paused, stopped or skipped while waiting
                action = ticket.action
                step = run.execute(action)
                next_tick = time.monotonic()
                self._after_step(step, response, help_shown=True, ticket=ticket)
                continue
            else:
                with self._cv:
                    self._help_since = None
                    self._drop_ticket()  # input sent just before the robot took over
                    delay = next_tick - time.monotonic()
                    if delay > 0:
                        self._cv.wait(delay)
                    if self._status != "running" or self._skip:
                        continue
                step = run.execute(None)
                next_tick = max(next_tick + 1.0 / self.settings.step_rate_hz, time.monotonic())
                self._after_step(step, None, help_shown=False)

    def _after_step(self, step: StepRecord, response: float | None, help_shown: bool,
                    ticket: ActionTicket | None = None) -> None:
        """Record the step, show the moved view at once (with the border of the mode it
        was taken in), then ask the gate about the next step and redraw the border only if
        the mode changed: the nav forward pass and the gate stay off the operator's
        key-to-frame path."""
        self.store.record_step(self.session_id, self._index, self._attempt, step, response)
        if ticket is not None:
            ticket.settle("recorded", step.step)  # durable now: the operator's input is acknowledged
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
                self.store.end_session(self.session_id, "finished")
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
