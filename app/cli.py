"""The ``askhelp`` command line.

Each command is a thin shell over a library function; errors in user input
(scenario files, gate specs, paths) are printed as one clear message with a
non-zero exit, never as a traceback.
"""

from __future__ import annotations

import contextlib
import json
import logging
import sys
from collections.abc import Iterator
from dataclasses import replace
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from app.batch_priority import BATCH_NICE, NICE_ENV, give_way
from app.cli_options import Given, options_from
from app.console.settings import ConsoleOptions
from app.executors.executor import DEFAULT_BATCH
from app.logs import LEVELS, log_file_beside, setup_logging
from app.scenarios.loader import ScenarioError
from app.sim.config import SimConfig
from policies.gate.ppo_config import GatePPOConfig
from policies.nav.imitation_config import ImitationConfig

log = logging.getLogger("app.cli")  # the same under `python -m app.cli`, where __name__ is __main__

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="askhelp: point-goal navigation that learns when to ask a human for help.")
scenarios_app = typer.Typer(no_args_is_help=True, help="Generate and validate scenario files.")
app.add_typer(scenarios_app, name="scenarios")
study_app = typer.Typer(no_args_is_help=True, help="Study protocols: participants, conditions, counterbalancing.")
app.add_typer(study_app, name="study")
train_app = typer.Typer(no_args_is_help=True, help="Train the navigation policy (and, later, the help gate).")
app.add_typer(train_app, name="train")
interventions_app = typer.Typer(no_args_is_help=True, help="The help the robot got, as data to learn from.")
app.add_typer(interventions_app, name="interventions")


LogLevel = Enum("LogLevel", {name: name for name in LEVELS}, type=str)


def _fail(message: str, code: int = 2) -> None:
    typer.secho(f"error: {message}", fg=typer.colors.RED, err=True)
    raise typer.Exit(code)


RAY_ENV = "ASKHELP_RAY_ADDRESS"


def _ray_option() -> typer.models.OptionInfo:
    return typer.Option(None, "--ray", envvar=RAY_ENV, metavar="auto|local|ADDRESS",
                        help="run on a Ray cluster instead of local processes: auto (the cluster this machine is "
                             "part of), local (start one here) or the head's host:port; needs Ray (the ray extra)")


@contextlib.contextmanager
def _executor(ray: str | None) -> Iterator[None]:
    """The command's fan-out on the Ray cluster ``ray`` names (none: local processes)."""
    if ray is None:
        yield
        return
    from app import executors

    try:
        executor = executors.connect_ray(ray)
    except executors.ExecutorError as exc:
        _fail(str(exc))
    try:
        with executors.using(executor):
            yield
    finally:
        executor.close()


