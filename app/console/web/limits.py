"""How much a client may send the console, and how fast.

- **Sizes.** A request body is at most :data:`MAX_BODY_BYTES` (the largest the API takes
  is a few dozen bytes), a questionnaire page's at most :data:`QUESTIONNAIRE_BODY_BYTES`
  (the most its schema allows: 60 answers of 2,000 characters, each escaped by JSON); a
  longer one is answered 413 before any route reads it. A
  WebSocket message to ``/ws`` is at most :data:`MAX_WS_MESSAGE` characters (longer
  ones get an error reply), and uvicorn closes any WebSocket (``/ws`` and ``/viser``)
  whose frame passes :data:`WS_MAX_BYTES` (close code 1009) before buffering it.
- **Pace.** An operator's inputs (actions, hand-backs, moving to another robot) are
  taken at most :data:`INPUTS_PER_S` a second after a burst of :data:`INPUT_BURST`: a
  person presses a key a few times a second (a held key repeats every 250 ms), so only a
  script goes faster, and it is slowed, not refused: its next input waits its turn (on
  a WebSocket the server reads no further meanwhile, so the sender's own socket backs
  up). Nothing a client sends can make the recording grow faster than that.
"""

from __future__ import annotations

import json
import time
from collections import OrderedDict

from starlette.types import ASGIApp, Message, Receive, Scope, Send

MAX_BODY_BYTES = 16 * 1024
QUESTIONNAIRE_BODY_BYTES = 2 * 1024 * 1024
LARGER_BODIES = {"/api/questionnaire": QUESTIONNAIRE_BODY_BYTES}
"""The routes that take more than :data:`MAX_BODY_BYTES`, and how much."""
MAX_WS_MESSAGE = 4096
WS_MAX_BYTES = 64 * 1024
"""Largest WebSocket frame uvicorn takes (its default is 16 MiB); an operator's messages
are a few dozen bytes, and viser's client sends camera updates of a few hundred."""
INPUTS_PER_S = 20.0
INPUT_BURST = 20
MAX_WAIT_S = 5.0
"""A REST input that would wait longer than this for its turn is answered at once
(429): a request is not held open without end."""
_CLIENTS = 256
"""REST clients whose pace is kept (the least recent are forgotten)."""


class Pace:
    """A token bucket: ``burst`` inputs at once, then ``per_s`` a second."""

    def __init__(self, per_s: float = INPUTS_PER_S, burst: int = INPUT_BURST) -> None:
        self.per_s, self.burst = per_s, burst
        self._tokens = float(burst)
        self._at = time.monotonic()

    def delay(self) -> float:
        """Take the next input's turn: how many seconds it must wait for it (0: at once)."""
        now = time.monotonic()
        self._tokens = min(float(self.burst), self._tokens + (now - self._at) * self.per_s) - 1.0
        self._at = now
        return 0.0 if self._tokens >= 0 else -self._tokens / self.per_s

    def give_back(self) -> None:
        """An input that did not wait for its turn after all (refused) leaves it."""
        self._tokens = min(float(self.burst), self._tokens + 1.0)


class Paces:
    """One :class:`Pace` per client address, for the REST inputs."""

    def __init__(self, per_s: float = INPUTS_PER_S, burst: int = INPUT_BURST) -> None:
        self.per_s, self.burst = per_s, burst
        self._paces: OrderedDict[str, Pace] = OrderedDict()

    def of(self, client: str) -> Pace:
        pace = self._paces.pop(client, None) or Pace(self.per_s, self.burst)
        self._paces[client] = pace
        while len(self._paces) > _CLIENTS:
            self._paces.popitem(last=False)
        return pace


class BodyLimit:
    """ASGI middleware: refuse (413) a request whose body passes ``limit`` bytes, by its
    ``content-length`` or, sent in chunks, as soon as it does; the body is read here, so
    no route ever holds more than ``limit`` bytes of it."""

    def __init__(self, app: ASGIApp, limit: int = MAX_BODY_BYTES, larger: dict[str, int] | None = None) -> None:
        self.app, self.default_limit = app, limit
        self.larger = LARGER_BODIES if larger is None else larger

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self.larger.get(scope.get("path", ""), self.default_limit)
        length = dict(scope.get("headers") or []).get(b"content-length")
        try:
            too_long = length is not None and int(length) > limit
        except ValueError:
            too_long = False  # the server itself refuses a malformed length
        if too_long:
            await self._refuse(send, limit)
            return
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > limit:
                await self._refuse(send, limit)
                return
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)

    async def _refuse(self, send: Send, limit: int) -> None:
        text = json.dumps({"detail": f"the request body is larger than {limit} bytes"}).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(text)).encode()),
                                (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": text})
