"""``askhelp console``: one process with the viser UI, the operator desk with its robot, and the FastAPI app.

Only the FastAPI app listens where ``--host`` says; viser listens on 127.0.0.1 and is
reached through the app's ``/viser``. The tokens are shown once, on the terminal, and
never logged: the log lines (on the terminal and in ``<db>.log``, which is copied and
archived with the recording) show them as ``…``.
"""

from __future__ import annotations

import logging
import socket
import sys
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import uvicorn

from app.console.desk.desk import OperatorDesk
from app.console.desk.session import Fleet, new_fleet
from app.console.recording.store import SessionStore
from app.console.settings import ConsoleOptions
from app.console.web.api import create_app
from app.console.web.auth import MASK, KeepOutOfLogs, Secrets
from app.console.web.context import ConsoleContext
from app.console.web.guard import OriginPolicy, default_hosts
from app.console.web.limits import WS_MAX_BYTES
from app.console.web.viser_page import ConsoleUI
from app.tools.loopback import is_loopback

log = logging.getLogger(__name__)


def build_console(opts: ConsoleOptions) -> tuple[OperatorDesk, ConsoleUI, ConsoleContext]:
    """The console: the robots the options ask for (one by default), each playing its
    session, at the operator's desk, and the viser page that shows them."""
    keys = Secrets.for_console(opts.token, opts.viewer_token, is_loopback(opts.host))
    store = SessionStore(opts.db)
    try:
        fleet = new_fleet(opts, store)
        desk = OperatorDesk(fleet.robots, fleet.queue_order, fleet.operators)
    except Exception:
        store.close()
        raise
    try:
        ui = ConsoleUI(opts.viser_port)
    except Exception:
        desk.close()
        store.close()
        raise
    keep_out_of_logs(keys.words() + (ui.secret,))
    ui.attach(desk)
    ctx = ConsoleContext(desk, store, ui.port, keys, ui.secret, hosts=tuple(default_hosts(opts.host, opts.allow_host)),
                         origins=OriginPolicy(opts.allow_origin))
    return desk, ui, ctx


def keep_out_of_logs(words: tuple[str, ...]) -> None:
    """Every handler of the process's logging (the terminal's and ``<db>.log``) masks these
    secrets (the tokens, the cookies made of them, viser's), whoever logs them."""
    for handler in logging.getLogger().handlers:
        handler.addFilter(KeepOutOfLogs(words))


def show_on_terminal(line: str) -> None:
    """A line for the operator's eyes only: written to the terminal, not logged."""
    print(line, file=sys.stdout, flush=True)


def study_session_factory(opts: ConsoleOptions, store: SessionStore) -> Callable[[Path, str], Fleet]:
    """How the coordinator starts a participant's session under a protocol: as many
    robots as the protocol names, each with its own session."""

    def make(protocol: Path, participant: str) -> Fleet:
        return new_fleet(replace(opts, resume=None, robots=None, queue=None, protocol=protocol,
                                 participant=participant), store)

    return make


GIL_SWITCH_S = 0.001
"""How long a thread may hold the interpreter before a waiting one gets it (Python's
default is 5 ms). A frame crosses two of the console's threads on its way to the page
(viser's, then the app's ``/viser`` proxy), each of which may wait for a robot's thread
running its policy or gate; a shorter interval keeps those waits short."""


def serve(opts: ConsoleOptions) -> None:
    sys.setswitchinterval(GIL_SWITCH_S)
    desk, ui, ctx = build_console(opts)
    robots = desk.robots
    robot = robots[0]
    app = create_app(ctx, study_session_factory(opts, ctx.store), opts.studies)
    shown = opts.host if opts.host not in ("0.0.0.0", "::") else socket.gethostname()
    url = f"http://{shown}:{opts.port}/"
    keys = ctx.secrets
    # The start-up lines are INFO records: on stdout at the default level, and in the log
    # file, with the token masked; the links with the tokens go to the terminal alone.
    log.info("askhelp console: open %s", url + (f"?token={MASK}" if keys.needed else ""))
    if keys.needed:
        show_on_terminal(f"  driving link (read and drive; shown here only, never logged): {url}?token={keys.drive}")
        show_on_terminal(f"  viewer link (watch and read only): {url}?token={keys.view}")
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
    log.info("  coordinator view: %scoordinator%s", url, f" (with either link's ?token={MASK})" if keys.needed else "")
    try:
        # ws_per_message_deflate=False: the frames are JPEG/PNG, which deflate cannot shrink,
        # and compressing each on the /viser proxy's thread cost the page more than the hop
        # itself (docs/performance.md); viser's own server does not compress either.
        # log_config=None: uvicorn's own records (a failing request's traceback among them)
        # go through askhelp's handlers, so they reach the console's log file too.
        uvicorn.run(app, host=opts.host, port=opts.port, log_config=None,
                    log_level="debug" if log.isEnabledFor(logging.DEBUG) else "warning", ws_max_size=WS_MAX_BYTES,
                    ws_per_message_deflate=False)
    finally:
        desk.close()
        ui.stop()
        ctx.store.close()
