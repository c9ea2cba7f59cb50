"""``askhelp run``, ``evaluate`` and ``interventions``: episodes headless, and the help they got as data."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Annotated, Optional

import typer

from app.cli.common import (
    Ray,
    Seed,
    Workers,
    app,
    fail,
    interventions_app,
    on_cluster,
    out_option,
)
from app.cli.options import Given, options_from
from app.experiments.run_command import RunOptions
from app.scenarios.loader import ScenarioError
from app.tools.sealed import SEALED_NOTE

log = logging.getLogger("app.cli")


@app.command()
@options_from(RunOptions, after={"ray": "workers"})
def run(given: Given[RunOptions], ray: Ray = None) -> None:
    """Run episodes headless with a scripted helper (the expert, or the explorer); write CSV and summary."""
    from app.experiments.run_command import run as run_episodes

    try:
        lines = run_episodes(given.over(RunOptions()), cluster=on_cluster(ray))
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    typer.echo("\n".join(lines))


@interventions_app.command("export")
def interventions_export(
    db: Path = typer.Option(..., help="a console or study recording (SQLite)"),
    out: Path = typer.Option(..., help="the interventions folder to write (or add shards to)"),
    session: Optional[str] = typer.Option(None, help="one session id (default: all)"),
) -> None:
    """The operators' help in a recording, as interventions: each ended episode is replayed
    exactly (frames and the agent's proposals re-created) and its helped steps written."""
    from app.console.recording.interventions_export import export_interventions
    from app.console.recording.store import RecordingError

    if not db.is_file():
        fail(f"no recording at {db}")
    try:
        report = export_interventions(db, out, session)
    except (RecordingError, ValueError, OSError) as exc:
        fail(str(exc))
    typer.echo(f"{report.interventions} interventions from {report.helped_episodes} helped episodes "
               f"({report.episodes} ended episodes read) written to {out}")
    for why in report.refused:
        typer.echo(f"not exported: {why}", err=True)


@interventions_app.command("show")
def interventions_show(folder: Path = typer.Argument(..., help="an interventions folder")) -> None:
    """What an interventions folder holds: totals, shards and where the help came from."""
    from app.episode.interventions import InterventionError, describe

    try:
        typer.echo(json.dumps(describe(folder), indent=2))
    except InterventionError as exc:
        fail(str(exc))


@app.command()
def evaluate(
    agent: str = typer.Option("nav", help="agent spec, as for run"),
    gate: str = typer.Option("never", help="gate spec, as for run"),
    splits: str = typer.Option("train,val,transfer", help=f"comma-separated bundled splits ({SEALED_NOTE})"),
    episodes: int = typer.Option(200, min=1),
    seed: Seed = 0,
    workers: Workers = 2,
    ray: Ray = None,
    out: Annotated[Path, out_option("one sub-folder per split, plus table.md")] = Path("runs/evaluate"),
    card: Optional[Path] = typer.Option(None, help="a checkpoint card (.json) to record the table in"),
) -> None:
    """``run`` over several splits with one agent and gate; a Markdown table and, optionally, the card."""
    from app.experiments.run_command import evaluate as evaluate_splits

    try:
        lines = evaluate_splits(agent, gate, splits, episodes, seed, workers, out, card, cluster=on_cluster(ray),
                                note=lambda line: typer.echo(line, err=True))
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    for line in lines:
        typer.echo(line)
