"""``askhelp console``: one process with the viser UI, the session loop and the FastAPI app."""

from __future__ import annotations

import ipaddress
import secrets
import socket
from dataclasses import dataclass
from pathlib import Path

import uvicorn

from app.console.api import ConsoleContext, create_app
from app.console.session import ConsoleSession, ConsoleSettings
from app.console.store import SessionStore
from app.console.ui import ConsoleUI
from app.scenarios.bundled import pooled_episodes, scenarios_root, split_path

DEFAULT_SCENARIO = "transfer/stata-fixed.yaml"  # the paper puts its human on the Stata Center episodes


@dataclass
class ConsoleOptions:
    scenario: Path | None = None
    split: str | None = None
    agent: str | None = None
    gate: str | None = None
    host: str = "127.0.0.1"
    port: int = 8000
    viser_port: int = 8080
    db: Path = Path("runs/console.db")
    episodes: int | None = None
    seed: int = 0
    step_rate_hz: float = 4.0
    token: str | None = None


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def default_policies() -> tuple[str, str]:
    """The shipped nav policy and learned gate when their checkpoints exist; otherwise the
    expert drives and a random gate asks, so the console works before any training."""
    from policies.gate.checkpoint import default_gate_path
    from policies.nav.checkpoint import DEFAULT_CHECKPOINT

    agent = "nav" if DEFAULT_CHECKPOINT.exists() else "expert"
    gate = "learned" if (agent == "nav" and default_gate_path(0.5).exists()) else "random:0.3"
    return agent, gate


def build_console(opts: ConsoleOptions) -> tuple[ConsoleSession, ConsoleUI, ConsoleContext]:
    path = opts.scenario or (split_path(opts.split) if opts.split else scenarios_root() / DEFAULT_SCENARIO)
    episodes = pooled_episodes(path)
    agent, gate = default_policies()
    agent, gate = opts.agent or agent, opts.gate or gate
    token = opts.token
    if token is None and not is_loopback(opts.host):
        token = secrets.token_urlsafe(16)
    store = SessionStore(opts.db)
    session = ConsoleSession(episodes, agent, gate, store, n_episodes=opts.episodes, seed=opts.seed,
                             settings=ConsoleSettings(step_rate_hz=opts.step_rate_hz), scenario_label=str(path))
    ui = ConsoleUI(opts.host, opts.viser_port)
    ui.attach(session)
    ctx = ConsoleContext(session, ui.port, token)
    return session, ui, ctx


def serve(opts: ConsoleOptions) -> None:
    session, ui, ctx = build_console(opts)
    app = create_app(ctx)
    shown = opts.host if opts.host not in ("0.0.0.0", "::") else socket.gethostname()
    url = f"http://{shown}:{opts.port}/" + (f"?token={ctx.token}" if ctx.token else "")
    print(f"askhelp console: open {url}", flush=True)
    print(f"  agent {session.agent_spec}, gate {session.gate_spec}, {len(session.plan)} episode(s), "
          f"recording to {opts.db}", flush=True)
    if ctx.token:
        print(f"  driving token: {ctx.token} (pages without it can watch but not drive)", flush=True)
    try:
        uvicorn.run(app, host=opts.host, port=opts.port, log_level="warning")
    finally:
        session.close()
        ui.stop()
        session.store.close()
