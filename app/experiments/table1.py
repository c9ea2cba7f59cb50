"""The paper's Table I on askhelp's splits, and the success / interaction-rate Pareto plot.

Every row runs the same episodes with the same seeds (``select_episodes(split, n, seed)``)
through the headless runner, the frozen nav policy driving and the scripted expert
helping. Each run is cached under ``OUT/runs/<name>/`` with its spec, so an interrupted
table resumes and a finished one is rebuilt from the files.

Baselines are swept over their thresholds: ``random:P`` directly over P; the entropy and
novelty gates over thresholds placed at quantiles of their scores on train-split episodes,
so that each sweep point targets an interaction rate.
"""

from __future__ import annotations

import csv
import hashlib
import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from app import metrics
from app.atomic import atomic_write, save_atomic, write_text_atomic
from app.episode import EpisodeRun
from app.gates import DecidedGate, build_gate
from app.policy_api import Proposal
from app.progress import episode_progress, progress_bar
from app.runner import RunSpec, run_many
from app.scenarios.bundled import split_episodes
from app.scenarios.loader import Episode
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.takeover import TakeoverConfig
from policies.gate.checkpoint import default_gate_path
from policies.gate.gates import NOVELTY_STATS, NoveltyGate
from policies.nav.checkpoint import DEFAULT_CHECKPOINT

log = logging.getLogger(__name__)

LAMBDAS = (0.0, 0.5, 1.0)
RANDOM_RATES = (0.1, 0.25, 0.45, 0.7)
TARGET_RATES = (0.1, 0.3, 0.6)
"""Interaction rates the entropy and novelty thresholds aim at (set on train episodes)."""
MATCHED_DRAWS = 3
"""Independent draws of the gates' own coin flips in the matched comparison: on 200
episodes one random-gate run's success moves by about 0.05 between draws, as much as
the margin the comparison is about, so both the learned and the random gate are run
MATCHED_DRAWS times over the same episodes and seeds and compared on their means."""


