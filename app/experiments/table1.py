"""The paper's Table I on askhelp's splits, and the success / interaction-rate Pareto plot.

Every row runs the same episodes with the same seeds (``select_episodes(split, n, seed)``)
through the headless runner, the frozen nav policy driving and the scripted expert
helping. Each run is cached under ``OUT/runs/<name>/`` (:mod:`app.experiments.cached_runs`:
keyed by the split and every file the policies read), so an interrupted table resumes
and a finished one is rebuilt from the files.

Baselines are swept over their thresholds: ``random:P`` directly over P; the entropy and
novelty gates over thresholds placed at quantiles of their scores on train-split episodes,
so that each sweep point targets an interaction rate.

The λ_h sweep (SWEEP_LAMBDAS, gates trained with the shipped PPO settings on train) adds a
Table I row per checkpoint present, a comparison with random help at each learned gate's
own rate wherever that rate is at most COMPARE_RATE (:mod:`app.experiments.table1_comparisons`),
and whether the interaction rate falls monotonically with λ_h.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
from pathlib import Path

import numpy as np
from tqdm import tqdm

from app.episode.loop import EpisodeRun
from app.experiments.cached_runs import PoolRuns
from app.experiments.table1_comparisons import COMPARE_RATE as COMPARE_RATE
from app.experiments.table1_comparisons import (
    MATCHED_DRAWS,
    RANDOM_RATES,
    TARGET_RATES,
    Curves,
    Row,
    matched_comparison,
    matched_draws,
    matched_md,
    sweep_comparison,
    swept_curves,
    table_row,
)
from app.experiments.table1_comparisons import signed as signed
from app.measures import metrics
from app.measures.intervals import Interval, bootstrap_reading, run_interval
from app.roles.gates import DecidedGate
from app.roles.protocols import Proposal
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic
from app.tools.progress import progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.gate.checkpoint import default_gate_path
from policies.gate.gates import NOVELTY_STATS, NoveltyGate
from policies.nav.checkpoint import DEFAULT_CHECKPOINT
from policies.resources import shown_path

LAMBDAS = (0.0, 0.5, 1.0)
SWEEP_LAMBDAS = (2.0, 4.0, 8.0, 16.0)
"""The λ_h sweep to the paper's low interaction rates: a Table I row each, after LAMBDAS, when
its checkpoint (``default_gate_path``) exists."""
PAPER = {0.0: {"spl": 0.944, "success": 0.959, "interaction_rate": 0.714},
         0.5: {"spl": 0.786, "success": 0.906, "interaction_rate": 0.300},
         1.0: {"spl": 0.510, "success": 0.622, "interaction_rate": 0.126}}
"""The paper's Table I (its own environment), beside ours on the plot."""
PAPER_AUTONOMOUS_SUCCESS = 0.523


def calibrate_thresholds(episodes: int = 40, seed: int = 1, split: str = "train") -> dict[str, list[float]]:
    """Thresholds at the (1 - r) quantiles of train-split scores, r in TARGET_RATES. A
    calibration: the sealed test split is refused (app.tools.sealed), before any work."""
    refuse_sealed(split, "calibration (the baselines' thresholds)")
    pool = split_episodes(split)
    refuse_sealed_episodes(pool, "calibration (the baselines' thresholds)")  # by label: a copy elsewhere too
    from policies.nav.agent import build_nav_agent

    cfg = SimConfig()
    agent = build_nav_agent(None, cfg)
    novelty = NoveltyGate(1.0) if NOVELTY_STATS.exists() else None
    entropy_scores: list[float] = []
    novelty_scores: list[float] = []

    def score(proposal: Proposal) -> None:  # what the baselines would threshold, while never asking
        entropy_scores.append(metrics.action_entropy(proposal.action_probs))
        if novelty is not None:
            novelty_scores.append(novelty.score(proposal.features))

    rec = DecidedGate(record=score)
    env = PointNavEnv(pool[:1], cfg)
    for ep, s in select_episodes(pool, episodes, seed):
        run = EpisodeRun(env, ep, s, agent, rec)
        while not run.done:
            run.decide()
            run.execute(None)
    env.close()
    out = {"entropy": [round(float(np.quantile(entropy_scores, 1 - r)), 4) for r in TARGET_RATES]}
    if novelty_scores:
        out["novelty"] = [round(float(np.quantile(novelty_scores, 1 - r)), 4) for r in TARGET_RATES]
    return out


