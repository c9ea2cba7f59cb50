"""``askhelp train``, ``improve`` and ``calibrate``: the policies made and fitted here."""

from __future__ import annotations

import json
import logging
import sys
from dataclasses import replace
from pathlib import Path
from typing import Optional

import typer

from app.cli.common import (
    app,
    fail,
    on_cluster,
    ray_option,
    train_app,
)
from app.cli.options import Given, options_from
from app.scenarios.loader import ScenarioError
from policies.gate.ppo_config import GatePPOConfig
from policies.nav.imitation_config import ImitationConfig

log = logging.getLogger("app.cli")


@app.command()
def improve(
    rounds: int = typer.Option(3, min=1, help="deploy / learn rounds after round 0 (what ships)"),
    split: str = typer.Option("deploy", help="where the robot is deployed and helped (never val, transfer or test)"),
    gate: str = typer.Option("default", help="the learned gate deployed first (default: the console's, with "
                                             "the nav policy it reads)"),
    nav: Optional[str] = typer.Option(None, help="the nav checkpoint deployed first (default: the one the gate "
                                                 "was fitted to with --gate default, else the frozen nav.pt)"),
    takeover: Optional[str] = typer.Option(None, help="how help lasts (default: the default gate's, else per-step)"),
    episodes_per_round: int = typer.Option(200, min=1, help="deploy episodes per round, each used once"),
    refit_steps: int = typer.Option(100_000, min=1, help="PPO steps re-fitting the gate to each new nav policy"),
    refit_lambda_h: Optional[float] = typer.Option(None, min=0.0, help="lambda_h of the re-fit's reward (default: "
                                                                       "the one on the gate's card)"),
    stop_check: bool = typer.Option(False, help="every round's gate also asks when the nav policy would stop short "
                                                "of the goal, and is re-fitted so (README, \"Three rounds on deploy\")"),
    stop_check_thresholds: str = typer.Option("0.95,0.97", help="with --stop-check, the greedy ask thresholds "
                                                                "tried on deploy beyond 0.9, comma-separated"),
    finetune_from: str = typer.Option("previous", help="each round fine-tunes the last round's nav policy "
                                                       "(previous) or round 0's (round0) on all the data so far"),
    nav_selection_episodes: int = typer.Option(0, min=0, help="keep a round's fine-tune only if, alone, it "
                                                             "succeeds at least as often as the last round's nav "
                                                             "policy on this many deploy episodes (0: always keep)"),
    workers: int = typer.Option(2, min=1, help="processes for the runs and the rollouts"),
    work_dir: Path = typer.Option(Path("runs/improve"), help="per-round checkpoints, cards, data; resumes"),
    out: Path = typer.Option(Path("results"), help="where improve.csv, improve.json and improve.png go"),
    restore_from: Optional[Path] = typer.Option(None, help="start an empty --work-dir from a run's --out folder "
                                                           "(its improve.json and rounds/), collecting its "
                                                           "deployments again, and continue that run"),
    tiny: bool = typer.Option(False, help="a minutes-long smoke run (tiny budgets everywhere)"),
    ship: bool = typer.Option(False, help="then copy the last round's pair into the package's checkpoints as the "
                                          "default, if it is better on deploy than round 0 (README)"),
) -> None:
    """Learn from the help the robot gets: each round deploys the nav policy and gate on
    the deploy split with the expert helping, fine-tunes the nav policy on every
    intervention so far (HG-DAgger), re-fits the gate, and measures both on val."""
    from app.experiments.improve import Improve, ImproveConfig, tiny_improve_config
    from app.tools.sealed import refuse_sealed

    try:  # before any work: the sealed split is neither learned from nor shipped on
        refuse_sealed(split, "shipping (askhelp improve --ship)" if ship else "learning from deployment "
                      "(askhelp improve)")
    except ValueError as exc:
        fail(str(exc))
    if split in ("val", "transfer"):
        fail(f"--split {split}: improve learns from where it is deployed; val and transfer are only measured")
    try:
        thresholds = tuple(float(t) for t in stop_check_thresholds.split(",") if t.strip())
    except ValueError:
        fail(f"--stop-check-thresholds {stop_check_thresholds!r}: expected numbers such as 0.95,0.97")
    if not thresholds or not all(0.0 < t < 1.0 for t in thresholds):
        fail(f"--stop-check-thresholds {stop_check_thresholds!r}: each threshold must lie between 0 and 1")
    cfg = ImproveConfig(rounds=rounds, split=split, gate=gate, nav=nav or "", takeover=takeover,
                        episodes_per_round=episodes_per_round, refit_steps=refit_steps,
                        refit_lambda_h=refit_lambda_h, stop_check=stop_check,
                        stop_check_thresholds=thresholds, finetune_from=finetune_from,
                        nav_selection_episodes=nav_selection_episodes, workers=workers,
                        work_dir=str(work_dir), out=str(out))
    if tiny:
        cfg = tiny_improve_config(cfg)
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["improve"] else None
    try:
        loop = Improve(cfg, command=command)
        if restore_from is not None:
            from app.experiments.improve_restore import restore

            restore(loop, restore_from)
        rows = loop.run()
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    for row in rows:
        typer.echo(json.dumps(row))
    typer.echo(f"wrote {out / 'improve.csv'}, {out / 'improve.json'} and {out / 'improve.png'}")
    if ship:
        from app.experiments.improve import ship as ship_pair
        from policies.resources import CHECKPOINTS, IMPROVED_GATE, IMPROVED_NAV

        try:
            shipped = ship_pair(loop, CHECKPOINTS, IMPROVED_NAV, IMPROVED_GATE)
        except ValueError as exc:
            fail(str(exc), code=1)
        typer.echo(f"shipped round {shipped['round']} as {IMPROVED_NAV} and {IMPROVED_GATE} "
                   f"(operating point {shipped['operating_point'] or 'sampled'}) in {CHECKPOINTS}")


