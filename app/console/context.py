"""What the console's routes share, in one typed object: the operator desk (with its
robots), the recording, the viser port, the driving token and the web rules.

It lives apart from the routes so that every router (the operator's, the
coordinator's) can name its type without importing the others.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from app.console.desk import OperatorDesk
from app.console.store import SessionStore
from app.console.web_guard import LOOPBACK_NAMES, OriginPolicy


@dataclass
class ConsoleContext:
    """What the routes share: the desk (whose robot the coordinator may replace), the
    recording every session writes to, the viser port for the page, and the driving token."""

    desk: OperatorDesk
    store: SessionStore
    viser_port: int
    token: str | None  # None: loopback, no token needed
    hosts: tuple[str, ...] = LOOPBACK_NAMES
    """The ``Host`` names served (DNS rebinding guard)."""
    origins: OriginPolicy = field(default_factory=OriginPolicy)