def _cached_thresholds(path: Path) -> dict[str, list[float]]:
    """The thresholds set on train, recomputed only when the nav policy or the novelty
    statistics they were set with change."""
    key = {"nav_sha1": hashlib.sha1(DEFAULT_CHECKPOINT.read_bytes()).hexdigest(),
           "novelty_sha1": hashlib.sha1(NOVELTY_STATS.read_bytes()).hexdigest() if NOVELTY_STATS.exists() else None}
    if path.exists():
        saved = json.loads(path.read_text())
        if saved.get("key") == key:
            return saved["thresholds"]
    thresholds = calibrate_thresholds()
    write_text_atomic(path, json.dumps({"key": key, "thresholds": thresholds}, indent=2) + "\n")
    return thresholds


def _lambdas() -> tuple[float, ...]:
    """Table I's λ_h in order: LAMBDAS, then the sweep's gates whose checkpoints exist."""
    return LAMBDAS + tuple(lam for lam in SWEEP_LAMBDAS if default_gate_path(lam).exists())


def _run_count(sweeps: bool, n_lambdas: int | None = None) -> int:
    """How many runs the table makes (the sweeps assume every threshold family is set and
    every learned gate but λ_h = 0.5, whose draws are counted apart, passes SCREEN_RATE)."""
    n = len(_lambdas()) if n_lambdas is None else n_lambdas
    if not sweeps:
        return 1 + n
    return (1 + n + (MATCHED_DRAWS - 1) + MATCHED_DRAWS + len(RANDOM_RATES) + 2 * len(TARGET_RATES)
            + (n - 1) * (2 * MATCHED_DRAWS - 1))


def monotonic_rates(lambdas: tuple[float, ...], rates: list[float]) -> dict:
    """Whether the interaction rate falls strictly with λ_h, and each step where it does not."""
    steps = list(zip(lambdas, rates))
    not_falling = [{"from_lambda_h": a, "to_lambda_h": b, "from_rate": ra, "to_rate": rb}
                   for (a, ra), (b, rb) in zip(steps, steps[1:]) if rb >= ra]
    return {"lambda_h": list(lambdas), "interaction_rate": list(rates), "falls_monotonically": not not_falling,
            "not_falling": not_falling}


def _monotonic_md(mono: dict) -> str:
    rates = ", ".join(f"{r:.3f}" for r in mono["interaction_rate"])
    lams = ", ".join(f"{lam:g}" for lam in mono["lambda_h"])
    if mono["falls_monotonically"]:
        verdict = "yes, at every step"
    else:
        verdict = "no: " + "; ".join(f"from λ_h={s['from_lambda_h']:g} ({s['from_rate']:.3f}) to "
                                     f"λ_h={s['to_lambda_h']:g} ({s['to_rate']:.3f}) it does not fall"
                                     for s in mono["not_falling"])
    return (f"Interaction rate of the Table I rows against λ_h ({lams}): {rates}. "
            f"Falls monotonically with λ_h: {verdict}.")


def build_table1(split: str = "val", episodes: int = 200, seed: int = 0, workers: int = 2,
                 out: Path = Path("results"), sweeps: bool = True) -> dict:
    """Table I on ``split`` from the runs in ``OUT/runs/`` (each played if missing):
    ``table1.{csv,md,json}``, and with ``sweeps`` the comparisons, ``pareto.csv`` and
    ``pareto.png``."""
    lambdas = _lambdas()
    with progress_bar(total=_run_count(sweeps, len(lambdas)), desc="table1 runs", unit="run") as bar:
        return _build_table1(split, episodes, seed, workers, out, sweeps, bar, lambdas)


def _build_table1(split: str, episodes: int, seed: int, workers: int, out: Path, sweeps: bool, bar: tqdm,
                  lambdas: tuple[float, ...]) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    runs = PoolRuns(out / "runs", split_episodes(split), split, episodes, seed, workers, bar)
    baseline = table_row(runs, "autonomous", "never")
    learned = [table_row(runs, f"learned-lh{lam:g}", f"learned:{shown_path(default_gate_path(lam))}")
               for lam in lambdas]
    table = _table_rows(baseline, lambdas, learned)
    with atomic_write(out / "table1.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=TABLE_FIELDS)
        w.writeheader()
        for r in table:
            w.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items()})
    result = {"split": split, "episodes": episodes, "seed": seed, "table": table, "table_md": _table_md(table),
              "intervals": INTERVALS_NOTE}
    result["monotonic"] = monotonic_rates(lambdas, [r.summary["interaction_rate"] for r in learned])
    result["monotonic_md"] = _monotonic_md(result["monotonic"])
    if sweeps:
        result.update(_pareto(runs, out, baseline, lambdas, learned))
        text = "\n\n".join([result["table_md"], result["comparison_md"], result["sweep_comparison_md"],
                             result["monotonic_md"]])
    else:
        text = result["table_md"] + "\n\n" + result["monotonic_md"]
    write_text_atomic(out / "table1.md", text + "\n")
    write_text_atomic(out / "table1.json", json.dumps(result, indent=2, default=float) + "\n")
    return result


