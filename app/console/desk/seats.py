"""The operators at a desk: who is there (their pages), and which robot each one is on.

A control room has several operators serving one fleet (Fleet-DAgger's benchmark: 10
people over 100 robots). Each operator's page joins under a name (``?operator=NAME``;
a page or API client that names none is :data:`DEFAULT_OPERATOR`), and every page of
one name is one operator's, so a reloaded tab or a second screen stays the same
person. A *seat* is one operator: how many of their pages are connected and the robot
they are on. This module only keeps that bookkeeping; the rules of who takes which
robot are the desk's (:mod:`app.console.desk.desk`), which holds its lock around every call.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from app.fleets.operator_names import DEFAULT_OPERATOR


class OperatorNotAllowed(PermissionError):
    """The session's protocol names its operators, and this one is not among them."""


@dataclass(eq=False)
class Seat:
    """One operator at the desk."""

    name: str
    arrived: int
    """The order the operators first came in: among free operators, the first to come is the
    first to take a request."""
    pages: int = 0
    """Their pages connected now (0: not there; an API client without a page is never counted)."""
    robot: Any = None
    """The robot they are on (a :class:`~app.console.robot.robot.Robot`), or None."""


class Seats:
    """Every operator who has come to the desk, in order of arrival, and (``allowed``)
    who may: a protocol that fixes a session's operators lets no one else drive."""

    def __init__(self, allowed: Iterable[str] = ()) -> None:
        self.allowed = tuple(allowed)
        self._seats: dict[str, Seat] = {}
        self.seat(DEFAULT_OPERATOR, check=False)  # the API client's, present before any page

    def seat(self, name: str, check: bool = True) -> Seat:
        """The seat of operator ``name`` (made at their first visit)."""
        if check and self.allowed and name not in self.allowed:
            raise OperatorNotAllowed(f"this session's operators are {', '.join(self.allowed)}; "
                                     f"open the page with ?operator= and one of those names")
        seat = self._seats.get(name)
        if seat is None:
            seat = self._seats[name] = Seat(name, len(self._seats))
        return seat

    def find(self, name: str) -> Seat | None:
        """The seat of operator ``name``, if they have come."""
        return self._seats.get(name)

    def __iter__(self):
        return iter(self._seats.values())

    def present(self) -> list[Seat]:
        """The operators with a page connected, first come first."""
        return [s for s in self._seats.values() if s.pages > 0 and (not self.allowed or s.name in self.allowed)]

    def active(self) -> list[Seat]:
        """The operators who serve the fleet now: those with a page; with none, the
        default operator (an API client driving with no page at all)."""
        return self.present() or [self._seats[DEFAULT_OPERATOR]]

    def holder(self, robot: Any) -> Seat | None:
        """The operator on ``robot``, or None."""
        return next((s for s in self._seats.values() if s.robot is robot), None)

    @property
    def pages(self) -> int:
        return sum(s.pages for s in self._seats.values())

    def clear(self) -> None:
        """A new fleet: nobody is on any robot (the operators and their pages stay)."""
        for s in self._seats.values():
            s.robot = None
