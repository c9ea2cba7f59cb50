"""``askhelp console`` and what its recording gives back: ``export``, ``operator-model``, ``replay``."""

from __future__ import annotations

import json
import logging
import sys
from pathlib import Path
from typing import Optional

import typer

from app.cli.common import (
    app,
    fail,
    on_cluster,
)
from app.cli.options import Given, options_from
from app.console.settings import ConsoleOptions
from app.scenarios.loader import ScenarioError
from app.tools.logs import log_file_beside, setup_logging

log = logging.getLogger("app.cli")


@app.command()
@options_from(ConsoleOptions, flags={"step_rate_hz": "--step-rate"})
def console(given: Given[ConsoleOptions]) -> None:
    """The operator console: watch the robot, drive it when it asks for help. It logs to
    stdout and to a file beside the recording (runs/console.db: runs/console.log)."""
    from app.console.recording.store import RecordingError
    from app.console.robot.session_state import SessionNotRunning
    from app.console.web.server import serve

    opts = given.over(ConsoleOptions())
    if opts.scenario is not None and opts.split is not None:
        fail("give at most one of --scenario and --split")
    if opts.resume and (opts.scenario or opts.split or opts.protocol or opts.robots):
        fail("--resume continues a recorded session: it takes no --scenario, --split, --protocol or --robots")
    if opts.protocol and (opts.robots or opts.queue):
        fail("--protocol sets how many robots a participant looks after and their queue order (its robots: and "
              "queue:): it takes no --robots or --queue")
    from app.fleets.allocation import ALLOCATIONS

    if opts.queue not in (None, *ALLOCATIONS):
        fail(f"--queue must be one of {', '.join(ALLOCATIONS)}, got {opts.queue!r}")
    from app.console.settings import ROBOT_PROCESSES

    if opts.robot_processes not in ROBOT_PROCESSES:
        fail(f"--robot-processes must be one of {', '.join(ROBOT_PROCESSES)}, got {opts.robot_processes!r}")
    if opts.ray is not None and opts.robot_processes == "off":
        fail("--ray puts every robot in a Ray actor: it takes no --robot-processes off")
    try:
        setup_logging(stream=sys.stdout, log_file=log_file_beside(opts.db))
        with on_cluster(opts.ray):
            serve(opts)
    except (ScenarioError, ValueError, OSError, SessionNotRunning, RecordingError) as exc:
        fail(str(exc))


@app.command()
def export(
    db: Path = typer.Option(..., help="the console's SQLite recording"),
    out: Path = typer.Option(..., help="CSV to write"),
    session: Optional[str] = typer.Option(None, help="one session id (default: all)"),
    participant: Optional[str] = typer.Option(None, help="only this participant's sessions"),
    study: Optional[str] = typer.Option(None, help="only sessions under this protocol name"),
    steps: bool = typer.Option(False, "--steps", help="one row per step instead of per episode"),
    requests: bool = typer.Option(False, "--requests", help="one row per help request (its wait, response and "
                                                            "takeover) instead of per episode"),
    questionnaires: bool = typer.Option(False, "--questionnaires", help="one row per questionnaire answer and one "
                                                                        "per score (raw and weighted TLX, SUS) "
                                                                        "instead of per episode"),
) -> None:
    """Write the per-episode (or per-step, per-help-request or per-questionnaire-answer)
    CSV of a console recording; the per-episode one is the same file the page downloads.
    The recording is opened read-only, so a live console can keep writing and a copied or
    archived file is left as it is."""
    from app.console.questionnaires.records import export_questionnaires
    from app.console.recording.store import RecordingError, export_csv

    if steps + requests + questionnaires > 1:
        fail("give at most one of --steps, --requests and --questionnaires")
    try:
        if questionnaires:
            n = export_questionnaires(str(db), str(out), session, participant, study)
        else:
            n = export_csv(db, out, session, participant, study, per_step=steps, per_request=requests)
    except (FileNotFoundError, ValueError, RecordingError) as exc:
        fail(str(exc), code=1)
    what = "step" if steps else "help request" if requests else "questionnaire" if questionnaires else "episode"
    typer.echo(f"wrote {out} ({n} {what} row(s))")


@app.command("operator-model")
def operator_model(
    db: Path = typer.Option(..., help="a console recording with an operator's help in it"),
    session: Optional[str] = typer.Option(None, help="one session id (default: all)"),
    participant: Optional[str] = typer.Option(None, help="only this participant's sessions"),
    study: Optional[str] = typer.Option(None, help="only sessions under this protocol name"),
) -> None:
    """Fit the operator-time model (T_switch per handover, T_action per helper action) to
    a real operator's recording, and print it beside the defaults."""
    from app.console.recording.operator_model import fit_operator_model
    from app.console.recording.store import RecordingError

    try:
        fit = fit_operator_model(db, session, participant, study)
    except (ValueError, RecordingError) as exc:
        fail(str(exc), code=1)
    typer.echo(json.dumps(fit.summary(), indent=2))


@app.command()
def replay(
    db: Path = typer.Option(..., help="the console's SQLite recording"),
    session: str = typer.Option(..., help="session id (askhelp export lists them in its CSV)"),
    episode: int = typer.Option(..., min=0, help="the episode's position in the session (episode_index)"),
    attempt: Optional[int] = typer.Option(None, min=1, help="which attempt (default: the latest)"),
    out: Optional[Path] = typer.Option(None, help="folder for map.png, frame-NNNN.jpg and replay.json"),
    every: int = typer.Option(1, min=1, help="write every Nth frame"),
) -> None:
    """Play a recorded episode back: re-simulate its actions, check the trajectory matches
    the recording exactly, and (with --out) re-render its frames and its map."""
    from app.console.recording.replay import ReplayError, load_replay, write_replay
    from app.console.recording.store import RecordingError, SessionStore

    try:
        store = SessionStore(db, readonly=True)
    except RecordingError as exc:
        fail(str(exc), code=1)
    try:
        rep = load_replay(store, session, episode, attempt)
    except ReplayError as exc:
        fail(str(exc))
    finally:
        store.close()
    s = rep.summary()
    typer.echo(f"{rep.episode.episode_id} (session {session}, episode {episode}, attempt {rep.attempt}): "
               f"{s['steps']} steps, {s['human_steps']} by the operator, help asked at {len(s['help_steps'])} step(s)")
    if out:
        files = write_replay(rep, out, every)
        typer.echo(f"wrote {len(files)} file(s) to {out}")
    if not rep.matches:
        fail("the re-simulated trajectory differs from the recording", code=1)
    typer.echo("trajectory reproduced exactly")
