"""The exchange between a robot that asks for help and whoever answers it.

A request opens when the robot's gate asks and closes when it stops asking (or the
helper hands control back). While it is open, the helper's actions arrive one at a time
as :class:`ActionTicket` objects. A request has three times the recording keeps
(:class:`HelpRecord`): the **wait**, while the robot stands in a fleet's help queue
because the operator is on another robot; the **response**, from the moment the
operator is on the asking robot to their first action; and the **takeover**, from that
moment to the request's end (with its number of helper actions). Who the helper is (a
person at the operator desk, a scripted client) is no concern of this module.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from app.console.recording.help_records import HelpRecord
from app.sim.config import Action

NOT_ASKING = "the robot is not asking for help: input is ignored"


class NotInHelpMode(RuntimeError):
    """An operator action arrived while the robot, not the operator, is driving."""


class StaleInput(RuntimeError):
    """An operator action acted on a view the robot has since left on its own.

    Each action from the page names the frame the operator saw. If the robot has moved
    by itself since that frame (an autonomous step, or the next episode's start: the
    takeover began while the page still showed an older view, or the robot was handed
    back and drove on), the action was meant for a place the robot is no longer at,
    and is refused; the operator is shown why and the fresh frame. The operator's own
    steps never make a frame stale: quick presses and held keys act on the view their
    previous press led to."""

    def __init__(self, detail: str, frame: int, robot: int) -> None:
        super().__init__(detail)
        self.frame = frame
        """The robot's frame now: the one the operator should look at."""
        self.robot = robot


@dataclass
class ActionTicket:
    """An operator action on its way to the robot. ``done`` is set once the step it
    caused is committed to the recording (``status == "recorded"``, ``step`` its
    number), or once it was dropped unexecuted (skip, pause, stop, or a newer input)."""

    action: Action
    operator: str = ""
    """Who sent it (the desk's operator name; empty for a client no desk names)."""
    done: threading.Event = field(default_factory=threading.Event)
    status: str = "pending"
    step: int | None = None

    def settle(self, status: str, step: int | None = None) -> None:
        self.status, self.step = status, step
        self.done.set()


class HelpRequest:
    """A robot's request for help: open or not, answered yet or not, the helper's action
    waiting to be taken, a hand-back the helper asked for, and the clocks of its wait.
    Not locked itself: the robot holds its own lock around every call, so its loop and
    the callers that bring the helper's input see one consistent request.

    The wait clock runs while the request is open, the robot is running (not paused) and
    the helper is not on this robot (:meth:`attend`): the time the robot stands still in
    a fleet's help queue."""

    def __init__(self) -> None:
        self.since: float | None = None
        """When the open request began (``time.monotonic``); None while the robot drives."""
        self._unanswered = False
        self.ticket: ActionTicket | None = None
        self.hand_back_asked = False
        self.last_action: Action | None = None
        """The helper's latest action taken, kept across requests: held keys repeat it,
        so the view it leads to is the first one worth rendering ahead."""
        self.attended = True
        """Whether the helper is on this robot (kept across requests). A robot no desk has
        taken on is always attended; a desk says which of its robots the operator is on."""
        self.operator = ""
        """The operator on this robot (the desk's name for them; kept across requests)."""
        self._served_by = ""
        self.held = False
        """The robot is paused: its wait clock stops."""
        self.queued_at: float | None = None
        """When the current wait began (``time.monotonic``): the help queue's order. None
        while the request is closed or the robot is not waiting."""
        self.queued_at_unix: float | None = None
        self.certainty: float | None = None
        self.risk: float | None = None
        self.violation = False
        self.stale_inputs = 0
        """Actions refused as stale while the request is open."""
        self._step = 0
        self._opened_at = 0.0
        self._wait = 0.0
        self._served_at: float | None = None
        self._response: float | None = None
        self._helper_steps = 0

    @property
    def open(self) -> bool:
        return self.since is not None

    @property
    def waiting(self) -> bool:
        """Asking, and the wait clock runs."""
        return self.queued_at is not None

    def ask(self, step: int = 0, certainty: float | None = None, risk: float | None = None,
            violation: bool = False) -> bool:
        """The gate asks for this step: opens a request unless one is open. Returns
        whether it opened now (the page then shows the blue border). ``certainty``,
        ``risk`` (the gate's P(ask)) and ``violation`` (the robot collided or is stuck)
        are what an allocation ranks the request by (app.fleets.allocation)."""
        if self.since is not None:
            return False
        now = time.monotonic()
        self.since, self._unanswered = now, True
        self._step, self._opened_at, self.certainty = step, time.time(), certainty
        self.risk, self.violation = risk, violation
        self._wait, self._served_at, self._response, self._helper_steps = 0.0, None, None, 0
        self.stale_inputs = 0
        self._served_by = ""
        self._retime(now)
        return True

    def attend(self, attended: bool, operator: str = "") -> None:
        """The helper (``operator``) came to this robot (True) or went to another (False)."""
        self.operator = operator if attended else ""
        if attended != self.attended:
            self.attended = attended
            if not attended:
                self.drop()  # an input sent to this robot before the helper moved on
            self._retime(time.monotonic())

    def hold(self, held: bool) -> None:
        """The robot paused (True) or runs again (False): the wait clock stops meanwhile."""
        if held != self.held:
            self.held = held
            self._retime(time.monotonic())

    def _retime(self, now: float) -> None:
        """Close the running wait (if it should no longer run) or start one (if it should)."""
        should_wait = self.since is not None and not self.attended and not self.held
        if self.queued_at is not None and not should_wait:
            self._wait += now - self.queued_at
            self.queued_at = self.queued_at_unix = None
        elif self.queued_at is None and should_wait:
            self.queued_at, self.queued_at_unix = now, time.time()
        if self.since is not None and self.attended and self._served_at is None:
            self._served_at = now

    def close(self) -> HelpRecord | None:
        """The robot drives again: the gate stopped asking, the helper handed back, the
        episode ended or changed. Returns the closed request's record (None if none was open)."""
        if self.since is None:
            return None
        now = time.monotonic()
        self.since = None
        self._retime(now)
        rec = HelpRecord(self._step, self._opened_at, self._wait, self._response, self._helper_steps,
                         now - self._served_at if self._served_at is not None else 0.0, self.certainty,
                         self.stale_inputs, self._served_by or self.operator)
        self._unanswered, self.certainty = False, None
        return rec

    def offer(self, action: Action, operator: str = "") -> ActionTicket:
        """The helper's input; a newer one replaces one not yet taken (settled as dropped)."""
        self.drop()
        self.ticket = ActionTicket(action, operator or self.operator)
        return self.ticket

    def drop(self) -> None:
        """Settle a waiting input unexecuted (skip, pause, stop, the robot took over)."""
        if self.ticket is not None:
            self.ticket.settle("dropped")
            self.ticket = None

    def take(self) -> tuple[ActionTicket | None, float | None, float | None]:
        """The waiting input, if any, for the robot to execute; when it is the request's
        first answer, also the operator's response time (seconds since they were on the
        asking robot) and the request's wait so far (else None, None)."""
        ticket, self.ticket = self.ticket, None
        if ticket is None:
            return None, None, None
        self.last_action = ticket.action
        self._helper_steps += self.since is not None
        if self.since is not None and ticket.operator:
            self._served_by = ticket.operator
        response = wait = None
        if self._unanswered and self.since is not None:
            now = time.monotonic()
            response = now - (self._served_at if self._served_at is not None else self.since)
            wait = self._wait + (now - self.queued_at if self.queued_at is not None else 0.0)
            self._response, self._unanswered = response, False
        return ticket, response, wait
