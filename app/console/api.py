"""The console's HTTP and WebSocket API (routes only: the operator desk, app/console/desk.py,
routes the operator's input, and the robot, app/console/robot.py, plays the session).

Drive routes (anything that changes the session or moves the robot) need the token
when the server is bound to a non-loopback address; read routes never do.
"""

from __future__ import annotations

import asyncio
import json
import secrets
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, Literal

import viser
from fastapi import Depends, FastAPI, HTTPException, Request, Security, WebSocket, WebSocketDisconnect
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse
from fastapi.security import APIKeyHeader, APIKeyQuery
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field
from starlette.middleware.trustedhost import TrustedHostMiddleware

from app.console import keymap
from app.console.api_models import (
    ERRORS,
    STATE,
    ActionReceipt,
    CSVResponse,
    HandBackReceipt,
    Health,
    TakeBody,
    csv_response,
)
from app.console.context import ConsoleContext
from app.console.desk import NobodyWaiting, NoSuchRobot
from app.console.help_request import ActionTicket, NotInHelpMode
from app.console.session import Fleet
from app.console.session_state import SessionNotRunning
from app.console.settings import STEP_RATE
from app.console.store import episodes_csv
from app.console.web_guard import SAFE_METHODS
from app.fleet import MAX_ROBOTS
from app.resources import static_dir
from app.sim.config import Action

STATIC = static_dir()
MAX_WS_MESSAGE = 4096


class ActionBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    action: Literal["move_forward", "turn_left", "turn_right", "stop"] = Field(
        description="one discrete action, as in the paper")


class StepRateBody(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)  # no true-as-1.0
    hz: float = Field(ge=STEP_RATE.min_hz, le=STEP_RATE.max_hz, allow_inf_nan=False,
                      description="autonomous steps per second")


ACTION_WAIT_S = 5.0