@app.callback()
def _options(
    ctx: typer.Context,
    log_level: LogLevel = typer.Option("info", "--log-level", case_sensitive=False,
                                       help="how much to log (stderr; the console: stdout and <db>.log)"),
    nice: int = typer.Option(BATCH_NICE, "--nice", envvar=NICE_ENV, min=0, max=19,
                             help="how much batch commands (run, train, improve, the tables, fleet-sim, calibrate, "
                                  "evaluate) lower their CPU priority, so a console on the same machine stays "
                                  "quick; 0 keeps it"),
) -> None:
    """askhelp: point-goal navigation that learns when to ask a human for help."""
    setup_logging(log_level.value)
    now = give_way(ctx.invoked_subcommand, nice, program=_as_program)
    if now is not None:
        process, group = now
        log.debug("%s runs at nice %d%s (--nice / %s)", ctx.invoked_subcommand, process,
                  "" if group is None else f" in a session of its own at autogroup nice {group}", NICE_ENV)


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
    ray: str | None = _ray_option(),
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
    from app.progress import episode_progress, progress_bar
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import pooled_episodes, split_path
    from app.takeover import TakeoverConfig

    if (split is None) == (scenario is None):
        _fail("give exactly one of --split NAME or --scenario PATH")
    if orders is not None and streams != 1:
        _fail("give at most one of --orders (every episode in each of K orders) and --streams (the episodes cut in K)")
    try:
        path = split_path(split) if split else scenario
        pool = pooled_episodes(path)
        config = replace(SimConfig(), rgb_width=rgb_size, rgb_height=rgb_size, max_episode_steps=max_steps)
        from app.agents import build_agent
        from app.gates import build_gate

        if gate == "default":
            from app.defaults import with_default_gate

            agent, gate, takeover = with_default_gate(agent, takeover)
        elif gate.startswith("adaptive") and agent is None:
            from app.defaults import CONSOLE_TAKEOVER, nav_for_gate

            agent, takeover = nav_for_gate(gate), takeover or CONSOLE_TAKEOVER  # the pair and help of its score
        agent = agent or "expert"
        from app.helpers import build_helper

        build_agent(agent, config), build_gate(gate, config), build_helper(helper, config)  # fail fast, before any work
        spec = RunSpec(agent, gate, config, TakeoverConfig.parse(takeover or "per-step"), helper=helper,
                       streams=streams)
        with _executor(ray), progress_bar(total=episodes * (orders or 1), desc=f"{agent} / {gate}") as bar:
            _, summary = run_many(pool, episodes, seed, spec, out, workers=workers, progress=episode_progress(bar),
                                  interventions=record_interventions, batch=batch_size, orders=orders)
    except (ScenarioError, ValueError, FileNotFoundError) as exc:
        _fail(str(exc))
    shown = {k: (round(v, 4) if isinstance(v, float) else v) for k, v in summary.items() if k != "config"}
    typer.echo(json.dumps(shown, indent=2))
    if out:
        typer.echo(f"wrote {out / 'episodes.csv'} and {out / 'summary.json'}")
    if record_interventions:
        from app.interventions import describe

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
        _fail(f"no recording at {db}")
    try:
        report = export_interventions(db, out, session)
    except (RecordingError, ValueError, OSError) as exc:
        _fail(str(exc))
    typer.echo(f"{report.interventions} interventions from {report.helped_episodes} helped episodes "
               f"({report.episodes} ended episodes read) written to {out}")
    for why in report.refused:
        typer.echo(f"not exported: {why}", err=True)