def _shown(path: Path) -> str:
    """The checkpoint path relative to the working directory when it is below it, so the
    committed tables name ``policies/checkpoints/...`` rather than this machine's path."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


@dataclass
class Row:
    name: str
    gate: str
    summary: dict


def run_cached(name: str, gate: str, pool: list[Episode], episodes: int, seed: int, workers: int, out: Path,
               bar: tqdm, takeover: str = "per-step") -> Row:
    """One row's run, or its cached result; ``bar`` (the bar over all the table's runs)
    ticks either way. The spec that keys the cache names the takeover rules only when
    they are not the paper's per-step help, so Table I's cached runs stay valid."""
    folder = out / "runs" / name
    spec_file = folder / "spec.json"
    spec = {"agent": "nav", "gate": gate, "episodes": episodes, "seed": seed,
            "nav_sha1": hashlib.sha1(DEFAULT_CHECKPOINT.read_bytes()).hexdigest()}
    if gate.startswith("learned:"):  # a retrained checkpoint must not reuse the old run
        spec["checkpoint_sha1"] = hashlib.sha1(build_gate(gate, SimConfig()).path.read_bytes()).hexdigest()
    if takeover != "per-step":
        spec["takeover"] = takeover
    bar.set_postfix_str(name, refresh=False)
    if spec_file.exists() and json.loads(spec_file.read_text()) == spec and (folder / "summary.json").exists():
        log.debug("%s: cached in %s", name, folder)
        bar.update(1)
        return Row(name, gate, json.loads((folder / "summary.json").read_text()))
    with progress_bar(total=episodes, desc=name, leave=False) as episodes_bar:
        spec_run = RunSpec("nav", gate, SimConfig(), TakeoverConfig.parse(takeover))
        _, summary = run_many(pool, episodes, seed, spec_run, folder, workers=workers,
                              progress=episode_progress(episodes_bar))
    write_text_atomic(spec_file, json.dumps(spec))  # last: it marks the run as complete
    log.info(f"{name:>24}  success {summary['success']:.3f}  spl {summary['spl']:.3f}  "
             f"interaction {summary['interaction_rate']:.3f}")
    bar.update(1)
    return Row(name, gate, summary)


def calibrate_thresholds(episodes: int = 40, seed: int = 1) -> dict[str, list[float]]:
    """Thresholds at the (1 - r) quantiles of train-split scores, r in TARGET_RATES."""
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
    pool = split_episodes("train")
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


def _sweep_line(kind: str, rate: float, value: float, pts: list[tuple[float, float, str]]) -> str:
    if not math.isnan(value):
        return f"| {kind} (interpolated on its sweep) | {rate:.3f} | {value:.3f} |"
    lo = min(pts) if pts else None
    where = f"its sweep spans {lo[0]:.3f}–{max(pts)[0]:.3f}; at {lo[0]:.3f}: {lo[1]:.3f}" if lo else "not swept"
    return f"| {kind} (does not reach this rate on val) | — | — ({where}) |"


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


def _interpolate(points: list[tuple[float, float]], rate: float) -> float:
    pts = sorted(points)
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    if not (xs[0] <= rate <= xs[-1]):
        return math.nan
    return float(np.interp(rate, xs, ys))


def _run_count(sweeps: bool) -> int:
    """How many runs the table makes (the sweeps assume every threshold family is set)."""
    if not sweeps:
        return 1 + len(LAMBDAS)
    return 1 + len(LAMBDAS) + (MATCHED_DRAWS - 1) + MATCHED_DRAWS + len(RANDOM_RATES) + 2 * len(TARGET_RATES)


def build_table1(split: str = "val", episodes: int = 200, seed: int = 0, workers: int = 2,
                 out: Path = Path("results"), sweeps: bool = True) -> dict:
    with progress_bar(total=_run_count(sweeps), desc="table1 runs", unit="run") as bar:
        return _build_table1(split, episodes, seed, workers, out, sweeps, bar)


def _build_table1(split: str, episodes: int, seed: int, workers: int, out: Path, sweeps: bool, bar: tqdm) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    pool = split_episodes(split)
    baseline = run_cached("autonomous", "never", pool, episodes, seed, workers, out, bar)
    base_success = baseline.summary["success"]
    learned = [run_cached(f"learned-lh{lam:g}", f"learned:{_shown(default_gate_path(lam))}", pool, episodes, seed,
                          workers, out, bar) for lam in LAMBDAS]
    # -- Table I
    table = [{"lambda_h": "autonomous", "spl": baseline.summary["spl"], "success": base_success,
              "interaction_rate": baseline.summary["interaction_rate"], "xi": ""}]
    for lam, row in zip(LAMBDAS, learned):
        s = row.summary
        table.append({"lambda_h": lam, "spl": s["spl"], "success": s["success"],
                      "interaction_rate": s["interaction_rate"],
                      "xi": metrics.efficiency(s["success"], base_success, s["interaction_rate"])})
    with atomic_write(out / "table1.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["lambda_h", "spl", "success", "interaction_rate", "xi"])
        w.writeheader()
        for r in table:
            w.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items()})
    md = ["| λ_h | SPL ↑ | Success ↑ | Interaction rate ↓ | ξ ↑ |", "|---|---|---|---|---|"]
    for r in table[1:]:
        md.append(f"| {r['lambda_h']:g} | {r['spl']:.3f} | {r['success']:.3f} | {r['interaction_rate']:.3f} | "
                  f"{r['xi']:.3f} |")
    md.append(f"| autonomous | {table[0]['spl']:.3f} | {table[0]['success']:.3f} | "
              f"{table[0]['interaction_rate']:.3f} | — |")
    result = {"split": split, "episodes": episodes, "seed": seed, "table": table, "table_md": "\n".join(md)}
    if sweeps:
        result.update(_pareto(pool, episodes, seed, workers, out, baseline, learned, bar))
    write_text_atomic(out / "table1.md", result["table_md"] + "\n\n" + result.get("comparison_md", "") + "\n")
    write_text_atomic(out / "table1.json", json.dumps(result, indent=2, default=float) + "\n")
    return result


def _mean(rows: list[Row], key: str) -> float:
    return metrics.mean(r.summary[key] for r in rows)


def _each(rows: list[Row], key: str) -> str:
    return ", ".join(f"{r.summary[key]:.3f}" for r in rows)


def _draw_list(rows: list[Row]) -> list[dict]:
    return [{"gate": r.gate, "interaction_rate": r.summary["interaction_rate"], "success": r.summary["success"]}
            for r in rows]


def _pareto(pool, episodes, seed, workers, out: Path, baseline: Row, learned: list[Row], bar: tqdm) -> dict:
    # The comparison at the learned lambda_h = 0.5 gate's own interaction rate comes first.
    mid_row = learned[LAMBDAS.index(0.5)]
    learned_draws = [mid_row] + [run_cached(f"learned-lh0.5-draw{k}", f"{mid_row.gate}:draw={k}", pool, episodes,
                                            seed, workers, out, bar) for k in range(1, MATCHED_DRAWS)]
    rate = _mean(learned_draws, "interaction_rate")
    p = f"{rate:.3f}"  # the random gate's probability, as its spec and the table print it
    random_draws = [run_cached("random-matched" if k == 0 else f"random-matched-draw{k}",
                         f"random:{p}" if k == 0 else f"random:{p}:draw={k}", pool, episodes, seed, workers, out, bar)
                    for k in range(MATCHED_DRAWS)]
    thresholds = _cached_thresholds(out / "thresholds.json")
    bar.total -= 2 * len(TARGET_RATES) - sum(len(v) for v in thresholds.values())  # novelty may be unset
    bar.refresh()
    curves: dict[str, list[tuple[float, float, str]]] = {"random": [], "entropy": [], "novelty": []}
    curves["random"].append((_mean(random_draws, "interaction_rate"), _mean(random_draws, "success"),
                             f"random:{p} (mean of {MATCHED_DRAWS} draws)"))
    for q in RANDOM_RATES:
        r = run_cached(f"random-{q:g}", f"random:{q:g}", pool, episodes, seed, workers, out, bar)
        curves["random"].append((r.summary["interaction_rate"], r.summary["success"], r.gate))
    for kind in ("entropy", "novelty"):
        for t in thresholds.get(kind, []):
            r = run_cached(f"{kind}-{t:g}", f"{kind}:{t:g}", pool, episodes, seed, workers, out, bar)
            curves[kind].append((r.summary["interaction_rate"], r.summary["success"], r.gate))
    comparison = {
        "draws": MATCHED_DRAWS,
        "learned_lh0.5": {"interaction_rate": rate, "success": _mean(learned_draws, "success"),
                          "draws": _draw_list(learned_draws)},
        "random_matched": {"gate": f"random:{p}", "interaction_rate": _mean(random_draws, "interaction_rate"),
                           "success": _mean(random_draws, "success"),
                           "draws": _draw_list(random_draws)},
        "entropy_interpolated_success": _interpolate([(a, b) for a, b, _ in curves["entropy"]], rate),
        "novelty_interpolated_success": _interpolate([(a, b) for a, b, _ in curves["novelty"]], rate),
    }
    comparison["learned_minus_random"] = comparison["learned_lh0.5"]["success"] - comparison["random_matched"]["success"]
    n = MATCHED_DRAWS
    cmd = [f"| gate at the learned λ_h=0.5 rate | interaction rate | success (mean of {n} draws) | each draw |",
           "|---|---|---|---|",
           (f"| learned λ_h=0.5 | {rate:.3f} | {comparison['learned_lh0.5']['success']:.3f} | "
            f"{_each(learned_draws, 'success')} |"),
           (f"| random:{p} | {comparison['random_matched']['interaction_rate']:.3f} | "
            f"{comparison['random_matched']['success']:.3f} | {_each(random_draws, 'success')} |"),
           _sweep_line("entropy", rate, comparison["entropy_interpolated_success"], curves["entropy"]) + " — |",
           _sweep_line("novelty", rate, comparison["novelty_interpolated_success"], curves["novelty"]) + " — |"]
    with atomic_write(out / "pareto.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", "gate", "interaction_rate", "success"])
        w.writerow(["autonomous", "never", baseline.summary["interaction_rate"], baseline.summary["success"]])
        for lam, row in zip(LAMBDAS, learned):
            w.writerow(["learned", row.gate, row.summary["interaction_rate"], row.summary["success"]])
        for fam, pts in curves.items():
            for a, b, g in pts:
                w.writerow([fam, g, a, b])
        for fam, rows in (("learned_draw", learned_draws), ("random_matched_draw", random_draws)):
            for r in rows:
                w.writerow([fam, r.gate, r.summary["interaction_rate"], r.summary["success"]])
    _plot(out / "pareto.png", baseline, learned, curves)
    return {"curves": {k: [(a, b, g) for a, b, g in v] for k, v in curves.items()}, "comparison": comparison,
            "comparison_md": "\n".join(cmd)}


def _plot(path: Path, baseline: Row, learned: list[Row], curves) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.6), dpi=120)
    styles = {"random": ("tab:gray", "o--"), "entropy": ("tab:orange", "s-"), "novelty": ("tab:green", "^-")}
    for fam, pts in curves.items():
        if pts:
            pts = sorted(pts)
            color, style = styles[fam]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, color=color, label=f"{fam} gate (swept)")
    xs = [r.summary["interaction_rate"] for r in learned]
    ys = [r.summary["success"] for r in learned]
    ax.plot(xs, ys, "*", color="tab:red", markersize=14, label="learned gate")
    for k, (lam, x, y) in enumerate(zip(LAMBDAS, xs, ys)):  # alternate sides: neighbours may sit close
        ax.annotate(f"λ_h={lam:g}", (x, y), textcoords="offset points", xytext=(8, -16) if k % 2 == 0 else (-30, 10),
                    fontsize=8)
    ax.axhline(baseline.summary["success"], color="k", lw=0.8, ls=":", label="autonomous baseline")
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
