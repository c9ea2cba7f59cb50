"""``askhelp improve``: deploy, get help, learn from it, ask less.

Each round deploys the current nav policy and gate on fresh episodes of the deploy
split with the scripted expert as the helper, and records every helped step
(app.episode.interventions). The nav policy is then fine-tuned on the train data plus every
intervention so far (HG-DAgger: the states where help was given, labelled with the
helper's action; policies.nav.finetune), the gate is re-fitted to the new nav policy by
PPO on the deploy split (where it works; starting from the previous gate's weights,
with the settings on its card), and both are measured: on val (200 episodes, seed 0, as Table I) the autonomous
nav policy and the gate with its takeovers, on train the autonomous nav policy. Round 0
measures what ships. Val is only measured, never trained or selected on.

Every stage records its result in ``WORK/state.json`` once complete, so a killed run
continues at the stage it was in (a half-written deployment is collected again; the
gate's PPO resumes from its last iteration). Each finished round's weights also go to
``OUT/rounds/round-K/``, from which another machine can continue the run
(app.experiments.improve_restore).

The rooms, each importing only those above it in this list:

- ``config``: the settings (:class:`ImproveConfig`) and the smoke run's budgets;
- ``refit``: round 0's pair, a round's gate as it is run, the PPO settings of its re-fit;
- ``table``: ``improve.csv``'s columns and rows, with their intervals over episodes;
- ``results``: what a run leaves in ``--out``, and :func:`rewrite_results`;
- ``loop``: :class:`Improve`, the rounds and their stages;
- ``shipping``: the shipping rule and :func:`ship`.

The names below are the loop's public face; the command line, the restore and the tests
import them from here.
"""

from __future__ import annotations

from app.experiments.improve.config import FINETUNE_FROM, ImproveConfig, tiny_improve_config
from app.experiments.improve.loop import Improve
from app.experiments.improve.refit import card_ppo_settings, gate_spec, refit_config, resolve_round0
from app.experiments.improve.results import (
    BUNDLE,
    ROUND_FILES,
    bundle_episodes,
    bundle_round,
    plot_rounds,
    portable,
    portable_csv,
    rewrite_results,
    round_fingerprints,
    write_table,
)
from app.experiments.improve.shipping import (
    better_on_deploy,
    better_than_round0,
    deploy_figures,
    held_on_deploy,
    ship,
)
from app.experiments.improve.table import (
    CSV_FIELDS,
    EVAL_KEPT,
    INTERVAL_FIELDS,
    INTERVAL_SOURCES,
    point_label,
    recorded_episodes,
    table_rows,
)

__all__ = [
    "BUNDLE", "CSV_FIELDS", "EVAL_KEPT", "FINETUNE_FROM", "INTERVAL_FIELDS", "INTERVAL_SOURCES", "ROUND_FILES",
    "Improve", "ImproveConfig", "better_on_deploy", "better_than_round0", "bundle_episodes", "bundle_round",
    "card_ppo_settings", "deploy_figures", "gate_spec", "held_on_deploy", "plot_rounds", "point_label", "portable",
    "portable_csv", "recorded_episodes", "refit_config", "resolve_round0", "rewrite_results", "round_fingerprints",
    "ship", "table_rows", "tiny_improve_config", "write_table",
]