@interventions_app.command("show")
def interventions_show(folder: Path = typer.Argument(..., help="an interventions folder")) -> None:
    """What an interventions folder holds: totals, shards and where the help came from."""
    from app.interventions import InterventionError, describe

    try:
        typer.echo(json.dumps(describe(folder), indent=2))
    except InterventionError as exc:
        _fail(str(exc))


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
    from app.sealed import refuse_sealed

    try:  # before any work: the sealed split is neither learned from nor shipped on
        refuse_sealed(split, "shipping (askhelp improve --ship)" if ship else "learning from deployment "
                      "(askhelp improve)")
    except ValueError as exc:
        _fail(str(exc))
    if split in ("val", "transfer"):
        _fail(f"--split {split}: improve learns from where it is deployed; val and transfer are only measured")
    try:
        thresholds = tuple(float(t) for t in stop_check_thresholds.split(",") if t.strip())
    except ValueError:
        _fail(f"--stop-check-thresholds {stop_check_thresholds!r}: expected numbers such as 0.95,0.97")
    if not thresholds or not all(0.0 < t < 1.0 for t in thresholds):
        _fail(f"--stop-check-thresholds {stop_check_thresholds!r}: each threshold must lie between 0 and 1")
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
        _fail(str(exc))
    for row in rows:
        typer.echo(json.dumps(row))
    typer.echo(f"wrote {out / 'improve.csv'}, {out / 'improve.json'} and {out / 'improve.png'}")
    if ship:
        from app.experiments.improve import ship as ship_pair
        from policies.resources import CHECKPOINTS, IMPROVED_GATE, IMPROVED_NAV

        try:
            shipped = ship_pair(loop, CHECKPOINTS, IMPROVED_NAV, IMPROVED_GATE)
        except ValueError as exc:
            _fail(str(exc), code=1)
        typer.echo(f"shipped round {shipped['round']} as {IMPROVED_NAV} and {IMPROVED_GATE} "
                   f"(operating point {shipped['operating_point'] or 'sampled'}) in {CHECKPOINTS}")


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
        _fail("give at most one of --scenario and --split")
    if opts.resume and (opts.scenario or opts.split or opts.protocol or opts.robots):
        _fail("--resume continues a recorded session: it takes no --scenario, --split, --protocol or --robots")
    if opts.protocol and (opts.robots or opts.queue):
        _fail("--protocol sets how many robots a participant looks after and their queue order (its robots: and "
              "queue:): it takes no --robots or --queue")
    from app.allocation import ALLOCATIONS

    if opts.queue not in (None, *ALLOCATIONS):
        _fail(f"--queue must be one of {', '.join(ALLOCATIONS)}, got {opts.queue!r}")
    from app.console.settings import ROBOT_PROCESSES

    if opts.robot_processes not in ROBOT_PROCESSES:
        _fail(f"--robot-processes must be one of {', '.join(ROBOT_PROCESSES)}, got {opts.robot_processes!r}")
    if opts.ray is not None and opts.robot_processes == "off":
        _fail("--ray puts every robot in a Ray actor: it takes no --robot-processes off")
    try:
        setup_logging(stream=sys.stdout, log_file=log_file_beside(opts.db))
        with _executor(opts.ray):
            serve(opts)
    except (ScenarioError, ValueError, OSError, SessionNotRunning, RecordingError) as exc:
        _fail(str(exc))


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
        _fail("give at most one of --steps, --requests and --questionnaires")
    try:
        if questionnaires:
            n = export_questionnaires(str(db), str(out), session, participant, study)
        else:
            n = export_csv(db, out, session, participant, study, per_step=steps, per_request=requests)
    except (FileNotFoundError, ValueError, RecordingError) as exc:
        _fail(str(exc), code=1)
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
        _fail(str(exc), code=1)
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
        _fail(str(exc), code=1)
    try:
        rep = load_replay(store, session, episode, attempt)
    except ReplayError as exc:
        _fail(str(exc))
    finally:
        store.close()
    s = rep.summary()
    typer.echo(f"{rep.episode.episode_id} (session {session}, episode {episode}, attempt {rep.attempt}): "
               f"{s['steps']} steps, {s['human_steps']} by the operator, help asked at {len(s['help_steps'])} step(s)")
    if out:
        files = write_replay(rep, out, every)
        typer.echo(f"wrote {len(files)} file(s) to {out}")
    if not rep.matches:
        _fail("the re-simulated trajectory differs from the recording", code=1)
    typer.echo("trajectory reproduced exactly")


