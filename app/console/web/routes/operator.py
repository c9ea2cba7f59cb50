"""The operator's REST routes: the session's controls, the operator's input, the state
and the per-episode data.

Each route names its right once (``Access.read`` or ``Access.drive``); the desk
(app/console/desk/desk.py) routes the operator's input and the robot plays the session.
"""

from __future__ import annotations

import asyncio
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, HTTPException, Query, Request
from pydantic import BaseModel, ConfigDict, Field

from app.console.desk.desk import NobodyWaiting, NoSuchRobot, RobotTaken
from app.console.recording.store import episodes_csv, steps_csv
from app.console.robot.help_request import NotInHelpMode, StaleInput
from app.console.robot.session_state import SessionNotRunning
from app.console.settings import STEP_RATE
from app.console.web.access import Access
from app.console.web.auth import Right
from app.console.web.context import ConsoleContext
from app.console.web.limits import MAX_WAIT_S, Paces
from app.console.web.models import (
    ERRORS,
    STATE,
    ActionReceipt,
    CSVResponse,
    HandBackReceipt,
    Health,
    TakeBody,
    csv_response,
    receipt_once_recorded,
    statuses,
)
from app.console.web.ws_messages import Frame, RobotNumber
from app.fleets.operator_names import DEFAULT_OPERATOR, NAME_PATTERN, NAME_RULE
from app.sim.config import Action


def _operator_name(name: Annotated[str | None, Query(alias="operator", pattern=NAME_PATTERN, max_length=32,
                                                   description=f"the operator this is ({NAME_RULE}); default: "
                                                               "the console's one operator")] = None) -> str:
    return name or DEFAULT_OPERATOR


Operator = Annotated[str, Depends(_operator_name)]
"""Which operator a request speaks for (``?operator=NAME``; none: the default operator,
an API client's)."""


def allowed(ctx: ConsoleContext, operator: str) -> str:
    """``operator``, unless the session's protocol lists its operators and not this one (403)."""
    names = ctx.desk.allowed_operators
    if operator != DEFAULT_OPERATOR and names and operator not in names:
        raise HTTPException(status_code=403, detail=f"this session's operators are {', '.join(names)}")
    return operator


class ActionBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    action: Literal["move_forward", "turn_left", "turn_right", "stop"] = Field(
        description="one discrete action, as in the paper")
    frame: Frame | None = Field(None, description="the number (frame_seq) of the frame the operator acted on; "
                                                  "refused (409) if the robot has moved on its own since")
    robot: RobotNumber | None = Field(None, description="the robot that frame is of (default: the one driven)")


class StepRateBody(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)  # no true-as-1.0
    hz: float = Field(ge=STEP_RATE.min_hz, le=STEP_RATE.max_hz, allow_inf_nan=False,
                      description="autonomous steps per second")


async def paced(paces: Paces, request: Request) -> None:
    """Wait for this client's turn (app.console.web.limits); 429 when the wait would be too long."""
    pace = paces.of(request.client.host if request.client else "")
    delay = pace.delay()
    if delay > MAX_WAIT_S:
        pace.give_back()
        raise HTTPException(status_code=429, detail="slow down: more inputs than a person can press")
    if delay > 0:
        await asyncio.sleep(delay)


def operator_router(ctx: ConsoleContext, access: Access) -> APIRouter:
    """The operator's routes, in the order the OpenAPI document lists them: the session's
    controls, the operator's input (at a person's pace), then the recorded episodes."""
    r = APIRouter()
    _session_controls(r, ctx, access)
    _operator_input(r, ctx, access)
    _recorded_data(r, ctx, access)
    return r


def _session_controls(r: APIRouter, ctx: ConsoleContext, access: Access) -> None:
    read = {"dependencies": [Depends(access.read)], "responses": access.read_responses}
    drive = {"dependencies": [Depends(access.drive)]}
    guarded = access.drive_responses

    @r.get("/api/health", response_model=Health, response_model_exclude_none=True)
    def health(request: Request) -> dict:
        """Up or not, for anyone the ``Host`` rule lets in; the session's id and state only
        with a token where one is needed."""
        if access.right_of_request(request) < Right.VIEW:
            return {"status": "ok"}
        desk = ctx.desk
        return {"status": "ok", "session": desk.shown().session_id, "session_status": desk.status.value,
                "robots": len(desk.robots)}

    @r.get("/api/state", **STATE, **read)
    def state(operator: Operator) -> dict:
        """The console as ``operator``'s page shows it (the robot they are on in its large view)."""
        return ctx.desk.state(allowed(ctx, operator))

    @r.post("/api/session/start", **STATE, **drive,
            responses={**guarded, **ERRORS(409, e409="the session has already finished or was stopped")})
    def start() -> dict:
        """Starts every robot of the console (a fleet of one: its session)."""
        with statuses((SessionNotRunning, 409)):
            ctx.desk.start()
        return ctx.desk.state()

    @r.post("/api/session/pause", **STATE, responses=guarded, **drive)
    def pause() -> dict:
        ctx.desk.pause()
        return ctx.desk.state()

    @r.post("/api/session/resume", **STATE, responses=guarded, **drive)
    def resume() -> dict:
        ctx.desk.resume()
        return ctx.desk.state()

    @r.post("/api/session/skip", **STATE, responses=guarded, **drive)
    def skip(operator: Operator) -> dict:
        """Ends the episode of the robot the operator's page shows (the others go on)."""
        ctx.desk.skip(allowed(ctx, operator))
        return ctx.desk.state(operator)

    @r.post("/api/session/stop", **STATE, responses=guarded, **drive)
    def stop() -> dict:
        ctx.desk.stop()
        return ctx.desk.state()

    @r.put("/api/session/step-rate", **STATE, responses={**guarded, **ERRORS(400, 413)}, **drive)
    def step_rate(body: StepRateBody) -> dict:
        ctx.desk.set_step_rate(body.hz)
        return ctx.desk.state()


