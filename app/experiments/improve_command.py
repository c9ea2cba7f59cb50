"""What ``askhelp improve`` does, apart from parsing: its options, the refusals that come
before any work (the sealed split is neither learned from nor shipped on; val and
transfer are only measured), the loop's settings, the rounds run (or a run restored from
its results and continued), and what is said of them, ``--ship`` last.

:class:`ImproveOptions` is read when the command line is built, so the loop itself
(:mod:`app.experiments.improve`) is imported only on use.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from app.tools.setting_field import setting

if TYPE_CHECKING:
    from app.experiments.improve import Improve, ImproveConfig

MEASURED_ONLY = ("val", "transfer")
"""Splits improve measures on and never deploys to: learning there would leave no held-out figure."""


@dataclass(frozen=True)
class ImproveOptions:
    """Every option of ``askhelp improve``; :func:`improve_config` makes the loop's settings of them."""

    rounds: int = setting(3, "deploy / learn rounds after round 0 (what ships)", min=1)
    split: str = setting("deploy", "where the robot is deployed and helped (never val, transfer or test)")
    gate: str = setting("default", "the learned gate deployed first (default: the console's, with the nav policy "
                                   "it reads)")
    nav: str | None = setting(None, "the nav checkpoint deployed first (default: the one the gate was fitted to with "
                                    "--gate default, else the frozen nav.pt)")
    takeover: str | None = setting(None, "how help lasts (default: the default gate's, else per-step)")
    episodes_per_round: int = setting(200, "deploy episodes per round, each used once", min=1)
    refit_steps: int = setting(100_000, "PPO steps re-fitting the gate to each new nav policy", min=1)
    refit_lambda_h: float | None = setting(None, "lambda_h of the re-fit's reward (default: the one on the gate's "
                                                 "card)", min=0.0)
    stop_check: bool = setting(False, "every round's gate also asks when the nav policy would stop short of the "
                                      "goal, and is re-fitted so (README, \"Three rounds on deploy\")")
    stop_check_thresholds: str = setting("0.95,0.97", "with --stop-check, the greedy ask thresholds tried on deploy "
                                                      "beyond 0.9, comma-separated")
    finetune_from: str = setting("previous", "each round fine-tunes the last round's nav policy (previous) or round "
                                             "0's (round0) on all the data so far")
    nav_selection_episodes: int = setting(0, "keep a round's fine-tune only if, alone, it succeeds at least as often "
                                             "as the last round's nav policy on this many deploy episodes (0: always "
                                             "keep)", min=0)
    workers: int = setting(2, "processes for the runs and the rollouts", min=1)
    work_dir: Path = setting(Path("runs/improve"), "per-round checkpoints, cards, data; resumes")
    out: Path = setting(Path("results"), "where improve.csv, improve.json and improve.png go")
    restore_from: Path | None = setting(None, "start an empty --work-dir from a run's --out folder (its improve.json "
                                              "and rounds/), collecting its deployments again, and continue that run")
    tiny: bool = setting(False, "a minutes-long smoke run (tiny budgets everywhere)")
    ship: bool = setting(False, "then copy the last round's pair into the package's checkpoints as the default, if "
                                "it is better on deploy than round 0 (README)")


def stop_check_thresholds(text: str) -> tuple[float, ...]:
    """``--stop-check-thresholds``: probabilities of asking, comma-separated, each strictly
    between 0 and 1 (a greedy gate's ask threshold)."""
    try:
        thresholds = tuple(float(t) for t in text.split(",") if t.strip())
    except ValueError:
        raise ValueError(f"--stop-check-thresholds {text!r}: expected numbers such as 0.95,0.97") from None
    if not thresholds or not all(0.0 < t < 1.0 for t in thresholds):
        raise ValueError(f"--stop-check-thresholds {text!r}: each threshold must lie between 0 and 1")
    return thresholds


def improve_config(options: ImproveOptions) -> ImproveConfig:
    """The loop's settings for ``options``, refusing (ValueError) a split improve may not
    deploy to before any work is done."""
    from app.experiments.improve import ImproveConfig, tiny_improve_config
    from app.tools.sealed import refuse_sealed

    o = options
    refuse_sealed(o.split, "shipping (askhelp improve --ship)" if o.ship else "learning from deployment "
                  "(askhelp improve)")
    if o.split in MEASURED_ONLY:
        raise ValueError(f"--split {o.split}: improve learns from where it is deployed; val and transfer are only "
                         f"measured")
    cfg = ImproveConfig(rounds=o.rounds, split=o.split, gate=o.gate, nav=o.nav or "", takeover=o.takeover,
                        episodes_per_round=o.episodes_per_round, refit_steps=o.refit_steps,
                        refit_lambda_h=o.refit_lambda_h, stop_check=o.stop_check,
                        stop_check_thresholds=stop_check_thresholds(o.stop_check_thresholds),
                        finetune_from=o.finetune_from, nav_selection_episodes=o.nav_selection_episodes,
                        workers=o.workers, work_dir=str(o.work_dir), out=str(o.out))
    return tiny_improve_config(cfg) if o.tiny else cfg


def improve(options: ImproveOptions, command: str | None = None) -> Iterator[str]:
    """Run the rounds now (ValueError, ScenarioError, FileNotFoundError: input that makes no
    run), and return what to print: each round's row and the files written, then, with
    ``ship``, the pair shipped. The shipping is done as those lines are read, after the
    rows are out; a pair that is not shipped raises ValueError there (why it was not)."""
    from app.experiments.improve import Improve

    loop = Improve(improve_config(options), command=command)
    if options.restore_from is not None:
        from app.experiments.improve_restore import restore

        restore(loop, options.restore_from)
    return improved(loop, loop.run(), options)


def improved(loop: Improve, rows: list[dict], options: ImproveOptions) -> Iterator[str]:
    """What ``improve`` says of a finished run, and the shipping ``options.ship`` asks for."""
    for row in rows:
        yield json.dumps(row)
    out = options.out
    yield f"wrote {out / 'improve.csv'}, {out / 'improve.json'} and {out / 'improve.png'}"
    if options.ship:
        from app.experiments.improve import ship
        from policies.resources import CHECKPOINTS, IMPROVED_GATE, IMPROVED_NAV

        shipped = ship(loop, CHECKPOINTS, IMPROVED_NAV, IMPROVED_GATE)
        yield (f"shipped round {shipped['round']} as {IMPROVED_NAV} and {IMPROVED_GATE} "
               f"(operating point {shipped['operating_point'] or 'sampled'}) in {CHECKPOINTS}")
