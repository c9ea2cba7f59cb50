"""A robot at the console: one simulator, its policies, the episodes it plays and their
recording.

A robot plays its session's plan in its own thread, through the same step loop as the
headless runner (:class:`app.episode.loop.EpisodeRun`). While it drives, it steps at the
chosen autonomous rate; when its gate asks for help it waits for a helper's action (one
discrete action per input, as in the paper), records how long the first one took, and
acknowledges each only once the step it caused is committed. It knows nothing of HTTP,
of pages or of who helps it: the operator desk (:mod:`app.console.desk.desk`) routes the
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
import threading
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Protocol

import numpy as np

from app.console.drawing.frame import FrameSettings
from app.console.questionnaires.desk import QuestionnaireDesk
from app.console.recording.episode_recorder import EpisodeRecorder
from app.console.recording.help_records import HelpRecord
from app.console.recording.store import SessionStore
from app.console.robot.episode_stream import EpisodeStream
from app.console.robot.help_request import NOT_ASKING, ActionTicket, HelpRequest, NotInHelpMode, StaleInput
from app.console.robot.listeners import Listener, Listeners
from app.console.robot.loop import RobotLoop
from app.console.robot.process_world import RobotProcessDied
from app.console.robot.session_state import SessionLifecycle, SessionState
from app.console.robot.success_target import SuccessTarget
from app.console.robot.view import RobotView
from app.console.robot.world import open_world
from app.console.settings import STEP_RATE
from app.episode.loop import EpisodeRun
from app.fleets.allocation import Asking
from app.roles.success_targets import keeps_target
from app.sim.config import Action, SimConfig
from app.studies.aids import OperatorAids
from app.studies.protocol import PlanItem

log = logging.getLogger("app.console.robot")

NO_TAKEOVER = "no takeover to hand back: the robot is driving"
STALE_VIEW = ("refused: the robot moved on its own since the view you acted on (frame {seen}; it moved at frame "
              "{moved}): look at the new view, then press again")
OTHER_ROBOT = "refused: you are on robot {robot} now, not robot {seen}: look at its view, then press again"


@dataclass
class RobotSettings:
    step_rate_hz: float = STEP_RATE.default_hz
    """Autonomous steps per second (the operator can follow what the robot does)."""
    frame: FrameSettings = field(default_factory=FrameSettings)
    """How the display frame is rendered and drawn (app.console.drawing.frame)."""


class HelpLine(Protocol):
    """Whoever answers a robot's requests for help (in the console, the operator desk)."""

    def unavailable(self) -> str | None:
        """Why nobody can answer now (the robot pauses, with this as the reason, rather
        than let anything else drive), or None."""


class _AnyoneMayAnswer:
    """A robot no desk has taken on: a scripted client may answer through the API."""

    def unavailable(self) -> str | None:
        return None


