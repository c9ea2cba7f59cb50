"""``askhelp run``, ``evaluate`` and ``interventions``: episodes headless, and the help they got as data."""

from __future__ import annotations

import json
import logging
from dataclasses import replace
from pathlib import Path
from typing import Optional

import typer

from app.cli.common import (
    app,
    fail,
    interventions_app,
    on_cluster,
    ray_option,
)
from app.executors.executor import DEFAULT_BATCH
from app.scenarios.loader import ScenarioError
from app.sim.config import SimConfig

log = logging.getLogger("app.cli")


@app.command()
def run(
    split: Optional[str] = typer.Option(None, help="bundled split: train, val, transfer, deploy or test (sealed: for "
                                                   "final reports only; every run on it is entered in "
                                                   "results/test-ledger.csv)"),
    scenario: Optional[Path] = typer.Option(None, help="a scenario file or folder (instead of --split)"),
    agent: Optional[str] = typer.Option(None, help="expert (the default), random, nav[:CKPT]; with --gate default "
                                                   "the nav policy that gate was fitted to"),
    gate: str = typer.Option("never", help="never, always, random:P, stuck:K, the learned/uncertainty gates, "
                                           "or default (the console's gate, its nav policy and takeover settings)"),
    takeover: Optional[str] = typer.Option(None, help="per-step (the paper's; default) or "
                                                      "sustained[:min=N,after=K,match=M]"),
    episodes: int = typer.Option(100, min=1, help="how many episodes (the pool is cycled if smaller)"),
    seed: int = typer.Option(0, help="same seed, same episodes and same randomness"),
    out: Optional[Path] = typer.Option(None, help="folder for episodes.csv and summary.json"),
    workers: int = typer.Option(1, min=1, help="processes to spread episodes over"),
    ray: str | None = ray_option(),
    rgb_size: int = typer.Option(SimConfig.rgb_width, min=16, max=512, help="policy camera resolution (square)"),
    max_steps: int = typer.Option(SimConfig.max_episode_steps, min=1, help="step limit per episode"),
    record_interventions: Optional[Path] = typer.Option(
        None, help="folder to write every helped step into, with its frame (askhelp interventions show DIR)"),
    helper: str = typer.Option("expert", help="expert, or expert:wrong=P (presses a wrong driving key with "
                                              "probability P)"),
    batch_size: int = typer.Option(DEFAULT_BATCH, "--batch-size", min=1,
                                   help="episodes each worker steps in lockstep (the policies forward once per "
                                        "step for all of them); the results are the same for any value"),
    streams: int = typer.Option(1, min=1, help="with an adaptive gate: the episodes are cut into this many "
                                               "streams of consecutive episodes, each played in order as one "
                                               "robot would, its threshold starting afresh"),
    orders: Optional[int] = typer.Option(None, min=1, help="with an adaptive gate: play the episodes this many "
                                                           "times, each in another seeded order and as one stream "
                                                           "(Table IV's draws; instead of --streams)"),
) -> None:
    """Run episodes headless with the scripted expert as the helper; write CSV and summary."""
    from app.roles.takeover import TakeoverConfig
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import pooled_episodes, split_path
    from app.tools.progress import episode_progress, progress_bar

    if (split is None) == (scenario is None):
        fail("give exactly one of --split NAME or --scenario PATH")
    if orders is not None and streams != 1:
        fail("give at most one of --orders (every episode in each of K orders) and --streams (the episodes cut in K)")
    try:
        path = split_path(split) if split else scenario
        pool = pooled_episodes(path)
        config = replace(SimConfig(), rgb_width=rgb_size, rgb_height=rgb_size, max_episode_steps=max_steps)
        from app.roles.agents import build_agent
        from app.roles.gates import build_gate

        if gate == "default":
            from policies.defaults import with_default_gate

            agent, gate, takeover = with_default_gate(agent, takeover)
        elif gate.startswith("adaptive") and agent is None:
            from policies.defaults import CONSOLE_TAKEOVER, nav_for_gate

            agent, takeover = nav_for_gate(gate), takeover or CONSOLE_TAKEOVER  # the pair and help of its score
        agent = agent or "expert"
        from app.roles.helpers import build_helper

        build_agent(agent, config), build_gate(gate, config), build_helper(helper, config)  # fail fast, before any work
        spec = RunSpec(agent, gate, config, TakeoverConfig.parse(takeover or "per-step"), helper=helper,
                       streams=streams)
        with on_cluster(ray), progress_bar(total=episodes * (orders or 1), desc=f"{agent} / {gate}") as bar:
            _, summary = run_many(pool, episodes, seed, spec, out, workers=workers, progress=episode_progress(bar),
                                  interventions=record_interventions, batch=batch_size, orders=orders)
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        fail(str(exc))
    shown = {k: (round(v, 4) if isinstance(v, float) else v) for k, v in summary.items() if k != "config"}
    typer.echo(json.dumps(shown, indent=2))
    if out:
        typer.echo(f"wrote {out / 'episodes.csv'} and {out / 'summary.json'}")
    if record_interventions:
        from app.episode.interventions import describe

        totals = describe(record_interventions)
        typer.echo(f"wrote {totals['interventions']} interventions ({totals['episodes']} helped episodes) to "
                   f"{record_interventions}")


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
    splits: str = typer.Option("train,val,transfer", help="comma-separated bundled splits (test: sealed, for final "
                                                          "reports only; entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    ray: str | None = ray_option(),
    out: Path = typer.Option(Path("runs/evaluate"), help="one sub-folder per split, plus table.md"),
    card: Optional[Path] = typer.Option(None, help="a checkpoint card (.json) to record the table in"),
) -> None:
    """``run`` over several splits with one agent and gate; a Markdown table and, optionally, the card."""
    from app.roles.agents import build_agent
    from app.roles.gates import build_gate
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import split_episodes
    from app.tools.atomic import write_text_atomic
    from app.tools.progress import episode_progress, progress_bar

    config = SimConfig()
    try:
        build_agent(agent, config), build_gate(gate, config)
        names = [s.strip() for s in splits.split(",") if s.strip()]
        rows = {}
        with on_cluster(ray):
            for name in names:
                pool = split_episodes(name)
                with progress_bar(total=episodes, desc=f"{name}: {agent} / {gate}") as bar:
                    _, summary = run_many(pool, episodes, seed, RunSpec(agent, gate, config), out / name,
                                          workers=workers, progress=episode_progress(bar))
                rows[name] = summary
                typer.echo(f"{name}: success {summary['success']:.3f}  spl {summary['spl']:.3f}", err=True)
    except (ScenarioError, ValueError) as exc:
        fail(str(exc))
    lines = ["| split | episodes | success | SPL | interaction rate | collisions / episode | mean steps |",
             "|---|---|---|---|---|---|---|"]
    for name, s in rows.items():
        lines.append(f"| {name} | {s['n_episodes']} | {s['success']:.3f} | {s['spl']:.3f} | "
                     f"{s['interaction_rate']:.3f} | {s['mean_collisions']:.2f} | {s['mean_steps']:.1f} |")
    cmd = (f"askhelp evaluate --agent {agent} --gate {gate} --splits {','.join(rows)} --episodes {episodes} "
           f"--seed {seed}")
    table = "\n".join(lines)
    write_text_atomic(out / "table.md", f"{table}\n\n`{cmd}`\n")
    typer.echo(table)
    if card is not None:
        data = json.loads(card.read_text()) if card.exists() else {}
        data.setdefault("evaluation", {})[f"{agent} / {gate}"] = {
            "command": cmd,
            "per_split": {k: {m: v[m] for m in ("n_episodes", "success", "spl", "interaction_rate",
                                                  "mean_collisions", "mean_steps")} for k, v in rows.items()},
        }
        write_text_atomic(card, json.dumps(data, indent=2) + "\n")
        typer.echo(f"recorded in {card}")
