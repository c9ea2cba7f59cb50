"""``askhelp train``, ``improve`` and ``calibrate``: the policies made and fitted here."""

from __future__ import annotations

import json
import logging
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Optional

import typer

from app.cli.common import (
    Ray,
    Seed,
    Workers,
    app,
    command_line,
    fail,
    on_cluster,
    out_option,
    train_app,
    workers_option,
)
from app.cli.options import Given, options_from
from app.experiments.improve_command import ImproveOptions
from app.scenarios.loader import ScenarioError
from policies.gate.ppo_config import GatePPOConfig
from policies.nav.imitation_config import ImitationConfig

log = logging.getLogger("app.cli")


@app.command()
@options_from(ImproveOptions)
def improve(given: Given[ImproveOptions]) -> None:
    """Learn from the help the robot gets: each round deploys the nav policy and gate on
    the deploy split with the expert helping, fine-tunes the nav policy on every
    intervention so far (HG-DAgger), re-fits the gate, and measures both on val."""
    from app.experiments.improve_command import improve as improve_rounds

    try:
        lines = improve_rounds(given.over(ImproveOptions()), command=command_line("improve"))
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    try:
        for line in lines:
            typer.echo(line)
    except ValueError as exc:  # --ship: the pair did not ship, and why
        fail(str(exc), code=1)


@train_app.command("nav")
@options_from(ImitationConfig)
def train_nav(
    given: Given[ImitationConfig],
    stage: str = typer.Option("all", help="bc (behaviour cloning only) or all (bc, then the DAgger rounds)"),
    resume: bool = typer.Option(True, help="skip stages already finished in --work-dir"),
    tiny: bool = typer.Option(False, help="a seconds-long smoke run (tests use it); other options still apply"),
    ray: Ray = None,
) -> None:
    """Imitation-learn the navigation policy on the train split (BC, then DAgger)."""
    from policies.nav.imitation import run_imitation, tiny_config

    if stage not in ("bc", "all"):
        fail("--stage must be bc or all")
    base = ImitationConfig()
    cfg = given.over(tiny_config(base.work_dir, base.out) if tiny else base)
    try:
        with on_cluster(ray):
            record = run_imitation(cfg, resume=resume, stage=stage, command=command_line("train"))
    except ValueError as exc:  # a refusal (the sealed test split) or a bad setting
        fail(str(exc))
    typer.echo(json.dumps({"checkpoint": cfg.out, "stages": record["stages"],
                           "wall_time_s": record["wall_time_s"], "dataset_frames": record["dataset_frames"]}))


@train_app.command("gate")
@options_from(GatePPOConfig, flags={"nav_checkpoint": "--nav"})
def train_gate_cmd(
    given: Given[GatePPOConfig],
    out: Annotated[Optional[Path], out_option("default policies/checkpoints/gate-lh<L>.pt")] = None,
    work_dir: Optional[Path] = typer.Option(None, help="default runs/train-gate-lh<L>"),
    resume: bool = typer.Option(True, help="continue from the last iteration in --work-dir"),
    tiny: bool = typer.Option(False, help="a seconds-long smoke run; other options still apply"),
    ray: Ray = None,
) -> None:
    """PPO on the paper's reward: learn when to ask for help (train split). On a Ray
    cluster (--ray) the --workers rollout workers are actors, one CPU each."""
    from policies.gate.checkpoint import default_gate_path
    from policies.gate.ppo import tiny_gate_config, train_gate

    cfg = given.over(GatePPOConfig())
    if cfg.distance_mode not in ("cumulative", "per_step", "progress_sum"):
        fail("--distance-mode must be cumulative, per_step or progress_sum")
    out = out or default_gate_path(cfg.lambda_h)
    work_dir = work_dir or Path(f"runs/train-gate-lh{cfg.lambda_h:g}")
    if tiny:
        cfg = given.over(tiny_gate_config(cfg.lambda_h, str(work_dir), str(out), cfg.nav_checkpoint))
    else:
        cfg = replace(cfg, out=str(out), work_dir=str(work_dir))
    from app.executors import ExecutorError

    try:
        with on_cluster(ray):
            record = train_gate(cfg, resume=resume, command=command_line("train"))
    except (ValueError, ExecutorError) as exc:
        fail(str(exc))
    last = record["history"][-1] if record["history"] else {}
    typer.echo(json.dumps({"checkpoint": str(out), "steps": record["steps"], "wall_time_s": record["wall_time_s"],
                           "last_iteration": last}))


