"""``/ws``: the operator's page's WebSocket. The state is pushed on change; the page's
messages (:mod:`app.console.web.ws_messages`) come in, each parsed once here and answered.

A handshake from a page of another origin, or (where tokens are needed) without one,
is refused (HTTP 403) before anything is sent or received. A viewer's socket gets the
state and ``may_drive: false``; only the driving right's may send input, at an
operator's pace (:mod:`app.console.web.limits`).
"""

from __future__ import annotations

import asyncio
import json
import time

from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from app.console.desk.desk import NobodyWaiting, NoSuchRobot, RobotTaken
from app.console.desk.seats import OperatorNotAllowed
from app.console.robot.help_request import NotInHelpMode, StaleInput
from app.console.web.access import WATCH_ONLY, Access
from app.console.web.auth import Right
from app.console.web.context import ConsoleContext
from app.console.web.limits import MAX_WS_MESSAGE, Pace
from app.console.web.models import receipt_once_recorded
from app.console.web.ws_messages import ActionMessage, BadMessage, HandBackMessage, TakeMessage, parse_message
from app.fleets.operator_names import BadOperatorName, check_operator

PUSH_POLL_S = 0.02
REFUSED_OPERATOR = 4403
"""The close code of a page whose operator name is malformed or not one the protocol lists."""
PUSH_AT_LEAST_S = 0.5
TILES_EVERY_S = 0.2
"""How often at most a change of only other robots' tiles is pushed (their frames go by viser)."""


def socket_router(ctx: ConsoleContext, access: Access) -> APIRouter:
    r = APIRouter()

    @r.websocket("/ws")
    async def ws(socket: WebSocket) -> None:
        """State pushed on change; operator input in (``{"type": "action", "action": ...,
        "frame": N}``, ``{"type": "hand_back"}``, ``{"type": "take", "robot": N}``)."""
        right = access.of_socket(socket)
        if right is None or right < Right.VIEW:
            await socket.close(code=1008)
            return
        await socket.accept()
        may_drive = right >= Right.DRIVE
        try:
            operator = check_operator(socket.query_params.get("operator"))
            if may_drive:
                ctx.desk.operator_joined(operator)
        except (BadOperatorName, OperatorNotAllowed) as exc:
            # Said on the socket, then closed: the page shows why and does not try again.
            await socket.send_text(json.dumps({"type": "refused", "detail": str(exc)}))
            await socket.close(code=REFUSED_OPERATOR)
            return
        pusher = asyncio.create_task(_push(ctx, socket, may_drive, operator))
        pace = Pace()
        try:
            while True:
                frame = await socket.receive()
                if frame["type"] == "websocket.disconnect":
                    break
                delay = pace.delay()
                if delay > 0:  # faster than a person presses: this sender waits, no one else
                    await asyncio.sleep(delay)
                await socket.send_text(json.dumps(await _answer(ctx, frame.get("text"), may_drive, operator)))
        except (WebSocketDisconnect, RuntimeError):
            pass  # the page went away (a RuntimeError is a send on a socket that just closed)
        finally:
            pusher.cancel()
            if may_drive:
                ctx.desk.operator_left(operator)

    return r


async def _push(ctx: ConsoleContext, socket: WebSocket, may_drive: bool, operator: str) -> None:
    """The desk's state whenever it changed (and twice a second regardless). Built in a
    worker thread: a robot busy beginning its next episode holds its lock for a while,
    and the operator's input must not wait behind that.

    A change of the operator's own robot (its frame, its mode, who they are on, the queue)
    goes out at once; one that only moves another robot's tile waits up to
    :data:`TILES_EVERY_S`: in a fleet the other robots change the state many times a
    second, and every push is work for the page's thread, which also shows the frame the
    operator is waiting for."""
    last, last_key = None, None
    seen, built, sent, pending = -1, 0.0, 0.0, False
    while True:
        now = time.monotonic()
        due = pending and now - sent >= TILES_EVERY_S  # a held-back change of the tiles is due now
        if ctx.desk.version == seen and not due and now - built < PUSH_AT_LEAST_S:
            await asyncio.sleep(PUSH_POLL_S)
            continue
        seen, built = ctx.desk.version, now
        st = await asyncio.to_thread(ctx.desk.state, operator)
        st["may_drive"] = may_drive
        key = tuple(st.get(k) if not isinstance(st.get(k), list | dict) else json.dumps(st.get(k))
                    for k in _OWN_FIELDS)
        pending = key == last_key and time.monotonic() - sent < TILES_EVERY_S
        if pending:  # only other robots' tiles changed, and the last push was just now
            await asyncio.sleep(PUSH_POLL_S)
            continue
        text = json.dumps(st)
        if text != last:
            # The server's clock rides along, outside the comparison: the page counts a
            # robot's waiting time from ``waiting_since`` with it.
            await socket.send_text(f'{text[:-1]}, "sent_at": {time.time():.3f}}}')
            last, last_key, sent = text, key, time.monotonic()
        await asyncio.sleep(PUSH_POLL_S)


_OWN_FIELDS = ("robot", "session_id", "status", "pause_reason", "mode", "help_requested", "frame_seq", "steps",
               "episode_number", "takeover", "last_episode", "error", "driven", "queue", "questionnaire",
               "operators", "operator_names", "step_rate_hz", "fleet_status", "operator_aids", "calibration")
"""The state's fields about the operator's own robot and their desk: a change in any is sent at once."""


async def _answer(ctx: ConsoleContext, raw: str | None, may_drive: bool, operator: str) -> dict:
    """The reply to one message of the page."""
    if raw is None:
        return {"type": "error", "detail": "send JSON text, not binary"}
    if len(raw) > MAX_WS_MESSAGE:
        return {"type": "error", "detail": "message too large"}
    try:
        msg = parse_message(raw)
    except BadMessage as exc:
        return {"type": "error", "detail": str(exc)}
    if not may_drive:
        return {"type": "error", "detail": WATCH_ONLY}
    if isinstance(msg, TakeMessage):
        try:
            taken = ctx.desk.take(msg.robot, operator)
        except (NoSuchRobot, NobodyWaiting, RobotTaken) as exc:
            return {"type": "ignored", "detail": str(exc)}
        return {"type": "taken", "robot": taken.number}
    if isinstance(msg, HandBackMessage):
        why = ctx.desk.hand_back(operator)
        return {"type": "handed_back"} if why is None else {"type": "ignored", "detail": why}
    assert isinstance(msg, ActionMessage)
    try:
        ticket = ctx.desk.submit_action(msg.action, frame=msg.frame, robot=msg.robot, operator=operator)
    except NotInHelpMode as exc:
        return {"type": "ignored", "detail": str(exc)}
    except StaleInput as exc:
        return {"type": "stale", "detail": str(exc), "frame": exc.frame, "robot": exc.robot}
    return {"type": "ack", **(await receipt_once_recorded(ticket)).model_dump()}
