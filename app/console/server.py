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
from app.console.robot import Robot
from app.console.session import new_robot
from app.console.settings import ConsoleOptions
from app.console.store import SessionStore
from app.console.ui import ConsoleUI
from app.console.web_guard import OriginPolicy, default_hosts, is_loopback

log = logging.getLogger(__name__)
WS_MAX_BYTES = 64 * 1024
"""Largest WebSocket frame uvicorn takes (its default is 16 MiB); operator messages are
a few dozen bytes, and anything past ``MAX_WS_MESSAGE`` is refused anyway."""


def build_console(opts: ConsoleOptions) -> tuple[OperatorDesk, ConsoleUI, ConsoleContext]:
    """The console as a fleet of one: the session the options ask for, played by one
    robot at the operator's desk, and the viser page that shows it."""
    token = opts.token
    if token is None and not is_loopback(opts.host):
        token = secrets.token_urlsafe(16)
    store = SessionStore(opts.db)
    try:
        desk = OperatorDesk([new_robot(opts, store)])
    except Exception:
        store.close()
        raise
    ui = ConsoleUI(opts.host, opts.viser_port)
    ui.attach(desk)
    ctx = ConsoleContext(desk, store, ui.port, token, hosts=tuple(default_hosts(opts.host, opts.allow_host)),
                         origins=OriginPolicy(opts.allow_origin))
    return desk, ui, ctx


def study_session_factory(opts: ConsoleOptions, store: SessionStore) -> Callable[[Path, str], Robot]:
    """How the coordinator starts a participant's session under a protocol."""

    def make(protocol: Path, participant: str) -> Robot:
        return new_robot(replace(opts, resume=None, protocol=protocol, participant=participant), store)

    return make


def serve(opts: ConsoleOptions) -> None:
    desk, ui, ctx = build_console(opts)
    robot = desk.robot
    app = create_app(ctx, study_session_factory(opts, ctx.store), opts.studies)
    shown = opts.host if opts.host not in ("0.0.0.0", "::") else socket.gethostname()
    url = f"http://{shown}:{opts.port}/" + (f"?token={ctx.token}" if ctx.token else "")
    # The start-up lines are INFO records: on stdout at the default level, and in the log file.
    log.info("askhelp console: open %s", url)
    st = robot.state()
    what = f"participant {robot.participant}, protocol {robot.protocol}, " if robot.protocol else ""
    log.info("  %sagent %s, gate %s, %d episode(s), session %s, recording to %s", what, st["agent"], st["gate"],
             len(robot.plan), robot.session_id, opts.db)
    if robot.interrupted:
        log.info("  resumed: interrupted attempt(s) %s marked; their episodes are played again", robot.interrupted)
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