class Robot(RobotView, RobotLoop):
    """One robot's session: a plan of episodes (each with its agent and gate), played in
    order and recorded as it goes. With ``resume`` it continues the recorded session
    ``session_id``: the attempts a crash cut short are marked interrupted and their
    episodes played again; finished ones are not."""

    def __init__(self, plan: Sequence[PlanItem], store: SessionStore, scenario: str = "",
                 config: SimConfig | None = None, settings: RobotSettings | None = None,
                 session_id: str | None = None, participant: str = "", protocol: str = "",
                 resume: bool = False, number: int = 1, fleet: str = "",
                 questions: QuestionnaireDesk | None = None, operators: Sequence[str] = (),
                 place: str = "here") -> None:
        self._stream = EpisodeStream(plan)
        self.operators = tuple(operators)
        """The only operators who may drive it (its protocol's), or empty for anyone."""
        self.number = number
        """The robot's number in its fleet (1, 2, ...; a console of one robot has robot 1)."""
        self.fleet = fleet
        """The id the robots of one fleet share (their sessions run side by side)."""
        self.config = config or SimConfig()
        self.settings = settings or RobotSettings()
        self.participant, self.protocol, self.scenario = participant, protocol, scenario
        self.store = store
        self.session_id = session_id or uuid.uuid4().hex[:12]
        first = self._stream.first.episode
        self.sim = open_world(place, first, self.config, self.settings.frame, f"robot-{number}-{self.session_id}",
                              self._stream.plan, on_death=self._world_died)
        """The robot's world: its simulator, policies and camera (app.console.robot.local_world),
        ``place``: ``here``, in a worker process of its own (``process``,
        app.console.robot.process_world) or in a Ray actor (``ray``, app.console.robot.ray_world)."""
        self.camera = self.sim.camera
        if not self.sim.in_process:
            log.info("session %s: robot %d plays in %s", self.session_id, number, self.sim.where)
        self._cv = threading.Condition()
        self._life = SessionLifecycle(self.session_id, store)
        self._help = HelpRequest()
        self._help_line: HelpLine = _AnyoneMayAnswer()
        self._run: EpisodeRun | None = None
        self._skip = False
        self._last_summary: dict | None = None
        self._last_request: HelpRecord | None = None
        self.recorder = EpisodeRecorder(store, self.session_id)
        """Every row this robot writes goes through it."""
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
        self.calibration = SuccessTarget()
        """The success target its adaptive gate keeps, and how it stands (app.console.robot.success_target)."""
        if resume:
            self.interrupted, self._stream.done = self.recorder.resume_session()
            self.calibration.resume(store.episodes(session_id=self.session_id, statuses=("finished",)))
        else:
            self.recorder.begin_session(scenario, self._stream.plan, participant, protocol, fleet, number,
                                        questions.schedule.to_json() if questions else "", self.operators)
        if questions is not None:
            questions.join(number, self.session_id, self._next_segment(), self.help_line_changed)
        try:
            self._show_ready()
        except Exception:
            self.sim.close()
            raise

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

    def attend(self, attended: bool, large: bool | None = None, operator: str = "") -> None:
        """An operator (``operator``) came to this robot (True) or none is on it (False):
        its wait clock stops or runs, and an input sent before the operator moved on is
        dropped. ``large``: whether a page's large view shows it (default: when attended);
        a robot only the pages' tiles show renders its frames at the tile's size."""
        large = attended if large is None else large
        operator = operator if attended else ""
        if attended == self._help.attended and large != self.camera.small and operator == self._help.operator:
            return  # nothing changes (the desk says so after every frame): no need to wait for the lock
        with self._cv:
            if attended != self._help.attended or large == self.camera.small or operator != self._help.operator:
                self._help.attend(attended, operator)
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
        self.sim.close()

    def _world_died(self, why: str) -> None:
        """The robot's worker process ended under it (killed, out of memory): the session
        stops with the reason on the page, its open attempt is marked interrupted (resume
        plays it again), and every other robot goes on."""
        with self._cv:
            self._end_on_failure(RobotProcessDied(why))
            self._help.drop()
            self._cv.notify_all()
        self._listeners.notify()

    def set_target(self, target: float) -> None:
        """Keep success ``target`` from the next episode on (its adaptive gate's threshold
        goes on from where it stands). Refused (ValueError) when no episode of the plan is
        played with a gate that keeps a target."""
        if not any(keeps_target(item.gate) for item in self._stream.plan):
            raise ValueError("this session's gates keep fixed thresholds: a success target needs an adaptive gate "
                             "(askhelp console --target, or a protocol condition's target:)")
        with self._cv:
            self.calibration.set(target)
        self._listeners.notify()

    def set_step_rate(self, hz: float) -> None:
        hz = STEP_RATE.check(hz)
        with self._cv:
            self.settings = replace(self.settings, step_rate_hz=hz)
            self._cv.notify_all()

    def submit_action(self, action: Action | str | int, seen_frame: int | None = None,
                      seen_robot: int | None = None, operator: str = "") -> ActionTicket:
        """The helper's input. Refused (NotInHelpMode) unless help is being requested
        right now, and (StaleInput, counted on the open request) when it names the frame
        it acted on (``seen_frame``, of robot ``seen_robot``) and the robot has moved on
        its own since, or the frame is another robot's. A newer input replaces one not
        yet taken (which is settled as dropped). ``operator``: who sent it (recorded with
        the step it causes)."""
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
            ticket = self._help.offer(act, operator)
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
        """The open request as an allocation sees it (app.fleets.allocation), or None."""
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
