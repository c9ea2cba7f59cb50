"""A robot's loop: what its thread does to play its plan (see :mod:`app.console.robot.robot`).

The loop begins each episode (after the questionnaires due before it), steps at the
autonomous rate, waits for the helper's action when the gate asks (rendering ahead
meanwhile), records every step before it is acknowledged, and ends the session once.
It is a mixin of :class:`app.console.robot.robot.Robot`, whose lock (``_cv``) and state it
shares: the robot's control and reading methods are on the other side of that lock.
"""

from __future__ import annotations

import logging
import time

import numpy as np

from app.console.drawing.frame import SHARP_AFTER_S
from app.console.robot.help_request import ActionTicket
from app.console.robot.process_world import RobotProcessDied
from app.console.robot.session_state import QUESTIONNAIRE, SessionState
from app.episode.loop import EpisodeRun, gate_reading
from app.episode.records import StepRecord
from app.fleets.allocation import STUCK_WINDOW, stuck
from app.sim.config import Action

log = logging.getLogger("app.console.robot")

_MOVES = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
_RENDER_AHEAD_AFTER_S = 0.05
"""Rendering ahead waits this long after a frame is shown: pybullet holds the GIL while it
renders, so an input that follows the frame at once would otherwise wait for a
speculative render before its own."""


class RobotLoop:
    """The loop thread's half of a robot (its attributes are the robot's)."""

    # -- frames ------------------------------------------------------------------------
    def _show_ready(self) -> None:
        """Before the start, the first episode's start view with a grey border, so the
        operator sees where the robot is instead of a black box."""
        item = self._stream.current()
        if item is None:
            return
        if self.sim.ready(item):  # else the loop reports the scene's error when it reaches the episode
            self._aids = item.aids

    @staticmethod
    def _reading(run: EpisodeRun) -> dict:
        """What the allocation ranks a request by: the gate's certainty c_t and P(ask) in
        the decision just made (gates that have them), and whether the robot collided on
        its last step or is stuck (app.fleets.allocation)."""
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
            self.recorder.request(rec)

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
        if not help_requested:
            self.camera.sense()  # the map aid adds this pose; under the operator, once the frame is delivered

    def _sharpen(self) -> None:
        if self.camera.sharpen():
            self._listeners.notify()

    def _render_ahead(self) -> bool:
        """While the helper decides, render the view one of their next moves would show,
        the last move first since held keys repeat it: rendering is most of the
        key-to-frame latency. False when every candidate is rendered."""
        last = self._help.last_action
        order = [last] if last in _MOVES else []
        return self.camera.render_ahead(order + [a for a in _MOVES if a not in order])

    # -- episodes ----------------------------------------------------------------------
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
        with self._cv:  # paused before the questionnaire can open, so no page sees it open on a running robot
            paused = not self._life.state.ended and bool(self.questions.pending_before(segment)) \
                and self._life.pause(QUESTIONNAIRE)
        if paused:
            self._listeners.notify()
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
            self.sim.prepare(upcoming)
        with self._cv:
            if self._life.state.ended:
                return False
            self._close_help()  # recorded with the episode it belongs to, before the plan moves on
            item = self._stream.advance()
            if item is None:
                self._life.end(SessionState.FINISHED)
                return False
            self._run = self.sim.begin(self.calibration.steer(item))
            self.calibration.begun(self._run.record)
            self._help.hand_back_asked = False
            self._aids = item.aids
            self._stream.attempt = self.recorder.begin_episode(self._stream.index, item)
            log.debug("session %s: episode %d/%d (%s, attempt %d), agent %s, gate %s", self.session_id,
                      self._stream.index + 1, len(self._stream), item.episode.episode_id, self._stream.attempt,
                      item.agent, item.gate)
            return True

    def _finish_episode(self, status: str) -> None:
        """Record the episode's end (under the lock: the state shows its summary at once)."""
        run = self._run
        assert run is not None
        record = self.sim.record_of(run)
        self.recorder.finish_episode(record, status)
        self.calibration.finished(record, status)
        self._last_summary = {**{k: v for k, v in record.row().items()
                                 if k in ("episode_id", "success", "spl", "steps", "human_steps",
                                          "interaction_rate", "help_requests")}, "status": status}
        log.info("session %s: episode %d/%d %s %s: success %s, %d steps (%d by the operator)", self.session_id,
                 self._stream.index + 1, len(self._stream), run.episode.episode_id, status, record.success,
                 record.steps, record.human_steps)

    # -- the loop ----------------------------------------------------------------------
    def _loop(self) -> None:
        try:
            self._play()
        except Exception as exc:  # keep the server alive; show the operator what broke
            with self._cv:
                self._end_on_failure(exc)
            self._listeners.notify()
            return
        with self._cv:
            self._close_help()  # a request the session's stop cut short

    def _end_on_failure(self, failure: BaseException) -> None:
        """Stop the session on ``failure`` (under the lock). When the robot's process died,
        the recording says interrupted first, so no one who sees the session stopped finds
        its attempt still running in the file; the loop or the death watcher, whichever
        meets the death first, writes it, and the second finds the session ended."""
        if isinstance(failure, RobotProcessDied) and not self._life.state.ended:
            self.recorder.interrupt_session()
        self._life.end(SessionState.STOPPED, failure=failure,
                       where=f"episode {self._stream.index + 1} (attempt {self._stream.attempt})")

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
                if self.camera.sense_pending:  # a press within the frame's grace: the map still gets this pose
                    self.camera.sense()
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
                still = self._published_at + SHARP_AFTER_S - time.monotonic()
                # the map aid's sensing waits for the frame to reach the page (it holds the
                # interpreter, as rendering does), then goes before rendering ahead; once the
                # operator has looked without pressing for a while, the same view, sharper
                work = (self.camera.sense if grace <= 0 and self.camera.sense_pending else
                        self._render_ahead if ahead and grace <= 0 and self._help.attended else
                        self._sharpen if not ahead and still <= 0 and self._help.attended
                        and not self.camera.shown_sharp else None)
                if work is not None:
                    self._cv.release()
                    try:
                        done = work()
                        ahead = done if work == self._render_ahead else ahead
                    finally:
                        self._cv.acquire()
                else:
                    # (a robot in the queue renders nothing ahead: it sleeps until it is attended or 0.1 s)
                    wait = grace if ahead and grace > 0 else 0.1
                    if not ahead and still > 0:
                        wait = min(wait, still)
                    self._cv.wait(wait)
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
        self.recorder.step(step, response, wait, ticket.operator if ticket is not None else "")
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

