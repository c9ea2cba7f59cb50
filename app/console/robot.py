"""A robot at the console: one simulator, its policies, the episodes it plays and their
recording.

A robot plays its session's plan in its own thread, through the same step loop as the
headless runner (:class:`app.episode.EpisodeRun`). While it drives, it steps at the
chosen autonomous rate; when its gate asks for help it waits for a helper's action (one
discrete action per input, as in the paper), records how long the first one took, and
acknowledges each only once the step it caused is committed. It knows nothing of HTTP,
of pages or of who helps it: the operator desk (:mod:`app.console.desk`) routes the
operator's input to it and, through its :class:`HelpLine`, tells it whether anyone is
there to answer.

Thread-safety: one condition (``_cv``) guards what the loop thread shares with its
callers (route handlers, the desk): the lifecycle, the help request, the position in
the plan, the current episode and the settings. The loop holds it to read or change
those, and while it begins an episode (the simulator's reset with it, so the state
never pairs one episode with another's pose) or records one's end. The steps, the
renders, the policies' forward passes and the loading of a condition's policies run
without it, so a caller does not wait for them.
"""

from __future__ import annotations

import logging
import math
import threading
import time
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Protocol

import numpy as np

from app import metrics
from app.agents import build_agent
from app.allocation import STUCK_WINDOW, Asking, stuck
from app.console.camera import DisplayCamera
from app.console.episode_stream import EpisodeStream
from app.console.frame import FrameSettings
from app.console.help_request import NOT_ASKING, ActionTicket, HelpRecord, HelpRequest, NotInHelpMode, StaleInput
from app.console.listeners import Listener, Listeners
from app.console.questionnaire_desk import QuestionnaireDesk
from app.console.session_state import QUESTIONNAIRE, SessionLifecycle, SessionState
from app.console.settings import STEP_RATE
from app.console.store import SessionStore
from app.episode import EpisodeRun, gate_reading
from app.gates import build_gate
from app.policy_api import Agent, HelpGate
from app.records import StepRecord
from app.scenarios.loader import ScenarioError
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.studies.aids import OperatorAids
from app.studies.protocol import PlanItem
from app.takeover import TakeoverConfig

log = logging.getLogger(__name__)

_MOVES = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
_RENDER_AHEAD_AFTER_S = 0.05
"""Rendering ahead waits this long after a frame is shown: pybullet holds the GIL while it
renders, so an input that follows the frame at once would otherwise wait for a
speculative render before its own."""
NO_TAKEOVER = "no takeover to hand back: the robot is driving"
STALE_VIEW = ("refused: the robot moved on its own since the view you acted on (frame {seen}; it moved at frame "
              "{moved}): look at the new view, then press again")
OTHER_ROBOT = "refused: you are on robot {robot} now, not robot {seen}: look at its view, then press again"


@dataclass
class RobotSettings:
    step_rate_hz: float = STEP_RATE.default_hz
    """Autonomous steps per second (the operator can follow what the robot does)."""
    frame: FrameSettings = field(default_factory=FrameSettings)
    """How the display frame is rendered and drawn (app.console.frame)."""


class HelpLine(Protocol):
    """Whoever answers a robot's requests for help (in the console, the operator desk)."""

    def unavailable(self) -> str | None:
        """Why nobody can answer now (the robot pauses, with this as the reason, rather
        than let anything else drive), or None."""


class _AnyoneMayAnswer:
    """A robot no desk has taken on: a scripted client may answer through the API."""

    def unavailable(self) -> str | None:
        return None


