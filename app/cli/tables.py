"""The tables and simulations: ``table1`` to ``table4`` and ``fleet-sim``."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Annotated, Optional

import typer

from app.cli.common import (
    RESULTS,
    Helper,
    Ray,
    ReportedSplit,
    Seed,
    TAction,
    TSwitch,
    Workers,
    app,
    fail,
    on_cluster,
    out_option,
    split_option,
    workers_option,
)
from app.scenarios.loader import ScenarioError

log = logging.getLogger("app.cli")


@app.command()
def table1(
    split: ReportedSplit = "val",
    episodes: int = typer.Option(200, min=1),
    seed: Seed = 0,
    workers: Workers = 2,
    out: Annotated[Path, out_option("table1.csv, table1.md, pareto.csv, pareto.png, runs/")] = RESULTS,
    sweeps: bool = typer.Option(True, help="also sweep the random, entropy and novelty gates (Pareto plot)"),
    ray: Ray = None,
) -> None:
    """The paper's Table I from the committed checkpoints, plus the Pareto plot."""
    from app.experiments.table1 import build_table1

    try:
        with on_cluster(ray):
            result = build_table1(split, episodes, seed, workers, out, sweeps)
    except ValueError as exc:
        fail(str(exc))
    typer.echo(result["table_md"])
    if "comparison_md" in result:
        typer.echo("\n" + result["comparison_md"])
        typer.echo("\n" + result["sweep_comparison_md"])
    typer.echo("\n" + result["monotonic_md"])


@app.command()
def table2(
    split: ReportedSplit = "val",
    episodes: int = typer.Option(200, min=1),
    seed: Seed = 0,
    workers: Workers = 2,
    out: Annotated[Path, out_option("table2.md/.csv/.json, operator-pareto.png, runs/")] = RESULTS,
    families: str = typer.Option("paper,handover,ablations,stuck,entropy,novelty,random",
                                 help="which gate families to run, comma-separated"),
    ray: Ray = None,
    t_switch: TSwitch = None,
    t_action: TAction = None,
) -> None:
    """Table II: every gate swept over its knob, compared at matched operator time."""
    from app.experiments.table2 import build_table2
    from app.measures.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        with on_cluster(ray):
            result = build_table2(split, episodes, seed, workers, out,
                                  families=tuple(f.strip() for f in families.split(",") if f.strip()), model=model)
    except ValueError as exc:
        fail(str(exc))
    suffix = ("" if split == "val" else f"-{split}") + model_suffix(model)
    typer.echo((out / f"table2{suffix}.md").read_text())
    typer.echo(json.dumps(result["families"], indent=2))


@app.command("fleet-sim")
def fleet_sim(
    robots: str = typer.Option("1,2,4,8", help="fleet sizes to simulate, comma-separated"),
    split: Annotated[str, split_option("bundled split")] = "val",
    gate: list[str] = typer.Option(["default"], help="a gate (per-step help; GATE@TAKEOVER for sustained help) or "
                                                     "default (the console's gate, with its nav policy and "
                                                     "takeovers); repeatable: one row per gate and fleet size"),
    agent: str = typer.Option("nav", help="who drives autonomously (--gate default brings its own nav policy)"),
    episodes: int = typer.Option(200, min=1, help="episodes, dealt out round-robin among the robots"),
    seed: Seed = 0,
    workers: Annotated[int, workers_option("processes to play the episodes in")] = 2,
    out: Annotated[Path, out_option("folder for fleet.csv, fleet.png and fleet-runs/ (the episodes)")] = RESULTS,
    step_rate: float = typer.Option(4.0, min=0.01, help="autonomous steps per second (the console's default)"),
    t_switch: Optional[float] = typer.Option(None, min=0, help="seconds per handover (default: the operator-time "
                                                               "model's T_switch)"),
    t_action: Optional[float] = typer.Option(None, min=0, help="seconds per helper action (default: T_action)"),
    operators: Optional[str] = typer.Option(None, help="a control room instead: operator counts, comma-separated "
                                                       "(each against every --robots size at least as large), "
                                                       "one shift each; writes fleet-room.*"),
    allocation: str = typer.Option("oldest", help="with --operators: which asking robot a free operator takes, "
                                                  "comma-separated: oldest, uncertain, cur (Fleet-DAgger's C.U.R.)"),
    shift_h: float = typer.Option(1.0, min=0.01, help="with --operators: the shift each cell plays, hours"),
    resamples: int = typer.Option(100, min=1, help="with --operators: bootstrap resamples of the episodes"),
    helper: Helper = "expert",
    ray: Ray = None,
) -> None:
    """N robots and one simulated operator (the expert, paying T_switch per handover and
    T_action per action; requests queue while it is busy) in simulated time: successes per
    operator-hour, robot time spent waiting, queue waits, per fleet size. With --operators,
    a control room: M operators over N robots for a shift, an allocation deciding which
    asking robot a free operator takes, reported with Fleet-DAgger's return on human
    effort (ROHE), utilisation, idle time, handovers and waits (fleet-room.*)."""
    from app.experiments.fleet_command import fleet_sim as simulate_fleets

    try:
        with on_cluster(ray):
            lines = simulate_fleets(robots, split, gate, agent, episodes, seed, workers, out, step_rate, t_switch,
                                    t_action, operators, allocation, shift_h, resamples, helper)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    typer.echo("\n".join(lines))


