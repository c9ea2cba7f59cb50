"""The two rights of :mod:`app.console.web.auth` as FastAPI dependencies, declared once.

Every route names one: :attr:`Access.read` (the state, frames, CSVs, the coordinator's
views) or :attr:`Access.drive` (anything that changes the session or moves a robot).
Both check the ``Origin`` of state-changing requests (:mod:`app.console.web.guard`);
the ``Host`` rule is the app's middleware and covers every route. Where tokens are in
use, the three ways of showing one (header, query, cookie) are security schemes of
the OpenAPI document, so clients and schemathesis see which routes need what.
The WebSockets use :meth:`Access.of_socket`, the same rules before the handshake is
accepted.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fastapi import Depends, HTTPException, Request, Security, WebSocket
from fastapi.security import APIKeyCookie, APIKeyHeader, APIKeyQuery

from app.console.web.auth import COOKIE, HEADER, QUERY, Right, Secrets
from app.console.web.guard import SAFE_METHODS, OriginPolicy
from app.console.web.models import ERRORS

NEEDS_A_TOKEN = "this console needs a token: the viewer token to watch, the driving token to drive"
WATCH_ONLY = "watching only: the viewer token cannot drive"
FOREIGN_ORIGIN = "refused: this request came from a page of another origin"


class Access:
    """The read and drive dependencies of one console, and their documented answers."""

    def __init__(self, secrets: Secrets, origins: OriginPolicy) -> None:
        self.secrets = secrets
        self.origins = origins
        self.right = self._right_dependency()

        def check_origin(request: Request) -> None:
            if request.method not in SAFE_METHODS and \
                    not origins.allows(request.headers.get("origin"), request.headers.get("host")):
                raise HTTPException(status_code=403, detail=FOREIGN_ORIGIN)

        def read(request: Request, right: Right = Depends(self.right)) -> Right:
            check_origin(request)
            if right < Right.VIEW:
                raise HTTPException(status_code=401, detail=NEEDS_A_TOKEN)
            return right

        def drive(request: Request, right: Right = Depends(self.right)) -> Right:
            check_origin(request)
            if right < Right.VIEW:
                raise HTTPException(status_code=401, detail=NEEDS_A_TOKEN)
            if right < Right.DRIVE:
                raise HTTPException(status_code=403, detail=WATCH_ONLY)
            return right

        self.read: Callable[..., Right] = read
        self.drive: Callable[..., Right] = drive

    def _right_dependency(self) -> Callable[..., Right]:
        secrets = self.secrets
        if not secrets.needed:
            def everyone_drives() -> Right:
                return Right.DRIVE
            return everyone_drives
        header = APIKeyHeader(name=HEADER, auto_error=False, scheme_name="token-header",
                              description="the driving or the viewer token printed when the console started")
        query = APIKeyQuery(name=QUERY, auto_error=False, scheme_name="token-query",
                            description="the same tokens, in a link")
        cookie = APIKeyCookie(name=COOKIE, auto_error=False, scheme_name="session-cookie",
                              description="the session cookie a page gets on its first visit with ?token=")

        def right_of_request(given_header: str | None = Security(header), given_query: str | None = Security(query),
                             given_cookie: str | None = Security(cookie)) -> Right:
            return secrets.right_of(given_header, given_query, given_cookie)
        return right_of_request

    @property
    def read_responses(self) -> dict[int | str, dict[str, Any]]:
        """``responses=`` of a read route."""
        return ERRORS(401) if self.secrets.needed else {}

    @property
    def drive_responses(self) -> dict[int | str, dict[str, Any]]:
        """``responses=`` of a drive route."""
        return ERRORS(401, 403) if self.secrets.needed else ERRORS(403)

    def right_of_request(self, request: Request) -> Right:
        """The right a request's credentials give, read without declaring them (a route
        that answers everyone, and says more to those with a right)."""
        return self.secrets.right_of(request.headers.get(HEADER), request.query_params.get(QUERY),
                                     request.cookies.get(COOKIE))

    def of_socket(self, socket: WebSocket) -> Right | None:
        """A WebSocket's right before its handshake is accepted; None when its page is of
        another origin (every WebSocket is checked: a browser sends one from any page)."""
        if not self.origins.allows(socket.headers.get("origin"), socket.headers.get("host")):
            return None
        return self.secrets.right_of(socket.headers.get(HEADER), socket.query_params.get(QUERY),
                                     socket.cookies.get(COOKIE))