@app.command()
def evaluate(
    agent: str = typer.Option("nav", help="agent spec, as for run"),
    gate: str = typer.Option("never", help="gate spec, as for run"),
    splits: str = typer.Option("train,val,transfer", help="comma-separated bundled splits (test: sealed, for final "
                                                          "reports only; entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    ray: str | None = _ray_option(),
    out: Path = typer.Option(Path("runs/evaluate"), help="one sub-folder per split, plus table.md"),
    card: Optional[Path] = typer.Option(None, help="a checkpoint card (.json) to record the table in"),
) -> None:
    """``run`` over several splits with one agent and gate; a Markdown table and, optionally, the card."""
    from app.agents import build_agent
    from app.atomic import write_text_atomic
    from app.gates import build_gate
    from app.progress import episode_progress, progress_bar
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import split_episodes

    config = SimConfig()
    try:
        build_agent(agent, config), build_gate(gate, config)
        names = [s.strip() for s in splits.split(",") if s.strip()]
        rows = {}
        with _executor(ray):
            for name in names:
                pool = split_episodes(name)
                with progress_bar(total=episodes, desc=f"{name}: {agent} / {gate}") as bar:
                    _, summary = run_many(pool, episodes, seed, RunSpec(agent, gate, config), out / name,
                                          workers=workers, progress=episode_progress(bar))
                rows[name] = summary
                typer.echo(f"{name}: success {summary['success']:.3f}  spl {summary['spl']:.3f}", err=True)
    except (ScenarioError, ValueError) as exc:
        _fail(str(exc))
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
        _fail(f"{len(problems)} problem(s) in {path}", code=1)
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
        _fail(str(exc))
    problems, _, _ = validate_path(proto.scenario_path, **SimConfig().navigability())
    if problems:
        for p in problems:
            typer.secho(p, fg=typer.colors.RED, err=True)
        _fail(f"{path}: scenario: {len(problems)} problem(s) in {proto.model.scenario}", code=1)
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
        _fail(str(exc), code=1)
    try:
        report = build_report(store, study, proto, note, QuestionnaireRecords(store).pages(protocol=study))
        page, table = write_report(report, out)
    except (ReportError, OSError) as exc:
        _fail(str(exc), code=1)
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
        _fail(f"unknown style {style!r}; choose from {', '.join(STYLES)}")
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
        _fail(str(exc))
    ep = eps[episode % len(eps)]
    sim = Simulator()
    sim.load_scene(ep.scene, ep.scene_key)
    sim.set_pose(ep.start[0], ep.start[1], math.radians(ep.start_heading_deg))
    frame = sim.render(width, height)
    sim.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), frame[:, :, ::-1])
    typer.echo(f"wrote {out} ({ep.episode_id})")


@train_app.command("nav")
@options_from(ImitationConfig)
def train_nav(
    given: Given[ImitationConfig],
    stage: str = typer.Option("all", help="bc (behaviour cloning only) or all (bc, then the DAgger rounds)"),
    resume: bool = typer.Option(True, help="skip stages already finished in --work-dir"),
    tiny: bool = typer.Option(False, help="a seconds-long smoke run (tests use it); other options still apply"),
    ray: str | None = _ray_option(),
) -> None:
    """Imitation-learn the navigation policy on the train split (BC, then DAgger)."""
    from policies.nav.imitation import run_imitation, tiny_config

    if stage not in ("bc", "all"):
        _fail("--stage must be bc or all")
    base = ImitationConfig()
    cfg = given.over(tiny_config(base.work_dir, base.out) if tiny else base)
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    try:
        with _executor(ray):
            record = run_imitation(cfg, resume=resume, stage=stage, command=command)
    except ValueError as exc:  # a refusal (the sealed test split) or a bad setting
        _fail(str(exc))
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
    ray: str | None = _ray_option(),
) -> None:
    """PPO on the paper's reward: learn when to ask for help (train split). On a Ray
    cluster (--ray) the --workers rollout workers are actors, one CPU each."""
    from policies.gate.checkpoint import default_gate_path
    from policies.gate.ppo import tiny_gate_config, train_gate

    cfg = given.over(GatePPOConfig())
    if cfg.distance_mode not in ("cumulative", "per_step", "progress_sum"):
        _fail("--distance-mode must be cumulative, per_step or progress_sum")
    out = out or default_gate_path(cfg.lambda_h)
    work_dir = work_dir or Path(f"runs/train-gate-lh{cfg.lambda_h:g}")
    if tiny:
        cfg = given.over(tiny_gate_config(cfg.lambda_h, str(work_dir), str(out), cfg.nav_checkpoint))
    else:
        cfg = replace(cfg, out=str(out), work_dir=str(work_dir))
    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    from app.executors import ExecutorError

    try:
        with _executor(ray):
            record = train_gate(cfg, resume=resume, command=command)
    except (ValueError, ExecutorError) as exc:
        _fail(str(exc))
    last = record["history"][-1] if record["history"] else {}
    typer.echo(json.dumps({"checkpoint": str(out), "steps": record["steps"], "wall_time_s": record["wall_time_s"],
                           "last_iteration": last}))