class Robot:
    """One robot's session: a plan of episodes (each with its agent and gate), played in
    order and recorded as it goes. With ``resume`` it continues the recorded session
    ``session_id``: the attempts a crash cut short are marked interrupted and their
    episodes played again; finished ones are not."""

    def __init__(self, plan: Sequence[PlanItem], store: SessionStore, scenario: str = "",
                 config: SimConfig | None = None, settings: RobotSettings | None = None,
                 session_id: str | None = None, participant: str = "", protocol: str = "",
                 resume: bool = False, number: int = 1, fleet: str = "",
                 questions: QuestionnaireDesk | None = None) -> None:
        self._stream = EpisodeStream(plan)
        self.number = number
        """The robot's number in its fleet (1, 2, ...; a console of one robot has robot 1)."""
        self.fleet = fleet
        """The id the robots of one fleet share (their sessions run side by side)."""
        self.config = config or SimConfig()
        self.settings = settings or RobotSettings()
        self.participant, self.protocol, self.scenario = participant, protocol, scenario
        self.store = store
        self.session_id = session_id or uuid.uuid4().hex[:12]
        self.env = PointNavEnv([self._stream.first.episode], self.config)
        self.camera = DisplayCamera(self.env, self.settings.frame)
        self._policies: dict[tuple[str, str], tuple[Agent, HelpGate]] = {}
        self._cv = threading.Condition()
        self._life = SessionLifecycle(self.session_id, store)
        self._help = HelpRequest()
        self._help_line: HelpLine = _AnyoneMayAnswer()
        self._run: EpisodeRun | None = None
        self._skip = False
        self._last_summary: dict | None = None
        self._last_request: HelpRecord | None = None
        self._requests = 0
        """Help requests recorded in the current attempt (they are numbered from 1)."""
        self._aids = self._stream.first.aids
        """The aids of the episode being played (or, before the start, of the first)."""
        self._published_at = 0.0
        self._own_move_frame = 0
        """The first frame that showed the robot where it went by itself (its last
        autonomous step, or the start of its episode): an action acting on an older
        frame is stale (:class:`StaleInput`)."""
        self._listeners = Listeners(f"session {self.session_id}")
        self._thread: threading.Thread | None = None
        self.questions = questions
        """The participant's questionnaires (a study session's; shared by its fleet), or None."""
        self.interrupted: list[tuple[int, int]] = []
        if resume:
            self.interrupted = store.mark_interrupted(self.session_id)
            store.reopen_session(self.session_id)
            self._stream.done = store.completed_indices(self.session_id)
        else:
            first = self._stream.first
            store.start_session(self.session_id, scenario, first.agent, first.gate, participant, protocol,
                                [it.spec() for it in self._stream.plan], fleet=fleet, robot=number,
                                questionnaires=questions.schedule.to_json() if questions else "")
        if questions is not None:
            questions.join(number, self.session_id, self._next_segment(), self.help_line_changed)
        self._show_ready()

    # -- who listens, who answers --------------------------------------------------------
    def add_listener(self, fn: Listener) -> None:
        """Called (mostly from the loop thread) after every new frame or state change."""
        self._listeners.add(fn)

    def remove_listener(self, fn: Listener) -> None:
        self._listeners.remove(fn)

    def answer_through(self, line: HelpLine) -> None:
        """Requests for help go to ``line`` from now on (the desk that takes the robot on)."""
        with self._cv:
            self._help_line = line
            self._cv.notify_all()

    def attend(self, attended: bool, large: bool | None = None) -> None:
        """The operator came to this robot (True) or went to another (False): its wait
        clock stops or runs, and an input sent before the operator moved on is dropped.
        ``large``: whether the page's large view shows it (default: when attended);
        a robot only the page's tiles show renders its frames at the tile's size."""
        large = attended if large is None else large
        if attended == self._help.attended and large != self.camera.small:
            return  # nothing changes (the desk says so after every frame): no need to wait for the lock
        with self._cv:
            if attended != self._help.attended or large == self.camera.small:
                self._help.attend(attended)
                self.camera.small = not large
                self._cv.notify_all()

    def help_line_changed(self) -> None:
        """Whoever answers came or went: a waiting loop looks again at once."""
        with self._cv:
            self._cv.notify_all()
        self._listeners.notify()

    # -- control ---------------------------------------------------------------------
    def start(self) -> None:
        with self._cv:
            if not self._life.start():
                return
            self._thread = threading.Thread(target=self._loop, name=f"console-{self.session_id}", daemon=True)
            self._thread.start()
            self._cv.notify_all()

    def pause(self, reason: str = "paused") -> None:
        with self._cv:
            if self._life.pause(reason):
                self._help.drop()
                self._help.hold(True)
                self._cv.notify_all()
        self._listeners.notify()

    def resume(self, only_after: str | None = None) -> None:
        """Go on after a pause; with ``only_after``, only after a pause for that reason."""
        with self._cv:
            if self._life.resume(only_after):
                self._help.hold(False)
            self._cv.notify_all()
        self._listeners.notify()

    def skip(self) -> None:
        """End the current episode now (recorded as skipped) and go on to the next."""
        with self._cv:
            self._skip = True
            self._help.drop()
            self._cv.notify_all()

    def stop(self) -> None:
        """End the session now (recorded as stopped, unless it had ended already)."""
        with self._cv:
            self._life.end(SessionState.STOPPED)
            self._help.drop()
            self._cv.notify_all()
        if self._thread and self._thread is not threading.current_thread():
            self._thread.join(timeout=5)
        self._listeners.notify()

    def close(self) -> None:
        self.stop()
        self.env.close()

    def set_step_rate(self, hz: float) -> None:
        hz = STEP_RATE.check(hz)
        with self._cv:
            self.settings = replace(self.settings, step_rate_hz=hz)
            self._cv.notify_all()

    def submit_action(self, action: Action | str | int, seen_frame: int | None = None,
                      seen_robot: int | None = None) -> ActionTicket:
        """The helper's input. Refused (NotInHelpMode) unless help is being requested
        right now, and (StaleInput, counted on the open request) when it names the frame
        it acted on (``seen_frame``, of robot ``seen_robot``) and the robot has moved on
        its own since, or the frame is another robot's. A newer input replaces one not
        yet taken (which is settled as dropped)."""
        act = action if isinstance(action, Action) else Action.parse(action)
        with self._cv:
            if self._life.state is not SessionState.RUNNING or self._run is None or not self._help.open:
                raise NotInHelpMode(NOT_ASKING)
            if seen_robot is not None and seen_robot != self.number:
                self._help.stale_inputs += 1
                raise StaleInput(OTHER_ROBOT.format(robot=self.number, seen=seen_robot), self.camera.seq, self.number)
            if seen_frame is not None and seen_frame < self._own_move_frame:
                self._help.stale_inputs += 1
                raise StaleInput(STALE_VIEW.format(seen=seen_frame, moved=self._own_move_frame), self.camera.seq,
                                 self.number)
            ticket = self._help.offer(act)
            self._cv.notify_all()
            return ticket

    def hand_back(self) -> str | None:
        """The helper hands control back to the robot (the operator's ``R`` key). Returns
        why not, or None once the loop has been told: it ends the takeover before the
        next step, and the robot drives that step."""
        with self._cv:
            run = self._run
            if run is None or self._life.state is not SessionState.RUNNING or not self._help.open:
                return NO_TAKEOVER
            take = run.open_takeover
            if take is None:
                return run.hand_back()  # the reason: per-step help has no takeover
            if not take.may_release(run.takeover_config):
                return f"a takeover lasts at least {run.takeover_config.min_steps} steps"
            self._help.hand_back_asked = True
            self._cv.notify_all()
        return None

    # -- reading -----------------------------------------------------------------------
    @property
    def plan(self) -> list[PlanItem]:
        return self._stream.plan

    @property
    def status(self) -> SessionState:
        return self._life.state

    @property
    def help_requested(self) -> bool:
        return self._help.open

    @property
    def asking_since(self) -> float | None:
        """When the open request for help began (``time.monotonic``), or None."""
        return self._help.since

    @property
    def waiting(self) -> bool:
        """Asking while the operator is on another robot: it stands still in the help queue."""
        return self._help.waiting

    @property
    def queued_at(self) -> float | None:
        """When its current wait began (``time.monotonic``): the help queue's order."""
        return self._help.queued_at

    @property
    def certainty(self) -> float | None:
        """The gate's certainty c_t when the open request began (None: no request, or a
        gate without one)."""
        return self._help.certainty

    def asking(self) -> Asking | None:
        """The open request as an allocation sees it (app.allocation), or None."""
        since = self._help.queued_at if self._help.queued_at is not None else self._help.since
        if since is None:
            return None
        return Asking(self.number, since, self._help.certainty, self._help.risk, self._help.violation)

    @property
    def last_request(self) -> HelpRecord | None:
        """The most recent help request that closed."""
        return self._last_request

    @property
    def aids(self) -> OperatorAids:
        """The operator aids of the episode being played (before the start: the first's)."""
        return self._aids

    def frame(self) -> tuple[int, np.ndarray | None]:
        """The frame shown now (an RGB array, or None before any) and its number."""
        return self.camera.frame()

    def current_item(self) -> PlanItem | None:
        """The item being played; before the start, the one that will be played first."""
        return self._stream.current()

    def trajectory(self) -> list[tuple[float, float]]:
        """The current episode's positions so far (the coordinator's map; never the operator's)."""
        run = self._run
        if run is None:
            return []
        return [tuple(run.episode.start)] + [(s.x, s.y) for s in list(run.record.trajectory)]

    def state(self) -> dict:
        """The session as the page and the API report it (without the desk's fields)."""
        with self._cv:
            run = self._run
            item = self._stream.current()
            shown = item or self._stream.first
            st = {"session_id": self.session_id, "robot": self.number, "status": self._life.state.value,
                  "pause_reason": self._life.pause_reason,
                  "mode": "help" if self._help.open else "autonomous", "help_requested": self._help.open,
                  "episode_number": self._stream.index + 1, "episodes_total": len(self._stream),
                  "participant": self.participant, "protocol": self.protocol,
                  "condition": item.condition if item else "", "block": item.block if item else 0,
                  "attempt": self._stream.attempt, "agent": shown.agent, "gate": shown.gate,
                  "step_rate_hz": self.settings.step_rate_hz, "frame_seq": self.camera.seq,
                  "last_episode": self._last_summary, "error": self._life.error,
                  "takeover": self._takeover_state(run, shown), "operator_aids": self._aids.model_dump(),
                  "waiting": self._help.waiting, "waiting_since": self._help.queued_at_unix,
                  "certainty": None if self._help.certainty is None else round(self._help.certainty, 3)}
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

    TILE_FIELDS = ("robot", "session_id", "status", "pause_reason", "mode", "help_requested", "waiting",
                   "waiting_since", "certainty", "episode_number", "episodes_total", "episode_id", "distance_to_goal",
                   "steps", "frame_seq", "error")

    def tile_state(self) -> dict:
        """The robot's line in the fleet: what its tile on the page shows."""
        st = self.state()
        return {k: st[k] for k in self.TILE_FIELDS if k in st}

    @staticmethod
    def _takeover_state(run: EpisodeRun | None, item: PlanItem) -> dict:
        """How help is given in this episode, and the takeover the helper is in."""
        take = run.open_takeover if run is not None else None
        last = run.last_released_by if run is not None else None
        return {"mode": item.takeover, "open": take is not None, "steps": take.steps if take else 0,
                "last_released_by": {"helper": "operator"}.get(last, last)}
        # No running time here: the state is pushed whenever it changes, and a clock would
        # change it every tenth of a second; the page keeps the takeover's time itself.

    # -- frames ------------------------------------------------------------------------
    def _show_ready(self) -> None:
        """Before the start, the first episode's start view with a grey border, so the
        operator sees where the robot is instead of a black box."""
        item = self._stream.current()
        if item is None:
            return
        try:
            self.env.reset(seed=item.seed, options={"episode": item.episode})
        except ScenarioError as exc:  # the loop reports it when it reaches the episode
            log.warning("session %s: no start view for %s: %s", self.session_id, item.episode.episode_id, exc)
            return
        self._aids = item.aids
        self.camera.show("ready", self._bearing(self.env.pointgoal()))

    @staticmethod
    def _reading(run: EpisodeRun) -> dict:
        """What the allocation ranks a request by: the gate's certainty c_t and P(ask) in
        the decision just made (gates that have them), and whether the robot collided on
        its last step or is stuck (app.allocation)."""
        certainty, risk = gate_reading(run.gate)
        steps = run.record.trajectory
        violation = bool(steps and steps[-1].collided) or stuck([s.distance_to_goal for s in
                                                                 steps[-STUCK_WINDOW - 1:]])
        return {"certainty": certainty, "risk": risk, "violation": violation}

    def _close_help(self) -> None:
        """The open help request (if any) ends: the robot drives again, or the episode ends.
        Its record (wait, response, takeover) is committed before the robot moves on."""
        rec = self._help.close()
        if rec is not None:
            self._last_request = rec
            self._requests += 1
            self.store.record_request(self.session_id, self._stream.index, self._stream.attempt, self._requests, rec)

    def _bearing(self, pointgoal: np.ndarray) -> tuple[float, float] | None:
        """What the bearing dial draws, if the episode's aids show it."""
        return (float(pointgoal[0]), float(pointgoal[1])) if self._aids.bearing else None

    def _publish(self, help_requested: bool, moved_itself: bool = False) -> None:
        """Show the robot's view in the mode's border; ``moved_itself``: the view is where
        the robot went by itself (an autonomous step, an episode's start), so every frame
        before it is stale for the operator's input."""
        run = self._run
        assert run is not None
        self.camera.show("help" if help_requested else "autonomous",
                         self._bearing(run.observation["pointgoal_with_gps_compass"]))
        if moved_itself:
            self._own_move_frame = self.camera.seq
        self._listeners.notify()
        self._published_at = time.monotonic()

    def _render_ahead(self) -> bool:
        """While the helper decides, render the view one of their next moves would show,
        the last move first since held keys repeat it: rendering is most of the
        key-to-frame latency. False when every candidate is rendered."""
        last = self._help.last_action
        order = [last] if last in _MOVES else []
        return self.camera.render_ahead(order + [a for a in _MOVES if a not in order])

    # -- episodes ----------------------------------------------------------------------
    def _policies_for(self, item: PlanItem) -> tuple[Agent, HelpGate]:
        key = (item.agent, item.gate)
        if key not in self._policies:
            self._policies[key] = (build_agent(item.agent, self.config), build_gate(item.gate, self.config))
        return self._policies[key]

    def _next_segment(self) -> int:
        """Where the questionnaire desk places this robot: the segment of its next episode."""
        assert self.questions is not None
        upcoming = self._stream.upcoming()
        return self.questions.segment_of(upcoming.block if upcoming else None,
                                         upcoming.condition if upcoming else None)

    def _wait_for_questionnaires(self) -> bool:
        """Before the next episode (or the session's end), wait, paused, until what the
        participant is asked before it is answered; False if the session ended meanwhile.
        A pause the operator chose stays when the questionnaire is answered."""
        if self.questions is None:
            return True
        segment = self._next_segment()
        self.questions.reached(self.number, segment)
        resumed = False
        while True:
            paused = False
            with self._cv:
                if self._life.state.ended:
                    return False
                if not self.questions.pending_before(segment):
                    resumed = self._life.resume(only_after=QUESTIONNAIRE)
                    break
                paused = self._life.pause(QUESTIONNAIRE)
                if not paused:
                    self._cv.wait(0.25)
            if paused:
                self._listeners.notify()
        if resumed:
            self._listeners.notify()
        return True

    def _advance(self) -> bool:
        """Begin the plan's next episode, once the questionnaires due before it are
        answered. False when there is none (the session is then finished) or the session
        has ended meanwhile. The next condition's policies are built first without the
        lock (loading a checkpoint takes a while, and the page's state must not wait for
        it); only the loop thread moves the plan, so what it reads of it without the lock
        cannot change."""
        if not self._wait_for_questionnaires():
            return False
        upcoming = self._stream.upcoming()
        if upcoming is not None:
            self._policies_for(upcoming)
        with self._cv:
            if self._life.state.ended:
                return False
            self._close_help()  # recorded with the episode it belongs to, before the plan moves on
            item = self._stream.advance()
            if item is None:
                self._life.end(SessionState.FINISHED)
                return False
            agent, gate = self._policies_for(item)
            self._run = EpisodeRun(self.env, item.episode, item.seed, agent, gate, helper_name="human",
                                   takeover=TakeoverConfig.parse(item.takeover), scripted_helper=False)
            self._requests = 0
            self._help.hand_back_asked = False
            self.camera.forget()
            self._aids = item.aids
            self._stream.attempt = self.store.start_episode(self.session_id, self._stream.index,
                                                            item.episode.episode_id, item.condition, item.block,
                                                            item.aids)
            log.debug("session %s: episode %d/%d (%s, attempt %d), agent %s, gate %s", self.session_id,
                      self._stream.index + 1, len(self._stream), item.episode.episode_id, self._stream.attempt,
                      item.agent, item.gate)
            return True

    def _finish_episode(self, status: str) -> None:
        """Record the episode's end (under the lock: the state shows its summary at once)."""
        run = self._run
        assert run is not None
        self.store.finish_episode(self.session_id, self._stream.index, self._stream.attempt, run.record,
                                  status=status)
        self._last_summary = {**{k: v for k, v in run.record.row().items()
                                 if k in ("episode_id", "success", "spl", "steps", "human_steps",
                                          "interaction_rate", "help_requests")}, "status": status}
        log.info("session %s: episode %d/%d %s %s: success %s, %d steps (%d by the operator)", self.session_id,
                 self._stream.index + 1, len(self._stream), run.episode.episode_id, status, run.record.success,
                 run.record.steps, run.record.human_steps)

    # -- the loop ----------------------------------------------------------------------
    def _loop(self) -> None:
        try:
            self._play()
        except Exception as exc:  # keep the server alive; show the operator what broke
            with self._cv:
                self._life.end(SessionState.STOPPED, failure=exc,
                               where=f"episode {self._stream.index + 1} (attempt {self._stream.attempt})")
            self._listeners.notify()
            return
        with self._cv:
            self._close_help()  # a request the session's stop cut short

    def _play(self) -> None:
        if not self._advance():
            self._listeners.notify()
            return
        self._publish(False, moved_itself=True)
        next_tick = time.monotonic()
        while True:
            with self._cv:
                while self._life.state is SessionState.PAUSED:
                    self._cv.wait(0.1)
                if self._life.state.ended:
                    return
                skipped, self._skip = self._skip, False
                if skipped:
                    self._close_help()
                    self._help.drop()
                    self._finish_episode("skipped")
            if skipped:
                if not self._advance():
                    self._listeners.notify()
                    return
                self._publish(False, moved_itself=True)
            run = self._run
            if run.decide().help_requested:
                ticket, response, wait = self._wait_for_help(run)
                if ticket is None:
                    self._listeners.notify()  # the page shows why the robot waits
                    continue  # paused, stopped, skipped or handed back while waiting
                step = run.execute(ticket.action)
                next_tick = time.monotonic()
                self._after_step(step, response, help_shown=True, ticket=ticket, wait=wait)
                continue
            with self._cv:
                self._close_help()
                self._help.drop()  # input sent just before the robot took over
                delay = next_tick - time.monotonic()
                if delay > 0:
                    self._cv.wait(delay)
                if self._life.state is not SessionState.RUNNING or self._skip:
                    continue
            step = run.execute(None)
            next_tick = max(next_tick + 1.0 / self.settings.step_rate_hz, time.monotonic())
            self._after_step(step, None, help_shown=False)

    def _wait_for_help(self, run: EpisodeRun) -> tuple[ActionTicket | None, float | None, float | None]:
        """The gate asks for this step: show it, render ahead while the helper decides,
        and return their action with the response time if it answers the request. None
        when the wait ends otherwise (a pause, a stop, a skip, a hand-back), or when
        nobody can answer: the robot then pauses for that reason rather than drive on."""
        with self._cv:
            entering = self._help.ask(run.record.steps + 1, **self._reading(run))
        if entering:
            self._publish(True)
        ahead = True
        with self._cv:
            while self._help.ticket is None and self._life.state is SessionState.RUNNING and not self._skip \
                    and not self._help.hand_back_asked:
                why = self._help_line.unavailable()
                if why is not None:
                    self._life.pause(why)
                    self._help.hold(True)
                    self._cv.notify_all()
                    break
                if not self.camera.small and self.camera.shown_small:  # the large view shows it now: full size
                    self._cv.release()
                    try:
                        self._publish(True)
                    finally:
                        self._cv.acquire()
                    continue
                grace = self._published_at + _RENDER_AHEAD_AFTER_S - time.monotonic()
                # Only the robot the operator is on renders ahead: one in a fleet's queue
                # would take the CPU from the frames the operator is waiting for.
                if ahead and grace <= 0 and self._help.attended:
                    self._cv.release()
                    try:
                        ahead = self._render_ahead()
                    finally:
                        self._cv.acquire()
                else:
                    self._cv.wait(grace if ahead else 0.1)
            if self._help.hand_back_asked and self._help.ticket is None:
                self._help.hand_back_asked = False
                if run.hand_back() is None:
                    self._close_help()
            return self._help.take()

    def _after_step(self, step: StepRecord, response: float | None, help_shown: bool,
                    ticket: ActionTicket | None = None, wait: float | None = None) -> None:
        """Record the step, show the moved view at once (with the border of the mode it
        was taken in), then ask the gate about the next step and redraw the border only if
        the mode changed: the nav forward pass and the gate stay off the operator's
        key-to-frame path."""
        self.store.record_step(self.session_id, self._stream.index, self._stream.attempt, step, response, wait)
        if ticket is not None:
            ticket.settle("recorded", step.step)  # durable now: the helper's input is acknowledged
        run = self._run
        assert run is not None
        if not run.done:
            self._publish(help_shown, moved_itself=not help_shown)
            asking = run.decide().help_requested
            with self._cv:
                if asking:
                    self._help.ask(run.record.steps + 1, **self._reading(run))
                else:
                    self._close_help()
            if asking != help_shown:
                self._publish(asking)
            return
        with self._cv:
            self._close_help()
            self._finish_episode("finished")
        self._advance()
        self._publish(False, moved_itself=True)