def create_app(ctx: ConsoleContext, make_session: Callable[[Path, str], Fleet] | None = None,
               studies: Path | None = None) -> FastAPI:
    """The routes. ``make_session(protocol_path, participant)`` lets the coordinator start
    participants' sessions; without it the coordinator routes are absent."""
    app = FastAPI(title="askhelp console", version="1", description="Drive and watch a live askhelp session.")
    app.state.ctx = ctx

    @app.exception_handler(RequestValidationError)
    async def invalid_request(request: Request, exc: RequestValidationError) -> JSONResponse:
        """422 with where and why, but not the offending input: FastAPI's own handler
        echoes it back and fails (a 500) on a body that is not valid UTF-8."""
        errors = [{"loc": [p if isinstance(p, int) else str(p) for p in e.get("loc", ())],
                   "msg": str(e.get("msg", "")), "type": str(e.get("type", ""))} for e in exc.errors()]
        return JSONResponse(status_code=422, content={"detail": errors})
    if STATIC.is_dir():
        app.mount("/static", StaticFiles(directory=STATIC), name="static")
    app.add_middleware(TrustedHostMiddleware, allowed_hosts=list(ctx.hosts))

    def check_origin(request: Request) -> None:
        if request.method not in SAFE_METHODS and \
                not ctx.origins.allows(request.headers.get("origin"), request.headers.get("host")):
            raise HTTPException(status_code=403, detail="refused: this request came from a page of another origin")

    if ctx.token is None:
        def require_driver(request: Request) -> None:
            check_origin(request)
    else:
        header_key = APIKeyHeader(name="x-askhelp-token", auto_error=False,
                                  description="the driving token printed when the console started")
        query_key = APIKeyQuery(name="token", auto_error=False, description="the same token, for links")

        def require_driver(request: Request, header: str | None = Security(header_key),
                           query: str | None = Security(query_key)) -> None:
            check_origin(request)
            if not token_matches(header or query, ctx.token):
                raise HTTPException(status_code=401,
                                    detail="driving needs the token printed when the console started")

    guarded = ERRORS(403) if ctx.token is None else ERRORS(401, 403)
    drive = {"dependencies": [Depends(require_driver)]}

    if make_session is not None:
        from app.console.coordinator import STUDIES, create_coordinator_router

        app.include_router(create_coordinator_router(ctx, require_driver, make_session, studies or STUDIES,
                                                     ctx.token is not None))

    @app.get("/api/health", response_model=Health)
    def health() -> dict:
        desk = ctx.desk
        return {"status": "ok", "session": desk.shown().session_id, "session_status": desk.status.value,
                "robots": len(desk.robots)}

    @app.get("/api/state", **STATE)
    def state() -> dict:
        return ctx.desk.state()

    @app.post("/api/session/start", **STATE, **drive,
              responses={**guarded, **ERRORS(409, e409="the session has already finished or was stopped")})
    def start() -> dict:
        """Starts every robot of the console (a fleet of one: its session)."""
        try:
            ctx.desk.start()
        except SessionNotRunning as exc:
            raise HTTPException(status_code=409, detail=str(exc)) from None
        return ctx.desk.state()

    @app.post("/api/session/pause", **STATE, responses=guarded, **drive)
    def pause() -> dict:
        ctx.desk.pause()
        return ctx.desk.state()

    @app.post("/api/session/resume", **STATE, responses=guarded, **drive)
    def resume() -> dict:
        ctx.desk.resume()
        return ctx.desk.state()

    @app.post("/api/session/skip", **STATE, responses=guarded, **drive)
    def skip() -> dict:
        """Ends the episode of the robot the page shows (the others go on)."""
        ctx.desk.skip()
        return ctx.desk.state()

    @app.post("/api/session/stop", **STATE, responses=guarded, **drive)
    def stop() -> dict:
        ctx.desk.stop()
        return ctx.desk.state()

    @app.put("/api/session/step-rate", **STATE, responses={**guarded, **ERRORS(400)}, **drive)
    def step_rate(body: StepRateBody) -> dict:
        ctx.desk.set_step_rate(body.hz)
        return ctx.desk.state()

    @app.post("/api/action", response_model=ActionReceipt, **drive,
              responses={**guarded, **ERRORS(400, 409, e409="help is not requested: the robot drives")})
    def action(body: ActionBody) -> ActionReceipt:
        """Answers once the step is taken and committed to the recording (or the input was
        dropped: the session paused, skipped or got a newer input first)."""
        try:
            ticket = ctx.desk.submit_action(Action.parse(body.action))
        except NotInHelpMode as exc:
            raise HTTPException(status_code=409, detail=str(exc)) from None
        ticket.done.wait(ACTION_WAIT_S)
        return _receipt(ticket)

    @app.post("/api/desk/take", **STATE, **drive,
              responses={**guarded, **ERRORS(400, 404, 409, e404="no robot with that number",
                                             e409="no robot is waiting for help")})
    def take(body: TakeBody) -> dict:
        """The operator moves to a robot: the one named, or the next in the help queue (the
        page's Tab). The robot left, if it still asks, goes to the back of the queue."""
        try:
            ctx.desk.take(body.robot)
        except NoSuchRobot as exc:
            raise HTTPException(status_code=404, detail=str(exc)) from None
        except NobodyWaiting as exc:
            raise HTTPException(status_code=409, detail=str(exc)) from None
        return ctx.desk.state()

    @app.post("/api/hand-back", response_model=HandBackReceipt, **drive,
              responses={**guarded, **ERRORS(409, e409="no takeover is open, or it is shorter than its minimum")})
    def hand_back() -> HandBackReceipt:
        """The operator ends the open takeover (the page's R key): the robot drives the next step."""
        why = ctx.desk.hand_back()
        if why is not None:
            raise HTTPException(status_code=409, detail=why)
        return HandBackReceipt(handed_back=True)

    @app.get("/api/episodes", response_model=list[dict[str, Any]])
    def episodes() -> list[dict]:
        """The ended episodes of every robot of the console, robot by robot."""
        return ctx.store.episodes(sessions=ctx.desk.session_ids)

    @app.get("/api/episodes.csv", response_class=CSVResponse)
    def episodes_csv_route() -> CSVResponse:
        """The per-episode CSV of every robot's session, the same file ``askhelp export`` writes."""
        sessions = ctx.desk.session_ids
        return csv_response(episodes_csv(ctx.store.episodes(sessions=sessions)), f"askhelp-{sessions[0]}.csv")

    @app.get("/", response_class=HTMLResponse, include_in_schema=False)
    def page() -> HTMLResponse:
        return HTMLResponse(console_page(ctx))

    @app.websocket("/ws")
    async def ws(socket: WebSocket) -> None:
        """State pushed on change; operator actions in, ``{"type": "action", "action": ...}``.
        A handshake from a page of another origin is refused (HTTP 403) before anything
        is sent or received."""
        if not ctx.origins.allows(socket.headers.get("origin"), socket.headers.get("host")):
            await socket.close(code=1008)
            return
        await socket.accept()
        token = socket.query_params.get("token")
        may_drive = ctx.token is None or token_matches(token, ctx.token)
        last = None

        async def push() -> None:
            nonlocal last
            seen, built = -1, 0.0
            while True:
                # Built only after the desk changed (and twice a second regardless), in a
                # worker thread: a robot busy beginning its next episode holds its lock for
                # a while, and the operator's input must not wait behind that.
                if ctx.desk.version == seen and time.monotonic() - built < 0.5:
                    await asyncio.sleep(0.02)
                    continue
                seen, built = ctx.desk.version, time.monotonic()
                st = await asyncio.to_thread(ctx.desk.state)
                st["may_drive"] = may_drive
                text = json.dumps(st)
                if text != last:
                    # The server's clock rides along, outside the comparison: the page
                    # counts a robot's waiting time from ``waiting_since`` with it.
                    await socket.send_text(f'{text[:-1]}, "sent_at": {time.time():.3f}}}')
                    last = text
                await asyncio.sleep(0.02)

        pusher = asyncio.create_task(push())
        if may_drive:
            ctx.desk.operator_joined()
        try:
            while True:
                frame = await socket.receive()
                if frame["type"] == "websocket.disconnect":
                    break
                raw = frame.get("text")
                if raw is None:
                    await socket.send_text(json.dumps({"type": "error", "detail": "send JSON text, not binary"}))
                    continue
                if len(raw) > MAX_WS_MESSAGE:
                    await socket.send_text(json.dumps({"type": "error", "detail": "message too large"}))
                    continue
                try:
                    msg = json.loads(raw)
                    kind = msg.get("type")
                except (ValueError, AttributeError, RecursionError):
                    await socket.send_text(json.dumps({"type": "error", "detail": "malformed message"}))
                    continue
                if kind not in ("action", "hand_back", "take"):
                    await socket.send_text(json.dumps({"type": "error", "detail": f"unknown message type {kind!r}"}))
                    continue
                if not may_drive:
                    await socket.send_text(json.dumps({"type": "error", "detail": "watching only: no token"}))
                    continue
                if kind == "take":
                    await socket.send_text(json.dumps(_take(ctx, msg.get("robot"))))
                    continue
                if kind == "hand_back":
                    why = ctx.desk.hand_back()
                    reply = {"type": "handed_back"} if why is None else {"type": "ignored", "detail": why}
                    await socket.send_text(json.dumps(reply))
                    continue
                try:
                    ticket = ctx.desk.submit_action(Action.parse(str(msg.get("action", ""))))
                except NotInHelpMode as exc:
                    await socket.send_text(json.dumps({"type": "ignored", "detail": str(exc)}))
                    continue
                except ValueError as exc:
                    await socket.send_text(json.dumps({"type": "error", "detail": str(exc)}))
                    continue
                await asyncio.to_thread(ticket.done.wait, ACTION_WAIT_S)
                await socket.send_text(json.dumps({"type": "ack", **_receipt(ticket).model_dump()}))
        except (WebSocketDisconnect, RuntimeError):
            pass  # the page went away (a RuntimeError is a send on a socket that just closed)
        finally:
            pusher.cancel()
            if may_drive:
                ctx.desk.operator_left()

    return app