@train_app.command("novelty")
def train_novelty(
    episodes: int = typer.Option(150, min=1, help="train-split episodes driven by the nav policy"),
    seed: int = typer.Option(0),
    workers: int = typer.Option(1, min=1, help="processes to drive the episodes in (the fit is the same)"),
    ray: str | None = _ray_option(),
) -> None:
    """Fit the novelty gate's statistics (train-split embeddings of the nav policy)."""
    from policies.gate.novelty import fit_from_train_split

    try:
        with _executor(ray):
            typer.echo(json.dumps(fit_from_train_split(episodes, seed, workers=workers)))
    except ValueError as exc:
        _fail(str(exc))


@app.command()
def table1(
    split: str = typer.Option("val", help="the bundled split reported on (test: sealed, for final reports only; "
                                          "entered in results/test-ledger.csv)"),
    episodes: int = typer.Option(200, min=1),
    seed: int = typer.Option(0),
    workers: int = typer.Option(2, min=1),
    out: Path = typer.Option(Path("results"), help="table1.csv, table1.md, pareto.csv, pareto.png, runs/"),
    sweeps: bool = typer.Option(True, help="also sweep the random, entropy and novelty gates (Pareto plot)"),
    ray: str | None = _ray_option(),
) -> None:
    """The paper's Table I from the committed checkpoints, plus the Pareto plot."""
    from app.experiments.table1 import build_table1

    try:
        with _executor(ray):
            result = build_table1(split, episodes, seed, workers, out, sweeps)
    except ValueError as exc:
        _fail(str(exc))
    typer.echo(result["table_md"])
    if "comparison_md" in result:
        typer.echo("\n" + result["comparison_md"])
        typer.echo("\n" + result["sweep_comparison_md"])
    typer.echo("\n" + result["monotonic_md"])


_T_SWITCH = typer.Option(None, "--t-switch", help="seconds a handover costs the operator (default: the KLM "
                                                   "estimate, 3.1): operator time is recomputed from each episode's "
                                                   "recorded handovers and actions, nothing replayed; the table is "
                                                   "written as ...-tswitchS")
