"""The console's web app, assembled from its parts: the ``Host`` rule and the body cap
for every request, the rights (app/console/web/access.py) each route names once, and the
routers of app/console/web/routes/: the pages (page.py), the operator's routes
(operator.py) and WebSocket (operator_socket.py), the questionnaire page's route
(questionnaire.py), the viser proxy (viser_proxy.py) and the coordinator's routes
(coordinator.py). The operator desk (app/console/desk/desk.py) routes the operator's
input, and the robot (app/console/robot/robot.py) plays the session.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from fastapi.staticfiles import StaticFiles
from starlette.middleware.trustedhost import TrustedHostMiddleware

from app.console.desk.session import Fleet
from app.console.web.access import Access
from app.console.web.context import ConsoleContext
from app.console.web.limits import BodyLimit
from app.console.web.routes.operator import operator_router
from app.console.web.routes.operator_socket import socket_router
from app.console.web.routes.page import STATIC, pages_router
from app.console.web.routes.questionnaire import questionnaire_router
from app.console.web.routes.viser_proxy import viser_router


def create_app(ctx: ConsoleContext, make_session: Callable[[Path, str], Fleet] | None = None,
               studies: Path | None = None) -> FastAPI:
    """The console's app. ``make_session(protocol_path, participant)`` lets the coordinator
    start participants' sessions; without it the coordinator's routes are absent."""
    app = FastAPI(title="askhelp console", version="1", description="Drive and watch a live askhelp session.")
    app.state.ctx = ctx
    app.add_exception_handler(RequestValidationError, _invalid_request)
    if STATIC.is_dir():
        app.mount("/static", StaticFiles(directory=STATIC), name="static")
    # Outermost first: a foreign Host is refused before anything reads the body.
    app.add_middleware(BodyLimit)
    app.add_middleware(TrustedHostMiddleware, allowed_hosts=list(ctx.hosts))
    access = Access(ctx.secrets, ctx.origins)
    if make_session is not None:
        from app.console.desk.coordinator import STUDIES
        from app.console.web.routes.coordinator import create_coordinator_router

        app.include_router(create_coordinator_router(ctx, access, make_session, studies or STUDIES))
    app.include_router(operator_router(ctx, access))
    app.include_router(questionnaire_router(ctx, access))
    app.include_router(pages_router(ctx, with_coordinator=make_session is not None))
    app.include_router(socket_router(ctx, access))
    app.include_router(viser_router(ctx, access))
    return app


async def _invalid_request(request: Request, exc: Exception) -> JSONResponse:
    """422 with where and why, but not the offending input: FastAPI's own handler echoes
    it back and fails (a 500) on a body that is not valid UTF-8."""
    assert isinstance(exc, RequestValidationError)
    errors = [{"loc": [p if isinstance(p, int) else str(p) for p in e.get("loc", ())],
               "msg": str(e.get("msg", "")), "type": str(e.get("type", ""))} for e in exc.errors()]
    return JSONResponse(status_code=422, content={"detail": errors})
