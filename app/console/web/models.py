"""What the console's routes answer, declared so the OpenAPI document tells the truth.

Generated clients and tools such as schemathesis trust the document: every status code
and content type a route can answer is listed here once and attached to the routes, and
:func:`statuses` turns the rooms' errors into those codes, so a route's declaration and
its answers are read side by side.
"""

from __future__ import annotations

import asyncio
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Annotated, Any

from fastapi import HTTPException
from fastapi.responses import Response
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, create_model

from app.console.robot.help_request import ActionTicket
from app.console.robot.state import TILE_FIELDS, RobotState
from app.fleets.dealing import MAX_ROBOTS

ACTION_WAIT_S = 5.0
"""How long the answer to an operator's action waits for its step to be committed; past
it, the receipt says the input was taken but not yet recorded."""


class ActionReceipt(BaseModel):
    accepted: str
    recorded: bool = Field(description="the step it caused is committed to the recording")
    step: int | None = Field(None, description="that step's number in the episode")
    detail: str = ""


async def receipt_once_recorded(ticket: ActionTicket) -> ActionReceipt:
    """The answer to an operator's action (on the REST route and on the socket alike), given
    once its step is committed to the recording, the input was dropped, or
    :data:`ACTION_WAIT_S` passed. The wait is in a worker thread: the event loop goes on
    serving the other pages meanwhile."""
    await asyncio.to_thread(ticket.done.wait, ACTION_WAIT_S)
    name = ticket.action.name.lower()
    if ticket.status == "recorded":
        return ActionReceipt(accepted=name, recorded=True, step=ticket.step)
    detail = "dropped: the session paused, skipped or got a newer input first" if ticket.status == "dropped" \
        else "taken but not yet recorded"
    return ActionReceipt(accepted=name, recorded=False, detail=detail)


def whole_number(value: Any) -> Any:
    """JSON's integers: 5 and 5.0 (JSON Schema counts both), never true or "5"."""
    if isinstance(value, float) and value.is_integer():
        return int(value)
    return value


class TakeBody(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)  # no true-as-1, no "5"
    robot: Annotated[int, Field(ge=1, le=MAX_ROBOTS), BeforeValidator(whole_number)] | None = Field(
        None, description="the robot to drive; left out: the next robot in the help queue")


class HandBackReceipt(BaseModel):
    handed_back: bool = Field(description="the takeover ends before the next step; the robot drives it")


class Health(BaseModel):
    """Whether the console is up; to a request without a token (where one is needed),
    nothing else: the session's id and state are session data."""

    status: str
    session: str | None = Field(None, description="the session of the robot the operator's page shows")
    session_status: str | None = Field(None, description="idle, running, paused, finished or stopped: the "
                                                         "console's, over every robot")
    robots: int | None = Field(None, description="robots the console serves (each its own session)")


def _tile_model() -> type[BaseModel]:
    """``RobotTile``: the fields of :class:`RobotState` marked ``tile``, with the desk's
    ``driven``; derived, so the tile and the robot's state cannot disagree."""
    fields: dict[str, Any] = {name: (f.annotation, f) for name, f in RobotState.model_fields.items()
                              if name in TILE_FIELDS}
    fields["driven"] = (bool, Field(description="the operator is on this robot"))
    return create_model("RobotTile", __config__=ConfigDict(extra="allow"),
                        __doc__="One robot of the console, as its tile on the operator's page shows it.", **fields)


RobotTile = _tile_model()


class ConsoleState(RobotState):
    """The live session as the page sees it (the WebSocket pushes the same object): the
    shown robot's state (:class:`app.console.robot.state.RobotState`) and the desk's. The
    episode fields are present only while an episode is being played."""

    model_config = ConfigDict(extra="allow")
    operators: int
    fleet_status: str = Field(description="idle, running, paused, finished or stopped, over every robot")
    robots: list[RobotTile] = Field(description="every robot of the console, in order (one for a console of one)")  # type: ignore[valid-type]
    driven: int | None = Field(None, description="the robot the operator is on (its input goes there); none in a "
                                                 "fleet before a robot asked")
    queue: list[int] = Field(description="the robots waiting for the operator, in queue order")
    queue_order: str = Field(description="oldest (the robot waiting longest first), uncertain (the lowest "
                                         "certainty c_t first) or cur (Fleet-DAgger's C.U.R.)")
    questionnaire: dict[str, Any] | None = Field(None, description="the questionnaire the participant is asked now "
                                                                   "(its key, items and what it follows), or null")


class CSVResponse(Response):
    media_type = "text/csv"


class PNGResponse(Response):
    media_type = "image/png"


class JPEGResponse(Response):
    media_type = "image/jpeg"


_ERROR_TEXT = {
    400: "the request body could not be read",
    401: "needs a token: the viewer token to watch, the driving token to drive",
    403: "the request came from a page of another origin, or its token may only watch",
    404: "no such resource",
    409: "the session is not in a state that allows this",
    413: "the request body is larger than the console takes",
    429: "too many inputs too fast: wait and send again",
}


_ERROR_BODY = {"application/json": {"schema": {"title": "ErrorDetail", "type": "object", "required": ["detail"],
                                              "properties": {"detail": {"type": "string"}}}}}


def ERRORS(*codes: int, **texts: str) -> dict[int | str, dict[str, Any]]:
    """``responses=`` for a route: each code with its JSON error body, whatever the
    route's own media type (an image route's 404 is still JSON); ``texts``
    (``e409="..."``) override the default description."""
    return {code: {"description": texts.get(f"e{code}", _ERROR_TEXT[code]), "content": _ERROR_BODY}
            for code in codes}


ErrorKinds = type[Exception] | tuple[type[Exception], ...]


@contextmanager
def statuses(*rules: tuple[ErrorKinds, int]) -> Iterator[None]:
    """The rooms' errors inside the block as the statuses a route declares (``ERRORS``):
    the first rule whose kinds match the error gives the status, and the error's own text
    is the body's ``detail``. Any other error goes on as it is."""
    try:
        yield
    except Exception as exc:
        status = next((code for kinds, code in rules if isinstance(exc, kinds)), None)
        if status is None:
            raise
        raise HTTPException(status_code=status, detail=str(exc)) from None


def csv_response(text: str, filename: str) -> CSVResponse:
    return CSVResponse(text, headers={"content-disposition": f"attachment; filename={filename}"})


STATE: dict[str, Any] = {"response_model": ConsoleState, "response_model_exclude_unset": True}
"""Route arguments for answering the state: keys the session does not report stay absent."""