_T_ACTION = typer.Option(None, "--t-action", help="seconds each helper action costs (default 0.53); as --t-switch")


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
    ray: str | None = _ray_option(),
    t_switch: Optional[float] = _T_SWITCH,
    t_action: Optional[float] = _T_ACTION,
) -> None:
    """Table II: every gate swept over its knob, compared at matched operator time."""
    from app.experiments.table2 import build_table2
    from app.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        with _executor(ray):
            result = build_table2(split, episodes, seed, workers, out,
                                  families=tuple(f.strip() for f in families.split(",") if f.strip()), model=model)
    except ValueError as exc:
        _fail(str(exc))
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
    ray: str | None = _ray_option(),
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
        _fail(f"--robots wants whole numbers separated by commas, got {robots!r}")
    room = None
    if operators is not None:
        try:
            room = sorted({int(k) for k in operators.split(",") if k.strip()})
        except ValueError:
            _fail(f"--operators wants whole numbers separated by commas, got {operators!r}")
        allocs = [a.strip() for a in allocation.split(",") if a.strip()]
        bad = [a for a in allocs if a not in ALLOCATIONS]
        if not room or min(room) < 1 or bad or not allocs:
            _fail(f"--operators: counts from 1; --allocation: {', '.join(ALLOCATIONS)}"
                  + (f" (not {', '.join(bad)})" if bad else ""))
        if not sizes or max(sizes) > episodes or min(sizes) < 1:
            _fail(f"--robots: from 1 to --episodes ({episodes}): every robot needs an episode")
    elif not sizes or not all(1 <= k <= 64 for k in sizes):
        _fail(f"--robots: fleet sizes from 1 to 64 (the console itself serves up to {MAX_ROBOTS})")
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
        with _executor(ray):
            if room is not None:
                _fleet_room(runs, room, sizes, allocs, split, agent, episodes, seed, workers, out, times, shift_h,
                            resamples)
                return
            rows = fleet_table(runs, sizes, split, agent, episodes, seed, workers, out, times)
    except (ScenarioError, ValueError) as exc:
        _fail(str(exc))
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
    ray: str | None = _ray_option(),
) -> None:
    """Label states of the nav policy's own episodes by playing both futures (alone; the
    expert helping now, then alone), then fit P(success alone) and P(success helped)."""
    from policies.gate.counterfactual_labels import LabelConfig
    from policies.gate.counterfactual_train import train_counterfactual

    command = "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == ["train"] else None
    try:
        with _executor(ray):
            card = train_counterfactual(out, work_dir, workers, LabelConfig(help_steps, stride, True, nav),
                                        train_episodes, deploy_episodes, command=command)
    except ValueError as exc:
        _fail(str(exc))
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
    ray: str | None = _ray_option(),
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
        from app.sealed import refuse_sealed_episodes
        from policies.gate.counterfactual_labels import deploy_halves

        refuse_sealed_episodes([ep for half in deploy_halves() for ep in half], "calibration")  # before any work
        load_risk(path)
        card = json.loads(path.with_suffix(".json").read_text())
        nav = card.get("nav", "nav.pt")
        with _executor(ray):
            cal = run_calibration(path, nav, work_dir, THRESHOLDS, episodes, seed, workers=workers, command=command)
    except (ValueError, OSError) as exc:
        _fail(str(exc))
    import numpy as np

    from policies.gate.conformal import crc_threshold

    for row in cal["per_threshold"]:
        typer.echo(f"ask > {row['ask']:<6g} success {row['success']:.3f}  operator {row['operator_seconds_per_episode']:.1f} s/ep")
    for target in (0.85, 0.90, 0.95):
        tau, _ = crc_threshold(cal["thresholds"], np.asarray(cal["success"]), target)
        typer.echo(f"calibrated:{target:g} -> " + ("not certifiable on this grid" if tau is None else f"ask > {tau:g}"))
    typer.echo(f"wrote {calibration_path(path)}")
    if default:
        from app.atomic import write_text_atomic
        from app.experiments.calibration import against_default

        verdict = against_default(cal, work_dir, workers=workers)
        write_text_atomic(calibration_path(path).with_name(path.stem + "-vs-default.json"),
                          json.dumps(verdict, indent=1) + "\n")
        typer.echo(json.dumps(verdict, indent=1))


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
    ray: str | None = _ray_option(),
    t_switch: Optional[float] = _T_SWITCH,
    t_action: Optional[float] = _T_ACTION,
) -> None:
    """Table III: the counterfactual gate against every other gate and random takeovers with
    the same nav policy, operator time to reach 0.90 with paired intervals, and calibrated:T."""
    from app.experiments.table3 import build_table3
    from app.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        with _executor(ray):
            build_table3(split, episodes, seed, workers, out,
                         families=tuple(f.strip() for f in families.split(",") if f.strip()), robustness=robustness,
                         cached_only=cached_only, draw_zero_first=draw_zero_first, model=model)
    except (ScenarioError, ValueError) as exc:
        _fail(str(exc))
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
    ray: str | None = _ray_option(),
    t_switch: Optional[float] = _T_SWITCH,
    t_action: Optional[float] = _T_ACTION,
) -> None:
    """Table IV: adaptive gates against their success targets, paired with random takeovers
    and the best fixed threshold in hindsight at the same success, and split conformal."""
    from app.experiments.table4 import build_table4
    from app.metrics import model_suffix, operator_model

    try:
        model = operator_model(t_switch, t_action)
        wanted = tuple(float(t) for t in targets.split(",") if t.strip())
        with _executor(ray):
            build_table4(split, episodes, seed, orders, workers, out,
                         score_names=tuple(x.strip() for x in scores.split(",") if x.strip()), targets=wanted,
                         cached_only=cached_only, model=model)
    except (ScenarioError, ValueError) as exc:
        _fail(str(exc))
    typer.echo((out / f"table4-{split}{model_suffix(model)}.md").read_text())


_as_program = False
"""Whether this process is the ``askhelp`` command (main), not a caller of ``app``."""


def main() -> None:
    global _as_program
    _as_program = True
    app()


if __name__ == "__main__":
    main()
