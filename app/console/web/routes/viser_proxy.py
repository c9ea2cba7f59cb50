"""``/viser``: the viser client's WebSocket, through the console's own origin.

The page's viser client connects here (``ws://`` or ``wss://`` as the page itself was
loaded, so the page works behind an HTTPS reverse proxy), and this route applies the
console's rules before anything is forwarded: the ``Host`` middleware, the page's
``Origin``, and the viewer's right (a token or the session cookie where one is
needed). Only then does it open its own connection to the viser server on
127.0.0.1, showing the secret that server lets in (:mod:`app.console.web.viser_page`) and the
operator the page is (its ``?operator=``, so viser shows that operator's robot), and copy
messages both ways, unchanged, until either side closes.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging

from fastapi import APIRouter, WebSocket
from starlette.websockets import WebSocketDisconnect
from websockets.asyncio.client import ClientConnection, connect
from websockets.exceptions import ConnectionClosed, InvalidHandshake
from websockets.typing import Subprotocol

from app.console.web.access import Access
from app.console.web.auth import Right
from app.console.web.context import ConsoleContext
from app.console.web.viser_page import OPERATOR_HEADER, PROXY_HEADER, VISER_HOST
from app.fleets.operator_names import BadOperatorName, check_operator

log = logging.getLogger(__name__)
UPSTREAM_OPEN_S = 10.0


def viser_router(ctx: ConsoleContext, access: Access) -> APIRouter:
    r = APIRouter()

    @r.websocket("/viser")
    async def viser_socket(socket: WebSocket) -> None:
        """viser's messages to and from the page; refused (HTTP 403 at the handshake) to a
        page of another origin and, where tokens are needed, to a request without one."""
        right = access.of_socket(socket)
        if right is None or right < Right.VIEW:
            await socket.close(code=1008)
            return
        try:
            operator = check_operator(socket.query_params.get("operator"))
        except BadOperatorName:
            await socket.close(code=1008)
            return
        offered = [p.strip() for p in socket.headers.get("sec-websocket-protocol", "").split(",") if p.strip()]
        try:
            upstream = await connect(f"ws://{VISER_HOST}:{ctx.viser_port}", subprotocols=[Subprotocol(p) for p in offered],
                                     additional_headers={PROXY_HEADER: ctx.viser_secret, OPERATOR_HEADER: operator}, compression=None,
                                     max_size=None, open_timeout=UPSTREAM_OPEN_S, ping_interval=None,
                                     proxy=None)
        except (OSError, InvalidHandshake, TimeoutError) as exc:
            log.warning("viser proxy: the viser server did not answer (%s)", type(exc).__name__)
            await socket.close(code=1011)
            return
        try:
            await socket.accept(subprotocol=upstream.subprotocol)
            await _relay(socket, upstream)
        finally:
            await upstream.close()

    return r


async def _relay(socket: WebSocket, upstream: ClientConnection) -> None:
    """Copy messages both ways until one side closes; then the other is closed too."""

    async def down() -> None:
        async for message in upstream:
            if isinstance(message, bytes):
                await socket.send_bytes(message)
            else:
                await socket.send_text(message)

    async def up() -> None:
        while True:
            message = await socket.receive()
            if message["type"] == "websocket.disconnect":
                return
            data = message.get("bytes")
            await upstream.send(data if data is not None else message.get("text", ""))

    tasks = [asyncio.create_task(down()), asyncio.create_task(up())]
    try:
        await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
    finally:
        for task in tasks:
            task.cancel()
        for task in tasks:
            # The page went away, viser closed, or a send hit a socket that just closed.
            with contextlib.suppress(asyncio.CancelledError, ConnectionClosed, WebSocketDisconnect, RuntimeError):
                await task
        with contextlib.suppress(RuntimeError):
            await socket.close()
