"""What the console's routes share, in one typed object: the operator desk (with its
robots), the recording, the viser server behind the console, the secrets and the web
rules.

It lives apart from the routes so that every router (the operator's, the
coordinator's, the viser proxy) can name its type without importing the others.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from app.console.desk.desk import OperatorDesk
from app.console.recording.store import SessionStore
from app.console.web.auth import Secrets
from app.console.web.guard import LOOPBACK_NAMES, OriginPolicy


@dataclass
class ConsoleContext:
    """What the routes share: the desk (whose robot the coordinator may replace), the
    recording every session writes to, where the viser server listens (127.0.0.1 only:
    pages reach it through the console's ``/viser``) and the secret that opens it, and
    the tokens of the two rights."""

    desk: OperatorDesk
    store: SessionStore
    viser_port: int
    secrets: Secrets = field(default_factory=Secrets)
    """Both None: loopback, everyone drives (app.console.web.auth)."""
    viser_secret: str = ""
    """What the console's proxy shows the viser server; nothing else is let in there."""
    hosts: tuple[str, ...] = LOOPBACK_NAMES
    """The ``Host`` names served (DNS rebinding guard)."""
    origins: OriginPolicy = field(default_factory=OriginPolicy)
