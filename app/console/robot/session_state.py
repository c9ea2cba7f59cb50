"""Where a console session is in its life, and the one place it ends.

A session is one robot's recorded run through its plan. It starts idle (the first
episode's start view shown), runs, may pause and resume, and ends once: *finished* when
the plan is played, *stopped* when the operator or the coordinator ends it early or the
robot's loop fails. Every end goes through :meth:`SessionLifecycle.end`, so the
recording is told exactly once and a later end (a stop racing the last episode's
finish) cannot overwrite the first.
"""

from __future__ import annotations

import logging
from enum import StrEnum

from app.console.recording.store import SessionStore

log = logging.getLogger(__name__)


QUESTIONNAIRE = "questionnaire: answer it to go on"
"""The pause reason of a robot whose participant has a questionnaire to answer before the
next condition (app.console.questionnaires.desk): only the answer resumes it."""


class SessionState(StrEnum):
    """The states the page and the API report (``status``); a ``str``, so it compares
    equal to and serialises as its value."""

    IDLE = "idle"
    """Not started: the first episode's start view is shown."""
    RUNNING = "running"
    PAUSED = "paused"
    FINISHED = "finished"
    """Every episode of the plan was played."""
    STOPPED = "stopped"
    """Ended early: by the operator or the coordinator, or the robot's loop failed."""

    @property
    def live(self) -> bool:
        """Started and not ended: a coordinator must end it before starting another."""
        return self in (SessionState.RUNNING, SessionState.PAUSED)

    @property
    def ended(self) -> bool:
        return self in (SessionState.FINISHED, SessionState.STOPPED)


class SessionNotRunning(RuntimeError):
    """The session asked for cannot be started or resumed (ended, or not recorded)."""


class SessionLifecycle:
    """One session's state, its pause reason and its error, with the transitions allowed
    between them. Not locked itself: its owner (the robot) holds its own lock around
    every call, together with the other state those calls go with."""

    def __init__(self, session_id: str, store: SessionStore) -> None:
        self.session_id = session_id
        self._store = store
        self.state = SessionState.IDLE
        self.pause_reason = ""
        self.error: str | None = None

    def start(self) -> bool:
        """Idle to running. Returns False when it is running or paused already (a second
        Start is harmless); an ended session cannot start again."""
        if self.state.live:
            return False
        if self.state.ended:
            raise SessionNotRunning(f"session {self.session_id} is {self.state}")
        self.state = SessionState.RUNNING
        return True

    def pause(self, reason: str) -> bool:
        """Running to paused, for ``reason`` (shown on the page). False if it was not running."""
        if self.state is not SessionState.RUNNING:
            return False
        self.state, self.pause_reason = SessionState.PAUSED, reason
        return True

    def resume(self, only_after: str | None = None) -> bool:
        """Paused to running; with ``only_after``, only a pause for that reason (the
        helper who was missing came back, while a pause the operator chose stays)."""
        if self.state is not SessionState.PAUSED or only_after not in (None, self.pause_reason):
            return False
        if self.pause_reason == QUESTIONNAIRE and only_after != QUESTIONNAIRE:
            return False  # the page's Resume cannot skip the questionnaire
        self.state, self.pause_reason = SessionState.RUNNING, ""
        return True

    def end(self, state: SessionState, failure: BaseException | None = None, where: str = "") -> bool:
        """The one place a session ends, as ``state`` (finished or stopped). Only the first
        end counts; returns whether this call ended it.

        A failure (the loop raised) is logged with its traceback and shown as ``error``,
        and the recording's session is left open, as a crash leaves it: ``--resume latest``
        prefers it, marks the attempt the failure cut short interrupted and plays its
        episode again."""
        if not state.ended:
            raise ValueError(f"a session ends finished or stopped, not {state}")
        if self.state.ended:
            return False
        self.state = state
        if failure is not None:
            log.error("session %s stopped: the session loop failed in %s", self.session_id, where, exc_info=failure)
            self.error = f"{failure.__class__.__name__}: {failure}"
        else:
            self._store.end_session(self.session_id, state.value)
        return True
