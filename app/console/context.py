"""What the console's routes share, in one typed object: the live session (which the
coordinator may replace), the viser port, the driving token and the web rules.

It lives apart from the routes so that every router (the operator's, the
coordinator's) can name its type without importing the others.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from app.console.session import ConsoleSession
from app.console.web_guard import LOOPBACK_NAMES, OriginPolicy


@dataclass
class ConsoleContext:
    """What the routes share: the live session (the coordinator may replace it), the
    viser port for the page, and the driving token."""

    session: ConsoleSession
    viser_port: int
    token: str | None  # None: loopback, no token needed
    on_new_session: Callable[[ConsoleSession], None] | None = None
    operators: int = 0
    hosts: tuple[str, ...] = LOOPBACK_NAMES
    """The ``Host`` names served (DNS rebinding guard)."""
    origins: OriginPolicy = field(default_factory=OriginPolicy)

    def replace_session(self, session: ConsoleSession) -> None:
        old = self.session
        for _ in range(self.operators):
            session.operator_joined()
        self.session = session
        if self.on_new_session:
            self.on_new_session(session)
        old.close()

    def operator_joined(self) -> None:
        self.operators += 1
        self.session.operator_joined()

    def operator_left(self) -> None:
        self.operators = max(0, self.operators - 1)
        self.session.operator_left()
