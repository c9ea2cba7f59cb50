"""``askhelp console``: one process with the viser UI, the session loop and the FastAPI app."""

from __future__ import annotations

import logging
import secrets
import socket
from dataclasses import replace
from pathlib import Path

import uvicorn

from app.console.api import create_app
from app.console.context import ConsoleContext
from app.console.session import ConsoleSession, ConsoleSettings, SessionNotRunning, plain_plan
from app.console.settings import ConsoleOptions, default_policies
from app.console.store import SessionStore
from app.console.ui import ConsoleUI
from app.console.web_guard import OriginPolicy, default_hosts, is_loopback
from app.scenarios.bundled import pooled_episodes, scenarios_root, split_path
from app.studies.protocol import StudyError, load_protocol

DEFAULT_SCENARIO = "transfer/stata-fixed.yaml"  # the paper puts its human on the Stata Center episodes
log = logging.getLogger(__name__)
WS_MAX_BYTES = 64 * 1024
"""Largest WebSocket frame uvicorn takes (its default is 16 MiB); operator messages are
a few dozen bytes, and anything past ``MAX_WS_MESSAGE`` is refused anyway."""


def new_session(opts: ConsoleOptions, store: SessionStore) -> ConsoleSession:
    """The session the options ask for: resumed from the recording, a participant's
    session under a study protocol, or a plain run over a scenario."""
    settings = ConsoleSettings(step_rate_hz=opts.step_rate_hz)
    if opts.resume:
        sid = store.latest_unfinished() if opts.resume == "latest" else opts.resume
        if sid is None:
            raise SessionNotRunning(f"{store.path}: no unfinished session to resume")
        return ConsoleSession.resume_from(store, sid, settings=settings)
    if opts.protocol:
        if not opts.participant:
            raise StudyError("--protocol needs --participant")
        proto = load_protocol(opts.protocol)
        return ConsoleSession(proto.plan(opts.participant), store, scenario=str(proto.scenario_path),
                              settings=settings, participant=opts.participant, protocol=proto.name)
    path = opts.scenario or (split_path(opts.split) if opts.split else scenarios_root() / DEFAULT_SCENARIO)
    agent, gate, takeover = default_policies()
    if opts.gate and opts.gate != "default":  # another gate: per-step help unless told otherwise
        gate, takeover = opts.gate, "per-step"
    plan = plain_plan(pooled_episodes(path), opts.episodes, opts.seed, opts.agent or agent, gate,
                      opts.takeover or takeover)
    return ConsoleSession(plan, store, scenario=str(Path(path).resolve()), settings=settings,
                          participant=opts.participant or "")


def build_console(opts: ConsoleOptions) -> tuple[ConsoleSession, ConsoleUI, ConsoleContext]:
    token = opts.token
    if token is None and not is_loopback(opts.host):
        token = secrets.token_urlsafe(16)
    store = SessionStore(opts.db)
    try:
        session = new_session(opts, store)
    except Exception:
        store.close()
        raise
    ui = ConsoleUI(opts.host, opts.viser_port)
    ui.attach(session)
    ctx = ConsoleContext(session, ui.port, token, on_new_session=ui.attach,
                         hosts=tuple(default_hosts(opts.host, opts.allow_host)),
                         origins=OriginPolicy(opts.allow_origin))
    return session, ui, ctx


def study_session_factory(opts: ConsoleOptions, store: SessionStore):
    """How the coordinator starts a participant's session under a protocol."""

    def make(protocol: Path, participant: str) -> ConsoleSession:
        return new_session(replace(opts, resume=None, protocol=protocol, participant=participant), store)

    return make


def serve(opts: ConsoleOptions) -> None:
    session, ui, ctx = build_console(opts)
    app = create_app(ctx, study_session_factory(opts, session.store), opts.studies)
    shown = opts.host if opts.host not in ("0.0.0.0", "::") else socket.gethostname()
    url = f"http://{shown}:{opts.port}/" + (f"?token={ctx.token}" if ctx.token else "")
    # The start-up lines are INFO records: on stdout at the default level, and in the log file.
    log.info("askhelp console: open %s", url)
    st = session.state()
    what = f"participant {session.participant}, protocol {session.protocol}, " if session.protocol else ""
    log.info("  %sagent %s, gate %s, %d episode(s), session %s, recording to %s", what, st["agent"], st["gate"],
             len(session.plan), session.session_id, opts.db)
    if session.interrupted:
        log.info("  resumed: interrupted attempt(s) %s marked; their episodes are played again", session.interrupted)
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
        ctx.session.close()
        ui.stop()
        ctx.session.store.close()
