"""The exchange between a robot that asks for help and whoever answers it.

A request opens when the robot's gate asks and closes when it stops asking (or the
helper hands control back). While it is open, the helper's actions arrive one at a time
as :class:`ActionTicket` objects; the first one answers the request, and the time it
took is the operator's response time the recording keeps. Who the helper is (a person
at the operator desk, a scripted client) is no concern of this module.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from app.sim.config import Action

NOT_ASKING = "the robot is not asking for help: input is ignored"


class NotInHelpMode(RuntimeError):
    """An operator action arrived while the robot, not the operator, is driving."""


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


class HelpRequest:
    """A robot's request for help: open or not, answered yet or not, the helper's action
    waiting to be taken, and a hand-back the helper asked for. Not locked itself: the
    robot holds its own lock around every call, so its loop and the callers that bring
    the helper's input see one consistent request."""

    def __init__(self) -> None:
        self.since: float | None = None
        """When the open request began (``time.monotonic``); None while the robot drives."""
        self._unanswered = False
        self.ticket: ActionTicket | None = None
        self.hand_back_asked = False
        self.last_action: Action | None = None
        """The helper's latest action taken, kept across requests: held keys repeat it,
        so the view it leads to is the first one worth rendering ahead."""

    @property
    def open(self) -> bool:
        return self.since is not None

    def ask(self) -> bool:
        """The gate asks for this step: opens a request unless one is open. Returns
        whether it opened now (the page then shows the blue border)."""
        if self.since is not None:
            return False
        self.since, self._unanswered = time.monotonic(), True
        return True

    def close(self) -> None:
        """The robot drives again: the gate stopped asking, the episode ended or changed."""
        self.since, self._unanswered = None, False

    def offer(self, action: Action) -> ActionTicket:
        """The helper's input; a newer one replaces one not yet taken (settled as dropped)."""
        self.drop()
        self.ticket = ActionTicket(action)
        return self.ticket

    def drop(self) -> None:
        """Settle a waiting input unexecuted (skip, pause, stop, the robot took over)."""
        if self.ticket is not None:
            self.ticket.settle("dropped")
            self.ticket = None

    def take(self) -> tuple[ActionTicket | None, float | None]:
        """The waiting input, if any, for the robot to execute, and the seconds since the
        request opened when it is the request's first answer (else None)."""
        ticket, self.ticket = self.ticket, None
        if ticket is None:
            return None, None
        self.last_action = ticket.action
        response = None
        if self._unanswered and self.since is not None:
            response = time.monotonic() - self.since
            self._unanswered = False
        return ticket, response
