"""``askhelp train counterfactual``: label states by playing both futures, then fit the model.

Both stages resume: the labels are kept one shard per episode in the work folder, and the
fit (a few minutes) is rerun from the labels. The card records what the labels cost (the
simulated steps and the seconds the collection took, summed over resumed sessions), so
the cost of a counterfactual gate is as visible as its figures.
"""

from __future__ import annotations

import logging
import time
from dataclasses import asdict
from pathlib import Path

from app.tools.progress import progress_bar
from policies.gate.counterfactual_labels import LabelConfig, collect, label_plan, load_labels, summary
from policies.gate.risk_model import FitConfig, RiskNetConfig, fit, save_risk

log = logging.getLogger(__name__)

TRAIN_EPISODES, DEPLOY_EPISODES, PLAN_SEED = 60, 150, 0
"""The labelled episodes: train's, and deploy's label scenes (never a reported split)."""


def train_counterfactual(out: Path, work: Path, workers: int = 2, labels: LabelConfig = LabelConfig(),
                         train_episodes: int = TRAIN_EPISODES, deploy_episodes: int = DEPLOY_EPISODES,
                         fit_cfg: FitConfig = FitConfig(), command: str | None = None) -> dict:
    plan = label_plan(train_episodes, deploy_episodes, PLAN_SEED)
    with progress_bar(total=len(plan), desc="labels") as bar:
        cost = collect(plan, labels, work, workers=workers, progress=bar.update)
    data = load_labels(work, plan)
    t0 = time.monotonic()
    net, record = fit(data, RiskNetConfig(help_steps=labels.help_steps), fit_cfg)
    fit_s = time.monotonic() - t0
    card = {"nav": labels.nav, "labels": {**asdict(labels), **summary(data),
                                          "train_episodes": train_episodes, "deploy_episodes": deploy_episodes,
                                          "plan_seed": PLAN_SEED},
            "cost": {**cost, "fit_seconds": round(fit_s, 1),
                     "total_minutes": round((cost["collection_seconds"] + fit_s) / 60, 1)},
            "shipped": {"nav": labels.nav},  # the nav policy it reads: what naming this gate drives with
            "command": command}
    save_risk(net, out, record, card)
    log.info("labels: %d states from %d episodes; collection %.1f min, fit %.1f min",
             card["labels"]["states"], card["labels"]["episodes"], cost["collection_seconds"] / 60, fit_s / 60)
    return card