@app.command()
def table3(
    split: str = typer.Option("test", help="test (sealed: entered in results/test-ledger.csv) or transfer"),
    episodes: int = typer.Option(200, min=1),
    seed: Seed = 0,
    workers: Workers = 2,
    out: Annotated[Path, out_option("table3-SPLIT.md/.csv/.json, table3-runs/SPLIT/")] = RESULTS,
    families: str = typer.Option("counterfactual,random-deploy,default,paper,handover,stuck,entropy,novelty,random",
                                 help="which families to run, comma-separated"),
    robustness: bool = typer.Option(True, help="also run each family's 0.90 point with a helper who presses a "
                                               "wrong key 20 % of the time"),
    cached_only: bool = typer.Option(False, help="run nothing: read the table from the runs made so far, naming "
                                                 "the missing ones"),
    draw_zero_first: bool = typer.Option(False, help="make every point's first draw before any second draw"),
    helper: Helper = "expert",
    ray: Ray = None,
    t_switch: TSwitch = None,
    t_action: TAction = None,
) -> None:
    """Table III: the counterfactual gate against every other gate and random takeovers with
    the same nav policy, operator time to reach 0.90 with paired intervals, and calibrated:T."""
    from app.experiments.cached_runs import helper_suffix
    from app.experiments.table3 import build_table3
    from app.measures.metrics import model_suffix, operator_model
    from app.roles.helpers import build_helper
    from app.sim.config import SimConfig

    try:
        model = operator_model(t_switch, t_action)
        build_helper(helper, SimConfig())  # a malformed helper fails before any run
        with on_cluster(ray):
            build_table3(split, episodes, seed, workers, out,
                         families=tuple(f.strip() for f in families.split(",") if f.strip()), robustness=robustness,
                         cached_only=cached_only, draw_zero_first=draw_zero_first, model=model, helper=helper)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    typer.echo((out / f"table3-{split}{helper_suffix(helper)}{model_suffix(model)}.md").read_text())


@app.command()
def table4(
    split: str = typer.Option("transfer", help="transfer or test (sealed: entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: Seed = 0,
    orders: int = typer.Option(5, min=1, help="orders each adaptive gate plays the episodes in (its draws)"),
    workers: Workers = 2,
    out: Annotated[Path, out_option("table4-SPLIT.md/.csv/.json/.png, table4-runs/SPLIT/ (and Table III's runs "
                                    "in table3-runs/SPLIT/, reused)")] = RESULTS,
    scores: str = typer.Option("handover,counterfactual,default", help="adaptive scores, comma-separated"),
    targets: str = typer.Option("0.85,0.9,0.95", help="success targets, comma-separated"),
    cached_only: bool = typer.Option(False, help="run nothing: read the table from the runs made so far, naming "
                                                 "the missing ones"),
    horizon: Optional[int] = typer.Option(None, min=2, help="each adaptive gate's step from the bound for streams "
                                                             "of this many episodes (default: the gate's own); "
                                                             "writes table4-SPLIT-hH"),
    start: str = typer.Option("default", help="default (each gate's own start) or deploy (--scores handover: each "
                                              "target's start chosen on deploy, docs/adaptive.md); deploy writes "
                                              "table4-SPLIT[-hH]-startdeploy"),
    ray: Ray = None,
    t_switch: TSwitch = None,
    t_action: TAction = None,
) -> None:
    """Table IV: adaptive gates against their success targets, paired with random takeovers
    and the best fixed threshold in hindsight at the same success, and split conformal."""
    from app.experiments.table4 import build_table4
    from app.measures.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        wanted = tuple(float(t) for t in targets.split(",") if t.strip())
        with on_cluster(ray):
            build_table4(split, episodes, seed, orders, workers, out,
                         score_names=tuple(x.strip() for x in scores.split(",") if x.strip()), targets=wanted,
                         cached_only=cached_only, model=model, horizon=horizon, start=start)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    stem = f"table4-{split}" + (f"-h{horizon}" if horizon is not None else "") + ("-startdeploy" if start == "deploy"
                                                                                   else "")
    typer.echo((out / f"{stem}{model_suffix(model)}.md").read_text())