def _take(ctx: ConsoleContext, robot: object) -> dict:
    """The WebSocket's ``{"type": "take", "robot": N}`` (``robot`` left out: the next in the queue)."""
    if robot is not None and (type(robot) is not int or not 1 <= robot <= MAX_ROBOTS):
        return {"type": "error", "detail": f"robot must be a whole number from 1 to {MAX_ROBOTS}"}
    try:
        taken = ctx.desk.take(robot)
    except (NoSuchRobot, NobodyWaiting) as exc:
        return {"type": "ignored", "detail": str(exc)}
    return {"type": "taken", "robot": taken.number}


def token_matches(given: str | None, token: str) -> bool:
    """Constant-time, and on bytes: compare_digest refuses non-ASCII str, which a client
    may well send."""
    return bool(given) and secrets.compare_digest(given.encode("utf-8", "replace"), token.encode("utf-8"))


def _receipt(ticket: ActionTicket) -> ActionReceipt:
    name = ticket.action.name.lower()
    if ticket.status == "recorded":
        return ActionReceipt(accepted=name, recorded=True, step=ticket.step)
    detail = "dropped: the session paused, skipped or got a newer input first" if ticket.status == "dropped" \
        else "taken but not yet recorded"
    return ActionReceipt(accepted=name, recorded=False, detail=detail)


_VISER_INDEX = Path(viser.__file__).parent / "client" / "build" / "index.html"


def console_page(ctx: ConsoleContext) -> str:
    """viser's own client page with askhelp's input and control script added. Nothing
    from the request is written into it: the script reads the token from the page's own
    URL, and the viser address is built in the browser from the page's location, so it
    follows the page's scheme (``wss://`` behind HTTPS) and host. The step-rate bounds
    and the key map come from the server too, so the page cannot disagree with the API
    or with the side panel's key table."""
    html = _VISER_INDEX.read_text(encoding="utf-8")
    cfg = json.dumps({"viserPort": int(ctx.viser_port), "stepRate": STEP_RATE.for_page(),
                      "keymap": keymap.for_page()}).replace("<", "\\u003c")
    # The inline part runs before viser's bundle: it points the viser client at its own
    # server (``?websocket=``) before that client reads the URL.
    redirect = ("(function(){var a=window.ASKHELP,l=window.location,p=new URLSearchParams(l.search);"
                "a.viserUrl=(l.protocol==='https:'?'wss://':'ws://')+l.hostname+':'+a.viserPort;"
                "if(!p.has('websocket')){p.set('websocket',a.viserUrl);l.replace(l.pathname+'?'+p.toString());}})();")
    inject = (f'<link rel="stylesheet" href="/static/console.css">'
              f'<script>window.ASKHELP = {cfg};{redirect}</script><script src="/static/console.js" defer></script>')
    # The tab's own name (viser's page calls itself "Viser"); the help-request aid changes it.
    html = html.replace("<title>Viser</title>", "<title>askhelp console</title>", 1)
    return html.replace("</head>", inject + "</head>", 1)