def _table_rows(baseline: Row, lambdas: tuple[float, ...], learned: list[Row]) -> list[dict]:
    """The autonomous row, then one per λ_h: SPL, success, interaction rate and ξ, each with its interval."""
    base_success = baseline.summary["success"]
    table = [{"lambda_h": "autonomous", **_row_figures(baseline), "xi": "", "xi_lo": "", "xi_hi": ""}]
    for lam, row in zip(lambdas, learned):
        s = row.summary
        xi = _xi_interval(row, baseline)
        table.append({"lambda_h": lam, **_row_figures(row),
                      "xi": metrics.efficiency(s["success"], base_success, s["interaction_rate"]),
                      "xi_lo": xi.lo, "xi_hi": xi.hi})
    return table


def _table_md(table: list[dict]) -> str:
    md = ["| λ_h | SPL ↑ | Success ↑ | Interaction rate ↓ | ξ ↑ |", "|---|---|---|---|---|"]
    for r in table[1:]:
        md.append(f"| {r['lambda_h']:g} | {_iv(r, 'spl').text()} | {_iv(r, 'success').text()} | "
                  f"{_iv(r, 'interaction_rate').text()} | {_iv(r, 'xi').text()} |")
    md.append(f"| autonomous | {_iv(table[0], 'spl').text()} | {_iv(table[0], 'success').text()} | "
              f"{table[0]['interaction_rate']:.3f} | — |")
    md += ["", INTERVALS_MD]
    return "\n".join(md)


TABLE_FIELDS = ["lambda_h", "spl", "spl_lo", "spl_hi", "success", "success_lo", "success_hi", "interaction_rate",
                "interaction_rate_lo", "interaction_rate_hi", "xi", "xi_lo", "xi_hi"]
"""``table1.csv``: each figure with its 95 % interval over episodes beside it."""
INTERVALS_NOTE = ("95 % percentile bootstrap over episodes (app.measures.intervals: 10,000 resamples, seed 0); ξ re-read "
                  "from the gate's and the autonomous run's episodes resampled together; comparisons paired over "
                  "the same episodes (episode_id, seed), each gate's draws pooled per episode (its mean over the "
                  "draws), so the interval covers the episodes' spread and the SE the draws'")
INTERVALS_MD = ("Intervals: 95 % percentile bootstrap over the episodes (10,000 resamples, seed 0; "
                "`app/measures/intervals.py`); ξ from the gate's and the autonomous run's episodes resampled together.")


def _row_figures(row: Row) -> dict:
    """A run's SPL, success and interaction rate, each with its interval over episodes."""
    eps = row.episodes()
    out = {}
    for key in ("spl", "success", "interaction_rate"):
        iv = run_interval(eps, key)
        out.update({key: row.summary[key], f"{key}_lo": iv.lo, f"{key}_hi": iv.hi})
    return out


def _xi_interval(row: Row, baseline: Row) -> Interval:
    """ξ = (success − autonomous success) / interaction rate, re-read on episodes resampled
    together for both runs (the same episodes: the gain is paired)."""
    def xi(f):
        v = metrics.efficiency(f["gate"]["success"], f["autonomous"]["success"], f["gate"]["interaction_rate"])
        return None if math.isnan(v) else v

    return bootstrap_reading(xi, {"gate": row.episodes(), "autonomous": baseline.episodes()},
                             ("success", "interaction_rate"))


def _iv(r: dict, key: str) -> Interval:
    return Interval(r[key], r.get(f"{key}_lo"), r.get(f"{key}_hi"))


# -- the comparisons and the Pareto plot ---------------------------------------------------

def _pareto(runs: PoolRuns, out: Path, baseline: Row, lambdas: tuple[float, ...], learned: list[Row]) -> dict:
    """The comparisons at the learned gates' rates (:mod:`app.experiments.table1_comparisons`)
    and every family's sweep, written to ``pareto.csv`` and ``pareto.png``. The matched
    draws come first: the random gate's P is their mean rate."""
    learned_draws, random_draws = matched_draws(runs, learned[lambdas.index(0.5)])
    thresholds = _cached_thresholds(out / "thresholds.json")
    runs.not_made(2 * len(TARGET_RATES) - sum(len(v) for v in thresholds.values()))  # novelty may be unset
    curves, swept = swept_curves(runs, random_draws, thresholds)
    comparison = matched_comparison(learned_draws, random_draws, curves, swept)
    comparison_md = matched_md(comparison, learned_draws, random_draws, curves)
    sweep = sweep_comparison(runs, lambdas, learned, (learned_draws, random_draws))
    compared = sweep["sweep_comparison"]["rows"]
    _pareto_csv(out / "pareto.csv", baseline, learned, curves, (learned_draws, random_draws), compared)
    _plot(out / "pareto.png", baseline, lambdas, learned, curves, compared)
    return {"curves": {k: [(a, b, g) for a, b, g in v] for k, v in curves.items()}, "comparison": comparison,
            "comparison_md": comparison_md, **sweep,
            "paper": {"table": {f"{lam:g}": p for lam, p in PAPER.items()},
                      "autonomous_success": PAPER_AUTONOMOUS_SUCCESS}}


