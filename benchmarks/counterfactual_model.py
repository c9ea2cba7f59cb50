"""How well the shipped counterfactual model ranks what it predicts, on the labelled
episodes its fit held out (train and deploy's label scenes; never a reported split).

    python benchmarks/counterfactual_model.py [--work-dir runs/train-counterfactual]

Reads the labels ``askhelp train counterfactual`` collected (rerunning that command makes
them again if the work folder is gone), takes the same held-out episodes as the fit
(``FitConfig.holdout`` with its seed), and writes
``benchmarks/results/counterfactual_model.json``: ROC AUC of the predicted risk for the
states that fail alone, and of the predicted value of help for the states where help
changed the outcome (Mann-Whitney U over the two groups), with the counts behind them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from scipy.stats import mannwhitneyu

from app.tools.atomic import write_text_atomic
from policies.gate.counterfactual_gate import COUNTERFACTUAL_GATE
from policies.gate.counterfactual_labels import label_plan, load_labels
from policies.gate.risk_model import FitConfig, load_risk, thetas
from policies.resources import CHECKPOINTS


def auc(positive: np.ndarray, score: np.ndarray) -> float:
    """P(score of a positive > score of a negative), ties counting half."""
    u = mannwhitneyu(score[positive], score[~positive], alternative="two-sided").statistic
    return float(u / (positive.sum() * (~positive).sum()))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work-dir", type=Path, default=Path("runs/train-counterfactual"))
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/counterfactual_model.json"))
    args = ap.parse_args()
    card = json.loads((CHECKPOINTS / COUNTERFACTUAL_GATE).with_suffix(".json").read_text())
    lab = card["labels"]
    data = load_labels(args.work_dir, label_plan(lab["train_episodes"], lab["deploy_episodes"], lab["plan_seed"]))
    fit = FitConfig(**card["training"]["fit"])
    episodes = np.unique(data["episode_index"])
    rng = np.random.default_rng(fit.seed)  # the draw fit() made
    held = rng.choice(episodes, size=max(1, int(round(fit.holdout * len(episodes)))), replace=False)
    keep = np.isin(data["episode_index"], held) & (data["handback"] == 0)
    net = load_risk(CHECKPOINTS / COUNTERFACTUAL_GATE)
    with torch.no_grad():
        p = net.probs(thetas(data, net.cfg.inputs)[torch.from_numpy(keep)]).numpy()
    alone, helped = data["alone"][keep], data["helped"][keep]
    saves, spoils = (helped == 1) & (alone == 0), (helped == 0) & (alone == 1)
    result = {"checkpoint": COUNTERFACTUAL_GATE, "held_out_episodes": int(len(held)), "states": int(keep.sum()),
              "fail_alone": int((alone == 0).sum()), "help_saves": int(saves.sum()), "help_spoils": int(spoils.sum()),
              "auc_risk_for_failing_alone": round(auc(alone == 0, 1 - p[:, 0]), 3),
              "auc_value_for_help_saving": round(auc(saves, p[:, 1] - p[:, 0]), 3),
              "value_quantiles_10_50_90": np.quantile(p[:, 1] - p[:, 0], [0.1, 0.5, 0.9]).round(3).tolist(),
              "command": "python benchmarks/counterfactual_model.py"}
    write_text_atomic(args.out, json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
