"""The tables and simulations: ``table1`` to ``table4`` and ``fleet-sim``."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Optional

import typer

from app.cli.common import (
    T_ACTION,
    T_SWITCH,
    app,
    fail,
    on_cluster,
    ray_option,
)
from app.scenarios.loader import ScenarioError
from app.sim.config import SimConfig

log = logging.getLogger("app.cli")


@app.command()
def table1(
    split: str = typer.Option("val", help="the bundled split reported on (test: sealed, for final reports only; "
                                          "entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    out: Path = typer.Option(Path("results"), help="table1.csv, table1.md, pareto.csv, pareto.png, runs/"),
    sweeps: bool = typer.Option(True, help="also sweep the random, entropy and novelty gates (Pareto plot)"),
    ray: str | None = ray_option(),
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
    split: str = typer.Option("val", help="the bundled split reported on (test: sealed, for final reports only; "
                                          "entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    out: Path = typer.Option(Path("results"), help="table2.md/.csv/.json, operator-pareto.png, runs/"),
    families: str = typer.Option("paper,handover,ablations,stuck,entropy,novelty,random",
                                 help="which gate families to run, comma-separated"),
    ray: str | None = ray_option(),
    t_switch: Optional[float] = T_SWITCH,
    t_action: Optional[float] = T_ACTION,
) -> None:
    """Table II: every gate swept over its knob, compared at matched operator time."""
    from app.experiments.table2 import build_table2
    from app.metrics import model_suffix, operator_model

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
    split: str = typer.Option("val", help="bundled split (test: sealed, for final reports only; entered in "
                                          "results/test-ledger.csv)"),
    gate: list[str] = typer.Option(["default"], help="a gate (per-step help; GATE@TAKEOVER for sustained help) or "
                                                     "default (the console's gate, with its nav policy and "
                                                     "takeovers); repeatable: one row per gate and fleet size"),
    agent: str = typer.Option("nav", help="who drives autonomously (--gate default brings its own nav policy)"),
    episodes: int = typer.Option(200, min=1, help="episodes, dealt out round-robin among the robots"),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1, help="processes to play the episodes in"),
    out: Path = typer.Option(Path("results"), help="folder for fleet.csv, fleet.png and fleet-runs/ (the episodes)"),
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
    ray: str | None = ray_option(),
) -> None:
    """N robots and one simulated operator (the expert, paying T_switch per handover and
    T_action per action; requests queue while it is busy) in simulated time: successes per
    operator-hour, robot time spent waiting, queue waits, per fleet size. With --operators,
    a control room: M operators over N robots for a shift, an allocation deciding which
    asking robot a free operator takes, reported with Fleet-DAgger's return on human
    effort (ROHE), utilisation, idle time, handovers and waits (fleet-room.*)."""
    from app.allocation import ALLOCATIONS
    from app.defaults import default_policies, nav_for_gate
    from app.experiments.fleet_sim import FleetTimes, GateRun, fleet_table, saturation
    from app.fleet import MAX_ROBOTS
    from app.metrics import OPERATOR, OperatorModel
    from app.takeover import TakeoverConfig

    try:
        sizes = sorted({int(k) for k in robots.split(",") if k.strip()})
    except ValueError:
        fail(f"--robots wants whole numbers separated by commas, got {robots!r}")
    room = None
    if operators is not None:
        try:
            room = sorted({int(k) for k in operators.split(",") if k.strip()})
        except ValueError:
            fail(f"--operators wants whole numbers separated by commas, got {operators!r}")
        allocs = [a.strip() for a in allocation.split(",") if a.strip()]
        bad = [a for a in allocs if a not in ALLOCATIONS]
        if not room or min(room) < 1 or bad or not allocs:
            fail(f"--operators: counts from 1; --allocation: {', '.join(ALLOCATIONS)}"
                  + (f" (not {', '.join(bad)})" if bad else ""))
        if not sizes or max(sizes) > episodes or min(sizes) < 1:
            fail(f"--robots: from 1 to --episodes ({episodes}): every robot needs an episode")
    elif not sizes or not all(1 <= k <= 64 for k in sizes):
        fail(f"--robots: fleet sizes from 1 to 64 (the console itself serves up to {MAX_ROBOTS})")
    runs = []
    for spec in gate:
        if spec == "default":
            d_agent, g, takeover = default_policies()
            shown = g if d_agent == "nav" else f"{d_agent}, {g}"  # the old default's label, so its rows reproduce
            runs.append(GateRun(g, takeover, f"default ({shown}, {takeover})", agent=d_agent))
        else:
            g, _, takeover = spec.partition("@")
            own = nav_for_gate(g)  # a shipped pair's gate drives with its own nav policy
            runs.append(GateRun(g, takeover or "per-step", f"{g} ({takeover})" if takeover else "",
                                agent=None if own == "nav" else own))
    times = FleetTimes(1.0 / step_rate, OperatorModel(OPERATOR.t_switch_s if t_switch is None else t_switch,
                                                      OPERATOR.t_action_s if t_action is None else t_action))
    try:
        from app.agents import build_agent
        from app.gates import build_gate

        build_agent(agent, SimConfig())
        for r in runs:
            build_agent(r.agent or agent, SimConfig()), build_gate(r.gate, SimConfig())
            TakeoverConfig.parse(r.takeover)
        with on_cluster(ray):
            if room is not None:
                _fleet_room(runs, room, sizes, allocs, split, agent, episodes, seed, workers, out, times, shift_h,
                            resamples)
                return
            rows = fleet_table(runs, sizes, split, agent, episodes, seed, workers, out, times)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    shown = ["gate", "robots", "success_rate", "successes_per_operator_hour", "robot_time_waiting_fraction",
             "mean_wait_s", "p95_wait_s", "operator_busy_fraction"]
    typer.echo("| " + " | ".join(shown) + " |")
    typer.echo("|" + "---|" * len(shown))
    for r in rows:
        typer.echo("| " + " | ".join(f"{r[k]:.3f}" if isinstance(r[k], float) else str(r[k]) for k in shown) + " |")
    for r in runs:
        n = saturation(rows, r.label)
        typer.echo(f"{r.label}: successes per operator-hour " +
                   (f"stop growing (by 5 % or more) past {n} robot(s)" if n else "still grow at the largest fleet"))
    typer.echo(f"wrote {out / 'fleet.csv'} and {out / 'fleet.png'}")


def _fleet_room(runs, operators, robots, allocations, split, agent, episodes, seed, workers, out, times, shift_h,
                resamples) -> None:
    """``fleet-sim --operators``: the control-room table (app.experiments.fleet_room)."""
    from app.experiments.fleet_room import most_robots_per_operator, paired_difference, room_table, write_room
    from app.experiments.fleet_sim import play_outlines

    named = [(r.label, play_outlines(split, r.agent or agent, r.gate, r.takeover, episodes, seed, workers,
                                     out / "fleet-runs")) for r in runs]
    rows, draws = room_table(named, operators, robots, allocations, shift_h * 3600, times, resamples, workers)
    write_room(rows, draws, out)
    for name, _ in named:
        for alloc in allocations:
            most = most_robots_per_operator(rows, name, alloc)
            if most["rows"]:
                served = f"up to {most['largest']} robot(s)" if most["largest"] else "none of the fleet sizes"
                typer.echo(f"{name}, {alloc}: one operator serves {served} in the table with each robot waiting at "
                           f"most 25 % of its time")
        if {"cur", "oldest"} <= set(allocations) and max(operators) <= max(robots):
            cell = (max(operators), max(robots))
            d = paired_difference(draws, rows, name, (*cell, "cur"), (*cell, "oldest"), "rohe")
            typer.echo(f"{name}, {cell[0]} x {cell[1]}: ROHE C.U.R. - oldest = {1000 * d.value:+.3f} x 1e-3 "
                       f"[{1000 * d.lo:+.3f}, {1000 * d.hi:+.3f}]")
    typer.echo(f"wrote {out / 'fleet-room.csv'}, {out / 'fleet-room.md'} and {out / 'fleet-room.png'}")


@app.command()
def table3(
    split: str = typer.Option("test", help="test (sealed: entered in results/test-ledger.csv) or transfer"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    out: Path = typer.Option(Path("results"), help="table3-SPLIT.md/.csv/.json, table3-runs/SPLIT/"),
    families: str = typer.Option("counterfactual,random-deploy,default,paper,handover,stuck,entropy,novelty,random",
                                 help="which families to run, comma-separated"),
    robustness: bool = typer.Option(True, help="also run each family's 0.90 point with a helper who presses a "
                                               "wrong key 20 % of the time"),
    cached_only: bool = typer.Option(False, help="run nothing: read the table from the runs made so far, naming "
                                                 "the missing ones"),
    draw_zero_first: bool = typer.Option(False, help="make every point's first draw before any second draw"),
    ray: str | None = ray_option(),
    t_switch: Optional[float] = T_SWITCH,
    t_action: Optional[float] = T_ACTION,
) -> None:
    """Table III: the counterfactual gate against every other gate and random takeovers with
    the same nav policy, operator time to reach 0.90 with paired intervals, and calibrated:T."""
    from app.experiments.table3 import build_table3
    from app.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        with on_cluster(ray):
            build_table3(split, episodes, seed, workers, out,
                         families=tuple(f.strip() for f in families.split(",") if f.strip()), robustness=robustness,
                         cached_only=cached_only, draw_zero_first=draw_zero_first, model=model)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    typer.echo((out / f"table3-{split}{model_suffix(model)}.md").read_text())


@app.command()
def table4(
    split: str = typer.Option("transfer", help="transfer or test (sealed: entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    orders: int = typer.Option(5, min=1, help="orders each adaptive gate plays the episodes in (its draws)"),
    workers: int = typer.Option(2, min=1),
    out: Path = typer.Option(Path("results"), help="table4-SPLIT.md/.csv/.json/.png, table4-runs/SPLIT/ (and "
                                                   "Table III's runs in table3-runs/SPLIT/, reused)"),
    scores: str = typer.Option("handover,counterfactual,default", help="adaptive scores, comma-separated"),
    targets: str = typer.Option("0.85,0.9,0.95", help="success targets, comma-separated"),
    cached_only: bool = typer.Option(False, help="run nothing: read the table from the runs made so far, naming "
                                                 "the missing ones"),
    ray: str | None = ray_option(),
    t_switch: Optional[float] = T_SWITCH,
    t_action: Optional[float] = T_ACTION,
) -> None:
    """Table IV: adaptive gates against their success targets, paired with random takeovers
    and the best fixed threshold in hindsight at the same success, and split conformal."""
    from app.experiments.table4 import build_table4
    from app.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        wanted = tuple(float(t) for t in targets.split(",") if t.strip())
        with on_cluster(ray):
            build_table4(split, episodes, seed, orders, workers, out,
                         score_names=tuple(x.strip() for x in scores.split(",") if x.strip()), targets=wanted,
                         cached_only=cached_only, model=model)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    typer.echo((out / f"table4-{split}{model_suffix(model)}.md").read_text())