@train_app.command("nav")
@options_from(ImitationConfig)
def train_nav(
    given: Given[ImitationConfig],
    stage: str = typer.Option("all", help="bc (behaviour cloning only) or all (bc, then the DAgger rounds)"),
    resume: bool = typer.Option(True, help="skip stages already finished in --work-dir"),
    tiny: bool = typer.Option(False, help="a seconds-long smoke run (tests use it); other options still apply"),
    ray: str | None = ray_option(),
) -> None:
    """Imitation-learn the navigation policy on the train split (BC, then DAgger)."""
    from policies.nav.imitation import run_imitation, tiny_config

    if stage not in ("bc", "all"):
        fail("--stage must be bc or all")
    base = ImitationConfig()
    cfg = given.over(tiny_config(base.work_dir, base.out) if tiny else base)
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    try:
        with on_cluster(ray):
            record = run_imitation(cfg, resume=resume, stage=stage, command=command)
    except ValueError as exc:  # a refusal (the sealed test split) or a bad setting
        fail(str(exc))
    typer.echo(json.dumps({"checkpoint": cfg.out, "stages": record["stages"],
                           "wall_time_s": record["wall_time_s"], "dataset_frames": record["dataset_frames"]}))


@train_app.command("gate")
@options_from(GatePPOConfig, flags={"nav_checkpoint": "--nav"})
def train_gate_cmd(
    given: Given[GatePPOConfig],
    out: Optional[Path] = typer.Option(None, help="default policies/checkpoints/gate-lh<L>.pt"),
    work_dir: Optional[Path] = typer.Option(None, help="default runs/train-gate-lh<L>"),
    resume: bool = typer.Option(True, help="continue from the last iteration in --work-dir"),
    tiny: bool = typer.Option(False, help="a seconds-long smoke run; other options still apply"),
    ray: str | None = ray_option(),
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
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    from app.executors import ExecutorError

    try:
        with on_cluster(ray):
            record = train_gate(cfg, resume=resume, command=command)
    except (ValueError, ExecutorError) as exc:
        fail(str(exc))
    last = record["history"][-1] if record["history"] else {}
    typer.echo(json.dumps({"checkpoint": str(out), "steps": record["steps"], "wall_time_s": record["wall_time_s"],
                           "last_iteration": last}))


@train_app.command("novelty")
def train_novelty(
    episodes: int = typer.Option(150, min=1, help="train-split episodes driven by the nav policy"),
    seed: int = typer.Option(0),
    workers: int = typer.Option(1, min=1, help="processes to drive the episodes in (the fit is the same)"),
    ray: str | None = ray_option(),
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
    out: Path = typer.Option(Path("policies/checkpoints/gate-cf.pt"), help="the model (its card beside it)"),
    work_dir: Path = typer.Option(Path("runs/train-counterfactual"), help="the labels, one shard per episode: "
                                  "a rerun resumes where a killed one stopped"),
    workers: int = typer.Option(2, min=1, help="processes to play the futures in"),
    train_episodes: int = typer.Option(60, min=0, help="train-split episodes labelled"),
    deploy_episodes: int = typer.Option(150, min=0, help="episodes of deploy's label scenes labelled"),
    help_steps: int = typer.Option(8, min=1, help="expert steps in the helped future"),
    stride: int = typer.Option(30, min=1, help="one labelled state every STRIDE steps of an episode"),
    nav: str = typer.Option("nav-deploy.pt", help="the nav policy whose states are labelled (the gate reads it)"),
    ray: str | None = ray_option(),
) -> None:
    """Label states of the nav policy's own episodes by playing both futures (alone; the
    expert helping now, then alone), then fit P(success alone) and P(success helped)."""
    from policies.gate.counterfactual_labels import LabelConfig
    from policies.gate.counterfactual_train import train_counterfactual

    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    try:
        with on_cluster(ray):
            card = train_counterfactual(out, work_dir, workers, LabelConfig(help_steps, stride, True, nav),
                                        train_episodes, deploy_episodes, command=command)
    except ValueError as exc:
        fail(str(exc))
    typer.echo(json.dumps({"checkpoint": str(out), "labels": card["labels"], "cost": card["cost"]}, indent=2))


@app.command()
def calibrate(
    gate: str = typer.Option("gate-cf.pt", help="the counterfactual model to calibrate"),
    episodes: int = typer.Option(100, min=10, help="episodes of deploy's calibration scenes"),
    seed: int = typer.Option(0),
    work_dir: Path = typer.Option(Path("runs/calibrate"), help="the runs, one folder per threshold (cached)"),
    workers: int = typer.Option(2, min=1),
    default: bool = typer.Option(True, help="also run the console default on the same episodes and say whether "
                                            "calibrated:0.9 beats it on deploy (<model>-vs-default.json)"),
    ray: str | None = ray_option(),
) -> None:
    """Run the counterfactual gate over its threshold grid on deploy's calibration scenes
    and write <model>-calibration.json, which calibrated:TARGET and budget:MIN read."""
    from app.experiments.calibration import THRESHOLDS
    from app.experiments.calibration import calibrate as run_calibration
    from policies.gate.counterfactual_gate import calibration_path
    from policies.gate.risk_model import load_risk
    from policies.resources import shipped_or_given

    path = shipped_or_given(gate)
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["calibrate"] else None
    try:
        from app.tools.sealed import refuse_sealed_episodes
        from policies.gate.counterfactual_labels import deploy_halves

        refuse_sealed_episodes([ep for half in deploy_halves() for ep in half], "calibration")  # before any work
        load_risk(path)
        card = json.loads(path.with_suffix(".json").read_text())
        nav = card.get("nav", "nav.pt")
        with on_cluster(ray):
            cal = run_calibration(path, nav, work_dir, THRESHOLDS, episodes, seed, workers=workers, command=command)
    except (ValueError, OSError) as exc:
        fail(str(exc))
    import numpy as np

    from policies.gate.conformal import crc_threshold

    for row in cal["per_threshold"]:
        typer.echo(f"ask > {row['ask']:<6g} success {row['success']:.3f}  operator {row['operator_seconds_per_episode']:.1f} s/ep")
    for target in (0.85, 0.90, 0.95):
        tau, _ = crc_threshold(cal["thresholds"], np.asarray(cal["success"]), target)
        typer.echo(f"calibrated:{target:g} -> " + ("not certifiable on this grid" if tau is None else f"ask > {tau:g}"))
    typer.echo(f"wrote {calibration_path(path)}")
    if default:
        from app.experiments.calibration import against_default
        from app.tools.atomic import write_text_atomic

        verdict = against_default(cal, work_dir, workers=workers)
        write_text_atomic(calibration_path(path).with_name(path.stem + "-vs-default.json"),
                          json.dumps(verdict, indent=1) + "\n")
        typer.echo(json.dumps(verdict, indent=1))
