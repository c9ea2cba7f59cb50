"""``askhelp console``: one process with the viser UI, the operator desk with its robot, and the FastAPI app."""

from __future__ import annotations

import logging
import secrets
import socket
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import uvicorn

from app.console.api import create_app
from app.console.context import ConsoleContext
from app.console.desk import OperatorDesk
from app.console.session import Fleet, new_fleet
from app.console.settings import ConsoleOptions
from app.console.store import SessionStore
from app.console.ui import ConsoleUI
from app.console.web_guard import OriginPolicy, default_hosts
from app.net import is_loopback

log = logging.getLogger(__name__)
WS_MAX_BYTES = 64 * 1024
"""Largest WebSocket frame uvicorn takes (its default is 16 MiB); operator messages are
a few dozen bytes, and anything past ``MAX_WS_MESSAGE`` is refused anyway."""


def build_console(opts: ConsoleOptions) -> tuple[OperatorDesk, ConsoleUI, ConsoleContext]:
    """The console: the robots the options ask for (one by default), each playing its
    session, at the operator's desk, and the viser page that shows them."""
    token = opts.token
    if token is None and not is_loopback(opts.host):
        token = secrets.token_urlsafe(16)
    store = SessionStore(opts.db)
    try:
        fleet = new_fleet(opts, store)
        desk = OperatorDesk(fleet.robots, fleet.queue_order)
    except Exception:
        store.close()
        raise
    ui = ConsoleUI(opts.host, opts.viser_port)
    ui.attach(desk)
    ctx = ConsoleContext(desk, store, ui.port, token, hosts=tuple(default_hosts(opts.host, opts.allow_host)),
                         origins=OriginPolicy(opts.allow_origin))
    return desk, ui, ctx


def study_session_factory(opts: ConsoleOptions, store: SessionStore) -> Callable[[Path, str], Fleet]:
    """How the coordinator starts a participant's session under a protocol: as many
    robots as the protocol names, each with its own session."""

    def make(protocol: Path, participant: str) -> Fleet:
        return new_fleet(replace(opts, resume=None, robots=None, queue=None, protocol=protocol,
                                 participant=participant), store)

    return make


def serve(opts: ConsoleOptions) -> None:
    desk, ui, ctx = build_console(opts)
    robots = desk.robots
    robot = robots[0]
    app = create_app(ctx, study_session_factory(opts, ctx.store), opts.studies)
    shown = opts.host if opts.host not in ("0.0.0.0", "::") else socket.gethostname()
    url = f"http://{shown}:{opts.port}/" + (f"?token={ctx.token}" if ctx.token else "")
    # The start-up lines are INFO records: on stdout at the default level, and in the log file.
    log.info("askhelp console: open %s", url)
    st = robot.state()
    what = f"participant {robot.participant}, protocol {robot.protocol}, " if robot.protocol else ""
    log.info("  %sagent %s, gate %s, %d episode(s), session %s, recording to %s", what, st["agent"], st["gate"],
             sum(len(r.plan) for r in robots), ", ".join(r.session_id for r in robots), opts.db)
    if len(robots) > 1:
        log.info("  %d robots, one operator: %s", len(robots),
                 "; ".join(f"robot {r.number}: {len(r.plan)} episode(s)" for r in robots))
    for r in robots:
        if r.interrupted:
            log.info("  resumed: interrupted attempt(s) %s of session %s marked; their episodes are played again",
                     r.interrupted, r.session_id)
    if ctx.token:
        log.info("  driving token: %s (pages without it can watch but not drive)", ctx.token)
    log.info("  coordinator view: http://%s:%d/coordinator%s", shown, opts.port,
             f"?token={ctx.token}" if ctx.token else "")
    try:
        # log_config=None: uvicorn's own records (a failing request's traceback among them)
        # go through askhelp's handlers, so they reach the console's log file too.
        uvicorn.run(app, host=opts.host, port=opts.port, log_config=None,
                    log_level="debug" if log.isEnabledFor(logging.DEBUG) else "warning", ws_max_size=WS_MAX_BYTES)
    finally:
        desk.close()
        ui.stop()
        ctx.store.close()
