"""One robot's session in the recording: the only place a robot's rows are written.

A robot's steps, help requests and episodes all belong to one (session, plan position,
attempt); the recorder keeps that triple and numbers the requests of an attempt, so
the robot's loop says *what* happened and never how it is keyed. Every call commits
before it returns (:class:`app.console.recording.store.SessionStore`), so whatever the robot
acknowledges next is durable.
"""

from __future__ import annotations

from collections.abc import Sequence

from app.console.recording.help_records import HelpRecord
from app.console.recording.store import SessionStore
from app.episode.records import EpisodeRecord, StepRecord
from app.studies.protocol import PlanItem


class EpisodeRecorder:
    """The recording of session ``session_id``: where in its plan it is, which attempt."""

    def __init__(self, store: SessionStore, session_id: str) -> None:
        self.store = store
        self.session_id = session_id
        self.index = -1
        """The plan position being recorded (-1 before the first episode)."""
        self.attempt = 0
        """Its attempt number in the recording (from 1)."""
        self.requests = 0
        """Help requests recorded in the current attempt (they are numbered from 1)."""

    # -- the session ---------------------------------------------------------------------
    def begin_session(self, scenario: str, plan: Sequence[PlanItem], participant: str = "", protocol: str = "",
                      fleet: str = "", robot: int = 1, questionnaires: str = "",
                      operators: Sequence[str] = ()) -> None:
        first = plan[0]
        self.store.start_session(self.session_id, scenario, first.agent, first.gate, participant, protocol,
                                 [it.spec() for it in plan], fleet=fleet, robot=robot, questionnaires=questionnaires,
                                 operators=operators)

    def resume_session(self) -> tuple[list[tuple[int, int]], set[int]]:
        """After a crash: the attempts it cut short, marked interrupted, and the plan
        positions already played to their end (finished or skipped)."""
        interrupted = self.store.mark_interrupted(self.session_id)
        self.store.reopen_session(self.session_id)
        return interrupted, self.store.completed_indices(self.session_id)

    def interrupt_session(self) -> None:
        """The robot's process died mid-session: its open attempt is marked interrupted now
        (with what its recorded steps say) and the session ``interrupted``; ``--resume``
        continues it like a crashed one, playing that attempt's episode again."""
        self.store.mark_interrupted(self.session_id)
        self.store.end_session(self.session_id, "interrupted")

    # -- an episode ------------------------------------------------------------------------
    def begin_episode(self, index: int, item: PlanItem) -> int:
        """A new attempt at plan position ``index``; returns its attempt number."""
        self.index, self.requests = index, 0
        self.attempt = self.store.start_episode(self.session_id, index, item.episode.episode_id, item.condition,
                                                item.block, item.aids)
        return self.attempt

    def step(self, step: StepRecord, response_s: float | None = None, wait_s: float | None = None,
             operator: str = "") -> None:
        """A step; ``operator``: who gave the action of a helper's step (empty for the robot's)."""
        self.store.record_step(self.session_id, self.index, self.attempt, step, response_s, wait_s, operator)

    def request(self, rec: HelpRecord) -> None:
        """A help request of this attempt, once it closed (numbered in order)."""
        self.requests += 1
        self.store.record_request(self.session_id, self.index, self.attempt, self.requests, rec)

    def finish_episode(self, record: EpisodeRecord, status: str) -> None:
        self.store.finish_episode(self.session_id, self.index, self.attempt, record, status=status)
