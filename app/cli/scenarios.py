"""``askhelp scenarios`` and ``askhelp study``: scene files and study protocols, checked and made."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Optional

import typer

from app.cli.common import (
    fail,
    scenarios_app,
    study_app,
)
from app.scenarios.loader import ScenarioError
from app.sim.config import SimConfig

log = logging.getLogger("app.cli")


@scenarios_app.command("validate")
def scenarios_validate(
    path: Path = typer.Argument(..., help="a scenario file or a folder of them"),
    agent_radius: float = typer.Option(SimConfig.agent_radius_m, help="agent radius used for navigability"),
) -> None:
    """Check files: format, fields, navigable starts and goals, reachability."""
    from app.scenarios.validate import validate_path

    nav = {**SimConfig().navigability(), "agent_radius": agent_radius}
    problems, n_files, n_episodes = validate_path(path, **nav)
    if problems:
        for p in problems:
            typer.secho(p, fg=typer.colors.RED, err=True)
        fail(f"{len(problems)} problem(s) in {path}", code=1)
    typer.echo(f"ok: {n_files} file(s), {n_episodes} episode(s)")


@study_app.command("validate")
def study_validate(
    path: Path = typer.Argument(..., help="a study protocol file (askhelp-study/1)"),
) -> None:
    """Check a protocol: format, fields, gates and agents, its scenario and episodes, its
    questionnaires; print each participant's condition order."""
    from app.scenarios.validate import validate_path
    from app.studies.protocol import StudyError, load_protocol

    try:
        proto = load_protocol(path)
    except StudyError as exc:
        fail(str(exc))
    problems, _, _ = validate_path(proto.scenario_path, **SimConfig().navigability())
    if problems:
        for p in problems:
            typer.secho(p, fg=typer.colors.RED, err=True)
        fail(f"{path}: scenario: {len(problems)} problem(s) in {proto.model.scenario}", code=1)
    m = proto.model
    typer.echo(f"ok: {m.name}: {len(proto.episodes)} episode(s) x {len(m.conditions)} condition(s) x "
               f"{m.blocks} block(s) = {len(proto.episodes) * len(m.conditions) * m.blocks} per participant")
    if m.robots > 1:
        typer.echo(f"  {m.robots} robots at once, the plan dealt out round-robin")
    for who in m.participants or ["(every participant)"]:
        order = proto.condition_order(who) if m.participants else proto.conditions
        typer.echo(f"  {who}: {' -> '.join(c.name for c in order)}")
    for cond in proto.conditions:
        typer.echo(f"  operator aids under {cond.name}: {', '.join(proto.aids(cond).on()) or 'none'}")
    for q in proto.questionnaires:
        form = f"{q.title}{', weighted' if q.weighted else ''}"
        typer.echo(f"  questionnaire {q.id}: {form}, {len(q.items)} item(s), after each {q.after}"
                   if q.after != "session" else f"  questionnaire {q.id}: {form}, {len(q.items)} item(s), "
                                                f"after the session")


@study_app.command("report")
def study_report(
    db: Path = typer.Option(..., help="the console's SQLite recording"),
    study: str = typer.Option(..., help="the study's protocol name (what export --study takes)"),
    out: Path = typer.Option(..., help="folder for report.html and summary.csv"),
    protocol: Optional[Path] = typer.Option(None, help="the protocol file, to list who has not started "
                                                       "(default: scenarios/studies/<study>.yaml if there)"),
) -> None:
    """A study's results: per condition with intervals over participants, paired tests,
    order effects, response times and questionnaire scores (NASA-TLX, SUS), in
    DIR/report.html and DIR/summary.csv. A study in
    progress gets a report on what is recorded, with what is missing."""
    from app.console.questionnaires.records import QuestionnaireRecords
    from app.console.recording.store import RecordingError, SessionStore
    from app.scenarios.bundled import scenarios_root
    from app.studies.protocol import StudyError, load_protocol
    from app.studies.report import ReportError, build_report, protocol_for, write_report

    try:
        proto, note = (load_protocol(protocol), "") if protocol else protocol_for(study, scenarios_root() / "studies")
        store = SessionStore.open_readonly(db)
    except (StudyError, RecordingError) as exc:
        fail(str(exc), code=1)
    try:
        report = build_report(store, study, proto, note, QuestionnaireRecords(store).pages(protocol=study))
        page, table = write_report(report, out)
    except (ReportError, OSError) as exc:
        fail(str(exc), code=1)
    finally:
        store.close()
    typer.echo(report.headline())
    typer.echo(f"wrote {page} and {table}")


@scenarios_app.command("generate")
def scenarios_generate(
    style: str = typer.Option(..., help="train (MP3D-like), val (HM3D-like) or transfer (office floor)"),
    out: Path = typer.Option(..., help="folder to write the .yaml files into"),
    scenes: int = typer.Option(10, min=1, help="how many scenes"),
    episodes_per_scene: int = typer.Option(20, min=1, help="episodes sampled per scene"),
    seed: int = typer.Option(0, help="generator seed; same seed, same files"),
    split: Optional[str] = typer.Option(None, help="split label written into the files (default: style)"),
) -> None:
    """Write procedural multi-room scenes with Habitat-style filtered episodes."""
    from app.scenarios.generator import STYLES, generate_split

    if style not in STYLES:
        fail(f"unknown style {style!r}; choose from {', '.join(STYLES)}")
    written = generate_split(style, out, scenes, episodes_per_scene, seed, split_label=split,
                             **SimConfig().navigability())
    typer.echo(f"wrote {len(written)} scenario file(s) to {out}")


@scenarios_app.command("bundle")
def scenarios_bundle(root: Path = typer.Option(Path("scenarios"), help="where the splits go")) -> None:
    """Regenerate the committed train/val/transfer/deploy/test splits exactly as shipped."""
    from app.scenarios.generator import build_bundled_splits

    for name, files in build_bundled_splits(root, **SimConfig().navigability()).items():
        typer.echo(f"{name}: {len(files)} file(s)")


@scenarios_app.command("snapshot")
def scenarios_snapshot(
    path: Path = typer.Argument(..., help="a scenario file or folder"),
    out: Path = typer.Option(..., help="PNG to write"),
    episode: int = typer.Option(0, min=0, help="index into the pooled episodes"),
    width: int = typer.Option(SimConfig.display_width, min=16),
    height: int = typer.Option(SimConfig.display_height, min=16),
) -> None:
    """Render the egocentric frame at an episode's start (for docs and eyeballing styles)."""
    import math

    import cv2

    from app.scenarios.bundled import pooled_episodes
    from app.sim.simulator import Simulator

    try:
        eps = pooled_episodes(path)
    except ScenarioError as exc:
        fail(str(exc))
    ep = eps[episode % len(eps)]
    sim = Simulator()
    sim.load_scene(ep.scene, ep.scene_key)
    sim.set_pose(ep.start[0], ep.start[1], math.radians(ep.start_heading_deg))
    frame = sim.render(width, height)
    sim.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), frame[:, :, ::-1])
    typer.echo(f"wrote {out} ({ep.episode_id})")