def _pareto_csv(path: Path, baseline: Row, learned: list[Row], curves: Curves, matched: tuple[list[Row], list[Row]],
                compared: list[dict]) -> None:
    """Every point of the plot, and the means the sweep comparison sets side by side."""
    with atomic_write(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", "gate", "interaction_rate", "success"])
        w.writerow(["autonomous", "never", baseline.summary["interaction_rate"], baseline.summary["success"]])
        for row in learned:
            w.writerow(["learned", row.gate, row.summary["interaction_rate"], row.summary["success"]])
        for fam, pts in curves.items():
            for a, b, g in pts:
                w.writerow([fam, g, a, b])
        for fam, rows in zip(("learned_draw", "random_matched_draw"), matched):
            for r in rows:
                w.writerow([fam, r.gate, r.summary["interaction_rate"], r.summary["success"]])
        for r in compared:
            for fam in ("learned", "random"):
                w.writerow([f"sweep_{fam}_mean", f"{r[fam]['gate']} (mean of {MATCHED_DRAWS} draws)",
                            r[fam]["interaction_rate"], r[fam]["success"]])
        for lam, p in PAPER.items():
            w.writerow(["paper", f"paper λ_h={lam:g}", p["interaction_rate"], p["success"]])
        w.writerow(["paper", "paper autonomous", 0.0, PAPER_AUTONOMOUS_SUCCESS])


_LABEL_AT = {0.0: (7, -11, "left"), 0.5: (-8, 0, "right"), 1.0: (-8, -9, "right"), 2.0: (-8, 0, "right"),
             4.0: (-8, 0, "right"), 8.0: (-8, -2, "right"), 16.0: (7, -9, "left")}
"""Where each learned point's label sits (offset in points, alignment), away from its neighbours."""
_PAPER_LABEL_AT = {0.0: (-6, -11, "right"), 0.5: (-6, 11, "right"), 1.0: (-8, 0, "right")}


def _plot(path: Path, baseline: Row, lambdas: tuple[float, ...], learned: list[Row], curves,
          compared: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.2, 5.0), dpi=120)
    styles = {"random": ("tab:gray", "o--"), "entropy": ("tab:orange", "s-"), "novelty": ("tab:green", "^-")}
    for fam, pts in curves.items():
        if pts:
            pts = sorted(pts)
            color, style = styles[fam]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, color=color, label=f"{fam} gate (swept)")
    if compared:
        ax.plot([r["random"]["interaction_rate"] for r in compared], [r["random"]["success"] for r in compared], "x",
                color="tab:gray", label=f"random at a learned gate's rate ({MATCHED_DRAWS} draws)")
    xs = [r.summary["interaction_rate"] for r in learned]
    ys = [r.summary["success"] for r in learned]
    ax.plot(xs, ys, "*-", color="tab:red", markersize=12, lw=1, label="learned gate (λ_h in order)")
    for lam, x, y in zip(lambdas, xs, ys):
        dx, dy, ha = _LABEL_AT.get(lam, (7, -10, "left"))
        ax.annotate(f"λ_h={lam:g}", (x, y), textcoords="offset points", xytext=(dx, dy), ha=ha, fontsize=7,
                    color="tab:red")
    px = [p["interaction_rate"] for p in PAPER.values()]
    py = [p["success"] for p in PAPER.values()]
    ax.plot(px, py, "D", mfc="none", mec="tab:purple", markersize=8, mew=1.5, ls="none", label="paper's learned gate")
    for lam, x, y in zip(PAPER, px, py):
        dx, dy, ha = _PAPER_LABEL_AT.get(lam, (7, 4, "left"))
        ax.annotate(f"paper λ_h={lam:g}", (x, y), textcoords="offset points", xytext=(dx, dy), ha=ha, fontsize=7,
                    color="tab:purple")
    ax.axhline(baseline.summary["success"], color="k", lw=0.8, ls=":", label="autonomous baseline")
    ax.axhline(PAPER_AUTONOMOUS_SUCCESS, color="tab:purple", lw=0.8, ls=":", label="paper's autonomous baseline")
    ax.set_xlabel("interaction rate (human actions / all actions)")
    ax.set_ylabel("success")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("Success against interaction rate (val)")
    fig.tight_layout()
    save_atomic(path, lambda f: fig.savefig(f, format="png"))
    plt.close(fig)