def _operator_input(r: APIRouter, ctx: ConsoleContext, access: Access) -> None:
    """The operator's inputs, each at a person's pace (one :class:`Paces` for the three)."""
    drive = {"dependencies": [Depends(access.drive)]}
    guarded = access.drive_responses
    paces = Paces()
    inputs = {**ERRORS(413, 429, e429="more inputs than a person can press: wait and send again")}

    @r.post("/api/action", response_model=ActionReceipt, **drive,
            responses={**guarded, **inputs, **ERRORS(400, 409, e409="help is not requested (the robot drives), or "
                                                                    "the frame named is older than the robot's "
                                                                    "last move of its own")})
    async def action(body: ActionBody, request: Request, operator: Operator) -> ActionReceipt:
        """Answers once the step is taken and committed to the recording (or the input was
        dropped: the session paused, skipped or got a newer input first)."""
        await paced(paces, request)
        with statuses(((NotInHelpMode, StaleInput), 409)):
            ticket = ctx.desk.submit_action(Action[body.action.upper()], frame=body.frame, robot=body.robot,
                                            operator=allowed(ctx, operator))
        return await receipt_once_recorded(ticket)

    @r.post("/api/desk/take", **STATE, **drive,
            responses={**guarded, **inputs, **ERRORS(400, 404, 409, e404="no robot with that number",
                                                     e409="no robot is waiting for help, or another "
                                                          "operator drives the one named")})
    async def take(body: TakeBody, request: Request, operator: Operator) -> dict:
        """The operator moves to a robot: the one named, or the next in the help queue (the
        page's Tab). The robot left, if it still asks, goes to the back of the queue."""
        await paced(paces, request)
        with statuses((NoSuchRobot, 404), ((NobodyWaiting, RobotTaken), 409)):
            await asyncio.to_thread(ctx.desk.take, body.robot, allowed(ctx, operator))
        return await asyncio.to_thread(ctx.desk.state, operator)

    @r.post("/api/hand-back", response_model=HandBackReceipt, **drive,
            responses={**guarded, **inputs,
                       **ERRORS(409, e409="no takeover is open, or it is shorter than its minimum")})
    async def hand_back(request: Request, operator: Operator) -> HandBackReceipt:
        """The operator ends the open takeover (the page's R key): the robot drives the next step."""
        await paced(paces, request)
        why = await asyncio.to_thread(ctx.desk.hand_back, allowed(ctx, operator))
        if why is not None:
            raise HTTPException(status_code=409, detail=why)
        return HandBackReceipt(handed_back=True)


def _recorded_data(r: APIRouter, ctx: ConsoleContext, access: Access) -> None:
    read = {"dependencies": [Depends(access.read)], "responses": access.read_responses}

    @r.get("/api/episodes", response_model=list[dict[str, Any]], **read)
    def episodes() -> list[dict]:
        """The ended episodes of every robot of the console, robot by robot."""
        return ctx.store.episodes(sessions=ctx.desk.session_ids)

    @r.get("/api/episodes.csv", response_class=CSVResponse, **read)
    def episodes_csv_route() -> CSVResponse:
        """The per-episode CSV of every robot's session, the same file ``askhelp export`` writes."""
        sessions = ctx.desk.session_ids
        return csv_response(episodes_csv(ctx.store.episodes(sessions=sessions)), f"askhelp-{sessions[0]}.csv")

    @r.get("/api/steps.csv", response_class=CSVResponse, **read)
    def steps_csv_route() -> CSVResponse:
        """Every recorded step of every robot's session, each helper's step with the
        operator who gave it (``askhelp export --steps`` writes the same rows)."""
        sessions = ctx.desk.session_ids
        return csv_response(steps_csv(ctx.store.step_rows(sessions=sessions)), f"askhelp-{sessions[0]}-steps.csv")