@train_app.command("novelty")
def train_novelty(
    episodes: int = typer.Option(150, min=1, help="train-split episodes driven by the nav policy"),
    seed: Seed = 0,
    workers: Annotated[int, workers_option("processes to drive the episodes in (the fit is the same)")] = 1,
    ray: Ray = None,
) -> None:
    """Fit the novelty gate's statistics (train-split embeddings of the nav policy)."""
    from policies.gate.novelty import fit_from_train_split

    try:
        with on_cluster(ray):
            typer.echo(json.dumps(fit_from_train_split(episodes, seed, workers=workers)))
    except ValueError as exc:
        fail(str(exc))


@train_app.command("counterfactual")
def train_counterfactual_cmd(
    out: Annotated[Path, out_option("the model (its card beside it)")] = Path("policies/checkpoints/gate-cf.pt"),
    work_dir: Path = typer.Option(Path("runs/train-counterfactual"), help="the labels, one shard per episode: "
                                  "a rerun resumes where a killed one stopped"),
    workers: Annotated[int, workers_option("processes to play the futures in")] = 2,
    train_episodes: int = typer.Option(60, min=0, help="train-split episodes labelled"),
    deploy_episodes: int = typer.Option(150, min=0, help="episodes of deploy's label scenes labelled"),
    help_steps: int = typer.Option(8, min=1, help="expert steps in the helped future"),
    stride: int = typer.Option(30, min=1, help="one labelled state every STRIDE steps of an episode"),
    nav: str = typer.Option("nav-deploy.pt", help="the nav policy whose states are labelled (the gate reads it)"),
    ray: Ray = None,
) -> None:
    """Label states of the nav policy's own episodes by playing both futures (alone; the
    expert helping now, then alone), then fit P(success alone) and P(success helped)."""
    from policies.gate.counterfactual_labels import LabelConfig
    from policies.gate.counterfactual_train import train_counterfactual

    try:
        with on_cluster(ray):
            card = train_counterfactual(out, work_dir, workers, LabelConfig(help_steps, stride, True, nav),
                                        train_episodes, deploy_episodes, command=command_line("train"))
    except ValueError as exc:
        fail(str(exc))
    typer.echo(json.dumps({"checkpoint": str(out), "labels": card["labels"], "cost": card["cost"]}, indent=2))


@app.command()
def calibrate(
    gate: str = typer.Option("gate-cf.pt", help="the counterfactual model to calibrate"),
    episodes: int = typer.Option(100, min=10, help="episodes of deploy's calibration scenes"),
    seed: Seed = 0,
    work_dir: Path = typer.Option(Path("runs/calibrate"), help="the runs, one folder per threshold (cached)"),
    workers: Workers = 2,
    default: bool = typer.Option(True, help="also run the console default on the same episodes and say whether "
                                            "calibrated:0.9 beats it on deploy (<model>-vs-default.json)"),
    ray: Ray = None,
) -> None:
    """Run the counterfactual gate over its threshold grid on deploy's calibration scenes
    and write <model>-calibration.json, which calibrated:TARGET and budget:MIN read."""
    from app.experiments.calibration import calibrate_model

    try:
        lines = calibrate_model(gate, episodes, seed, work_dir, workers, default, command=command_line("calibrate"),
                                cluster=on_cluster(ray))
    except (ValueError, OSError) as exc:
        fail(str(exc))
    for line in lines:
        typer.echo(line)
