"""The questionnaires of one participant's session at the console: which is due, and when.

A study protocol asks its questionnaires after each condition, block or the session
(:class:`app.studies.questionnaires.Schedule`). The robots of the participant's fleet
each tell this desk where their plan is (the segment of the next episode they would
play; the end once they have none) and wait before starting a segment while anything
due before it is unanswered: the next condition cannot start until the participant has
answered. A questionnaire is **open** (shown on the page) once no robot has anything
left to play of the segments before it, so a fleet's participant answers about a
condition when every robot has finished it. Pages are recorded by
:class:`app.console.questionnaires.records.QuestionnaireRecords`; those recorded
before a crash are answered already when the session resumes, and the first one not
recorded is shown again.

Thread-safety: one lock guards the answered keys and the robots' positions; it is
never held while a robot is called (their wake-ups run after it is released).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping

from app.console.questionnaires.records import QuestionnaireRecords
from app.studies.questionnaires import Due, Schedule

NOT_OPEN = "no questionnaire is open now"


class QuestionnaireNotOpen(RuntimeError):
    """A page was submitted for a questionnaire that is not the one being asked."""


class QuestionnaireDesk:
    """What one participant is asked, and what they have answered."""

    def __init__(self, schedule: Schedule, records: QuestionnaireRecords, fleet: str, participant: str = "",
                 protocol: str = "") -> None:
        self.schedule = schedule
        self.records = records
        self.fleet = fleet
        self.participant, self.protocol = participant, protocol
        self._lock = threading.Lock()
        self._answered = records.answered(fleet)
        self._at: dict[int, int] = {}
        """Each robot's position: the segment of the next episode it would play."""
        self._sessions: dict[int, str] = {}
        self._wake: dict[int, Callable[[], None]] = {}
        self._shown_at: dict[str, float] = {}

    @property
    def end(self) -> int:
        """The position of a robot that has played its whole plan."""
        return len(self.schedule.segments)

    def segment_of(self, block: int | None, condition: str | None) -> int:
        """The position of an item (``None``: no item left, the end)."""
        if block is None:
            return self.end
        return self.schedule.segment_of(block, condition or "")

    def join(self, robot: int, session_id: str, segment: int, wake: Callable[[], None]) -> None:
        """Robot ``robot`` plays its share of the participant's plan, next at ``segment``."""
        with self._lock:
            self._at[robot], self._sessions[robot], self._wake[robot] = segment, session_id, wake

    def reached(self, robot: int, segment: int) -> None:
        """The robot is about to play ``segment`` (or has reached the end): what was due
        before it may open now, for every robot."""
        with self._lock:
            changed = self._at.get(robot) != segment
            self._at[robot] = segment
            wake = list(self._wake.values()) if changed else []
        for fn in wake:
            fn()

    def pending_before(self, segment: int) -> list[Due]:
        """What must be answered before ``segment`` may start."""
        with self._lock:
            return [d for d in self.schedule.before(segment) if d.key not in self._answered]

    def open(self) -> Due | None:
        """The questionnaire the page shows now: the first unanswered one whose segments
        every robot has played; None when there is none."""
        with self._lock:
            if not self._at:
                return None
            played = min(self._at.values())
            for d in self.schedule.before(played):
                if d.key not in self._answered:
                    self._shown_at.setdefault(d.key, time.time())
                    return d
            return None

    def page(self) -> dict | None:
        """The open questionnaire as the page draws it (its items, what it follows)."""
        d = self.open()
        if d is None:
            return None
        answered = sum(1 for x in self.schedule.due if x.key in self._answered)
        return {**d.for_page(), "number": answered + 1, "of": len(self.schedule.due)}

    def submit(self, key: str, answers: Mapping[str, object]) -> bool:
        """Record the page of questionnaire ``key`` (one transaction); returns whether it
        was written (False: it was recorded already, nothing is written twice). Raises
        QuestionnaireNotOpen if ``key`` is not open, AnswerError if an item is missing or
        invalid. The robots waiting for it go on once it is recorded."""
        due = self.open()
        if due is None or due.key != key:
            with self._lock:
                if key in self._answered:
                    return False
            raise QuestionnaireNotOpen(NOT_OPEN if due is None else f"the questionnaire asked now is {due.key!r}, "
                                                                    f"not {key!r}")
        with self._lock:
            lead = self._sessions[min(self._sessions)] if self._sessions else ""
            shown = self._shown_at.get(key)
        written = self.records.record_page(self.fleet, due, answers, lead, self.participant, self.protocol, shown)
        with self._lock:
            self._answered.add(key)
            wake = list(self._wake.values())
        for fn in wake:
            fn()
        return written


class DeskQuestionnaires:
    """The operator desk's side of its fleet's questionnaires (a mixin of
    :class:`app.console.desk.desk.OperatorDesk`: ``robots`` and ``_changed`` are the desk's)."""

    @property
    def questions(self) -> QuestionnaireDesk | None:
        """The fleet's questionnaires (a study session's), or None."""
        return next((r.questions for r in self.robots if r.questions is not None), None)

    def submit_questionnaire(self, key: str, answers: Mapping[str, object]) -> bool:
        """Record the participant's answers to the open questionnaire ``key`` (see
        :meth:`QuestionnaireDesk.submit`); QuestionnaireNotOpen when none is asked."""
        questions = self.questions
        if questions is None:
            raise QuestionnaireNotOpen(NOT_OPEN)
        written = questions.submit(key, answers)
        self._changed()
        return written

