"""The paper's Table I on askhelp's splits, and the success / interaction-rate Pareto plot.

Every row runs the same episodes with the same seeds (``select_episodes(split, n, seed)``)
through the headless runner, the frozen nav policy driving and the scripted expert
helping. Each run is cached under ``OUT/runs/<name>/`` with its spec, so an interrupted
table resumes and a finished one is rebuilt from the files.

Baselines are swept over their thresholds: ``random:P`` directly over P; the entropy and
novelty gates over thresholds placed at quantiles of their scores on train-split episodes,
so that each sweep point targets an interaction rate.

The λ_h sweep (SWEEP_LAMBDAS, gates trained with the shipped PPO settings on train) adds a
Table I row per checkpoint present, a comparison with random help at each learned gate's
own rate wherever that rate is at most COMPARE_RATE, and whether the interaction rate falls
monotonically with λ_h.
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

from app.episode.loop import EpisodeRun
from app.measures import metrics
from app.measures.intervals import (
    Episodes,
    Interval,
    bootstrap_reading,
    bootstrap_readings,
    paired_difference,
    run_interval,
)
from app.roles.gates import DecidedGate, build_gate
from app.roles.protocols import Proposal
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import split_episodes
from app.scenarios.loader import Episode
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic
from app.tools.progress import episode_progress, progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.gate.checkpoint import default_gate_path
from policies.gate.gates import NOVELTY_STATS, NoveltyGate
from policies.nav.checkpoint import DEFAULT_CHECKPOINT
from policies.resources import shown_path

log = logging.getLogger(__name__)

LAMBDAS = (0.0, 0.5, 1.0)
SWEEP_LAMBDAS = (2.0, 4.0, 8.0, 16.0)
"""The λ_h sweep to the paper's low interaction rates: a Table I row each, after LAMBDAS, when
its checkpoint (``default_gate_path``) exists."""
RANDOM_RATES = (0.1, 0.25, 0.45, 0.7)
TARGET_RATES = (0.1, 0.3, 0.6)
"""Interaction rates the entropy and novelty thresholds aim at (set on train episodes)."""
MATCHED_DRAWS = 3
"""Independent draws of the gates' own coin flips in the matched comparison: on 200
episodes one random-gate run's success moves by about 0.05 between draws, as much as
the margin the comparison is about, so both the learned and the random gate are run
MATCHED_DRAWS times over the same episodes and seeds and compared on their means."""
COMPARE_RATE = 0.30
"""The sweep comparison covers every learned gate whose mean interaction rate over its
MATCHED_DRAWS draws is at most this."""
SCREEN_RATE = 0.35
"""A learned gate whose Table I run asks above this is not drawn again: its rate moves by
about 0.005 between draws, so its mean cannot come down to COMPARE_RATE."""
PAPER = {0.0: {"spl": 0.944, "success": 0.959, "interaction_rate": 0.714},
         0.5: {"spl": 0.786, "success": 0.906, "interaction_rate": 0.300},
         1.0: {"spl": 0.510, "success": 0.622, "interaction_rate": 0.126}}
"""The paper's Table I (its own environment), beside ours on the plot."""
PAPER_AUTONOMOUS_SUCCESS = 0.523


@dataclass
class Row:
    name: str
    gate: str
    summary: dict
    folder: Path | None = None
    """The run's folder (its ``episodes.csv``), for the intervals over its episodes."""

    def episodes(self) -> Episodes:
        return Episodes.read(self.folder)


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
        return Row(name, gate, json.loads((folder / "summary.json").read_text()), folder)
    with progress_bar(total=episodes, desc=name, leave=False) as episodes_bar:
        spec_run = RunSpec("nav", gate, SimConfig(), TakeoverConfig.parse(takeover))
        _, summary = run_many(pool, episodes, seed, spec_run, folder, workers=workers,
                              progress=episode_progress(episodes_bar))
    write_text_atomic(spec_file, json.dumps(spec))  # last: it marks the run as complete
    log.info(f"{name:>24}  success {summary['success']:.3f}  spl {summary['spl']:.3f}  "
             f"interaction {summary['interaction_rate']:.3f}")
    bar.update(1)
    return Row(name, gate, summary, folder)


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
    lambdas = _lambdas()
    with progress_bar(total=_run_count(sweeps, len(lambdas)), desc="table1 runs", unit="run") as bar:
        return _build_table1(split, episodes, seed, workers, out, sweeps, bar, lambdas)


def _build_table1(split: str, episodes: int, seed: int, workers: int, out: Path, sweeps: bool, bar: tqdm,
                  lambdas: tuple[float, ...]) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    pool = split_episodes(split)
    baseline = run_cached("autonomous", "never", pool, episodes, seed, workers, out, bar)
    base_success = baseline.summary["success"]
    learned = [run_cached(f"learned-lh{lam:g}", f"learned:{shown_path(default_gate_path(lam))}", pool, episodes, seed,
                          workers, out, bar) for lam in lambdas]
    # -- Table I
    table = [{"lambda_h": "autonomous", **_row_figures(baseline), "xi": "", "xi_lo": "", "xi_hi": ""}]
    for lam, row in zip(lambdas, learned):
        s = row.summary
        xi = _xi_interval(row, baseline)
        table.append({"lambda_h": lam, **_row_figures(row),
                      "xi": metrics.efficiency(s["success"], base_success, s["interaction_rate"]),
                      "xi_lo": xi.lo, "xi_hi": xi.hi})
    with atomic_write(out / "table1.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=TABLE_FIELDS)
        w.writeheader()
        for r in table:
            w.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items()})
    md = ["| λ_h | SPL ↑ | Success ↑ | Interaction rate ↓ | ξ ↑ |", "|---|---|---|---|---|"]
    for r in table[1:]:
        md.append(f"| {r['lambda_h']:g} | {_iv(r, 'spl').text()} | {_iv(r, 'success').text()} | "
                  f"{_iv(r, 'interaction_rate').text()} | {_iv(r, 'xi').text()} |")
    md.append(f"| autonomous | {_iv(table[0], 'spl').text()} | {_iv(table[0], 'success').text()} | "
              f"{table[0]['interaction_rate']:.3f} | — |")
    md += ["", INTERVALS_MD]
    result = {"split": split, "episodes": episodes, "seed": seed, "table": table, "table_md": "\n".join(md),
              "intervals": INTERVALS_NOTE}
    result["monotonic"] = monotonic_rates(lambdas, [r.summary["interaction_rate"] for r in learned])
    result["monotonic_md"] = _monotonic_md(result["monotonic"])
    if sweeps:
        result.update(_pareto(pool, episodes, seed, workers, out, baseline, lambdas, learned, bar))
        text = "\n\n".join([result["table_md"], result["comparison_md"], result["sweep_comparison_md"],
                             result["monotonic_md"]])
    else:
        text = result["table_md"] + "\n\n" + result["monotonic_md"]
    write_text_atomic(out / "table1.md", text + "\n")
    write_text_atomic(out / "table1.json", json.dumps(result, indent=2, default=float) + "\n")
    return result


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

def _mean(rows: list[Row], key: str) -> float:
    return metrics.mean(r.summary[key] for r in rows)


def _each(rows: list[Row], key: str) -> str:
    return ", ".join(f"{r.summary[key]:.3f}" for r in rows)


def signed(x: float) -> str:
    """A difference with its sign, and none where it is zero to the digits shown."""
    return f"{x:+.3f}" if round(x, 3) != 0 else "0.000"


def _each_drawn(draws: list[dict]) -> str:
    return ", ".join(f"{d['success']:.3f}" for d in draws)


def _draw_list(rows: list[Row]) -> list[dict]:
    return [{"gate": r.gate, "interaction_rate": r.summary["interaction_rate"], "success": r.summary["success"]}
            for r in rows]


def _sd(values: list[float]) -> float:
    return float(np.std(values, ddof=1)) if len(values) > 1 else math.nan


def _compared(lam: float, learned_draws: list[Row], random_draws: list[Row]) -> dict:
    """One row of the sweep comparison: the means over the draws, learned − random, and the
    standard error of that difference from the spread between draws (unpaired: the learned
    and the random draws are independent streams of coin flips)."""
    n = len(learned_draws)
    ls = [r.summary["success"] for r in learned_draws]
    rs = [r.summary["success"] for r in random_draws]
    return {"lambda_h": lam,
            "learned": {"gate": learned_draws[0].gate, "interaction_rate": _mean(learned_draws, "interaction_rate"),
                        "success": metrics.mean(ls), "draws": _draw_list(learned_draws)},
            "random": {"gate": random_draws[0].gate, "interaction_rate": _mean(random_draws, "interaction_rate"),
                       "success": metrics.mean(rs), "draws": _draw_list(random_draws)},
            "learned_minus_random": round(metrics.mean(ls) - metrics.mean(rs), 12) + 0.0,  # no -0.0 from rounding
            "se": math.sqrt(_sd(ls) ** 2 / n + _sd(rs) ** 2 / len(rs)), **_paired(learned_draws, random_draws)}


def _paired_text(r: dict) -> str:
    if r.get("learned_minus_random_lo") is None:
        return "—"
    return Interval(None, r["learned_minus_random_lo"], r["learned_minus_random_hi"]).text(sign=True).removeprefix("— ")


def _paired(learned_draws: list[Row], random_draws: list[Row]) -> dict:
    """The 95 % interval of learned − random success over episodes, paired over the same
    episodes, each gate's draws pooled per episode (runs without their files: none)."""
    if any(r.folder is None for r in learned_draws + random_draws):
        return {}
    iv = paired_difference([r.episodes() for r in learned_draws], [r.episodes() for r in random_draws], "success")
    return {"learned_minus_random_lo": iv.lo, "learned_minus_random_hi": iv.hi}


def _sweep_comparison(pool, episodes, seed, workers, out: Path, lambdas: tuple[float, ...], learned: list[Row],
                      mid: tuple[list[Row], list[Row]], bar: tqdm) -> dict:
    """Every learned gate against random help at its own rate (the mean of its draws), where
    that rate is at most COMPARE_RATE; λ_h = 0.5 reuses the runs of the comparison above."""
    rows, left_out = [], []
    for lam, first in zip(lambdas, learned):
        if lam == 0.5:
            learned_draws, random_draws = mid
        elif first.summary["interaction_rate"] > SCREEN_RATE:
            bar.total -= 2 * MATCHED_DRAWS - 1
            bar.refresh()
            left_out.append({"lambda_h": lam, "interaction_rate": first.summary["interaction_rate"], "draws": 1})
            continue
        else:
            learned_draws = [first] + [run_cached(f"learned-lh{lam:g}-draw{k}", f"{first.gate}:draw={k}", pool,
                                                  episodes, seed, workers, out, bar) for k in range(1, MATCHED_DRAWS)]
            p = f"{_mean(learned_draws, 'interaction_rate'):.3f}"
            random_draws = [run_cached(f"random-at-lh{lam:g}" + (f"-draw{k}" if k else ""),
                                       f"random:{p}" + (f":draw={k}" if k else ""), pool, episodes, seed, workers,
                                       out, bar) for k in range(MATCHED_DRAWS)]
        row = _compared(lam, learned_draws, random_draws)
        if row["learned"]["interaction_rate"] <= COMPARE_RATE:
            rows.append(row)
        else:
            left_out.append({"lambda_h": lam, "interaction_rate": row["learned"]["interaction_rate"],
                             "draws": len(learned_draws)})
    n = MATCHED_DRAWS
    md = [f"Every learned gate asking at most {COMPARE_RATE:.2f} of the time (mean of {n} draws) against random "
          f"help at its own rate ({n} draws each); SE: standard error of the difference of the means, "
          f"√(s_L²/{n} + s_R²/{n}) with s the standard deviation of success over each gate's {n} draws.",
          "",
          f"95 % interval: learned − random paired over the same episodes, each gate's {n} draws pooled per "
          f"episode (bootstrap over episodes, 10,000 resamples, seed 0; the SE covers the draws, the interval the "
          f"episodes).",
          "",
          "| λ_h | learned rate | learned success (mean) | each draw | random gate | random rate | "
          "random success (mean) | each draw | learned − random | SE | 95 % interval (paired) |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lrn, rnd = r["learned"], r["random"]
        md.append(f"| {r['lambda_h']:g} | {lrn['interaction_rate']:.3f} | {lrn['success']:.3f} | "
                  f"{_each_drawn(lrn['draws'])} | {rnd['gate']} | "
                  f"{rnd['interaction_rate']:.3f} | {rnd['success']:.3f} | "
                  f"{_each_drawn(rnd['draws'])} | "
                  f"{signed(r['learned_minus_random'])} | {r['se']:.3f} | "
                  f"{_paired_text(r)} |")
    if left_out:
        md.append("")
        md.append(f"Not compared (asking above {COMPARE_RATE:.2f}): " + "; ".join(
            f"λ_h={x['lambda_h']:g} at {x['interaction_rate']:.3f}"
            + (" (one run)" if x["draws"] == 1 else f" (mean of {x['draws']} draws)") for x in left_out) + ".")
    return {"sweep_comparison": {"draws": n, "max_rate": COMPARE_RATE, "rows": rows, "not_compared": left_out,
                                 "se": "sqrt(var_learned/n + var_random/n), sample variances (ddof=1) of success "
                                       "over each gate's n draws"},
            "sweep_comparison_md": "\n".join(md)}


def _pareto(pool, episodes, seed, workers, out: Path, baseline: Row, lambdas: tuple[float, ...], learned: list[Row],
            bar: tqdm) -> dict:
    # The comparison at the learned lambda_h = 0.5 gate's own interaction rate comes first.
    mid_row = learned[lambdas.index(0.5)]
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
    swept: dict[str, list[Row]] = {"entropy": [], "novelty": []}
    for kind in ("entropy", "novelty"):
        for t in thresholds.get(kind, []):
            r = run_cached(f"{kind}-{t:g}", f"{kind}:{t:g}", pool, episodes, seed, workers, out, bar)
            curves[kind].append((r.summary["interaction_rate"], r.summary["success"], r.gate))
            swept[kind].append(r)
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
    for key, value in _matched_intervals(learned_draws, random_draws, swept).items():
        if isinstance(value, dict):
            comparison[key].update(value)
        else:
            comparison[key] = value
    n = MATCHED_DRAWS
    lrn, rnd = comparison["learned_lh0.5"], comparison["random_matched"]
    cmd = [f"| gate at the learned λ_h=0.5 rate | interaction rate | success (mean of {n} draws) | each draw | "
           f"learned − this gate (paired over episodes) |",
           "|---|---|---|---|---|",
           (f"| learned λ_h=0.5 | {rate:.3f} | {_iv(lrn, 'success').text()} | "
            f"{_each(learned_draws, 'success')} | — |"),
           (f"| random:{p} | {rnd['interaction_rate']:.3f} | "
            f"{_iv(rnd, 'success').text()} | {_each(random_draws, 'success')} | "
            f"{_iv(comparison, 'learned_minus_random').text(sign=True)} |")]
    for kind in ("entropy", "novelty"):
        value = comparison[f"{kind}_interpolated_success"]
        line = _sweep_line(kind, rate, value, curves[kind])
        if not math.isnan(value):  # its interpolated success, re-read on every resample, with its interval
            line = line.rsplit(" | ", 1)[0] + f" | {_iv(comparison, f'{kind}_interpolated_success').text()} |"
        diff = comparison[f"learned_minus_{kind}"]
        cmd.append(line + " — | " + ("— |" if diff is None else f"{_iv(comparison, f'learned_minus_{kind}').text(sign=True)} |"))
    cmd += ["", f"Intervals: 95 % bootstrap over episodes, each gate's {n} draws pooled per episode (its mean over "
                f"the draws); the differences paired over the same episodes; entropy and novelty re-read off their "
                f"sweeps at the learned gate's rate on every resample."]
    sweep = _sweep_comparison(pool, episodes, seed, workers, out, lambdas, learned, (learned_draws, random_draws),
                              bar)
    with atomic_write(out / "pareto.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", "gate", "interaction_rate", "success"])
        w.writerow(["autonomous", "never", baseline.summary["interaction_rate"], baseline.summary["success"]])
        for row in learned:
            w.writerow(["learned", row.gate, row.summary["interaction_rate"], row.summary["success"]])
        for fam, pts in curves.items():
            for a, b, g in pts:
                w.writerow([fam, g, a, b])
        for fam, rows in (("learned_draw", learned_draws), ("random_matched_draw", random_draws)):
            for r in rows:
                w.writerow([fam, r.gate, r.summary["interaction_rate"], r.summary["success"]])
        for r in sweep["sweep_comparison"]["rows"]:  # the means the sweep comparison sets side by side
            for fam in ("learned", "random"):
                w.writerow([f"sweep_{fam}_mean", f"{r[fam]['gate']} (mean of {MATCHED_DRAWS} draws)",
                            r[fam]["interaction_rate"], r[fam]["success"]])
        for lam, p in PAPER.items():
            w.writerow(["paper", f"paper λ_h={lam:g}", p["interaction_rate"], p["success"]])
        w.writerow(["paper", "paper autonomous", 0.0, PAPER_AUTONOMOUS_SUCCESS])
    _plot(out / "pareto.png", baseline, lambdas, learned, curves, sweep["sweep_comparison"]["rows"])
    return {"curves": {k: [(a, b, g) for a, b, g in v] for k, v in curves.items()}, "comparison": comparison,
            "comparison_md": "\n".join(cmd), **sweep,
            "paper": {"table": {f"{lam:g}": p for lam, p in PAPER.items()},
                      "autonomous_success": PAPER_AUTONOMOUS_SUCCESS}}


def _matched_intervals(learned_draws: list[Row], random_draws: list[Row], swept: dict[str, list[Row]]) -> dict:
    """The matched comparison's intervals: each gate's success (its draws pooled per
    episode), learned − random paired over the same episodes, and each swept family's
    success interpolated at the learned gate's rate (both re-read on every resample, all
    runs resampled on the same episodes) with learned − it."""
    lrn, rnd = [r.episodes() for r in learned_draws], [r.episodes() for r in random_draws]
    ls, rs = run_interval(lrn, "success"), run_interval(rnd, "success")
    diff = paired_difference(lrn, rnd, "success")
    out = {"learned_minus_random_lo": diff.lo, "learned_minus_random_hi": diff.hi}
    for key, iv in (("learned_lh0.5", ls), ("random_matched", rs)):
        out[key] = {"success_lo": iv.lo, "success_hi": iv.hi}
    for kind, rows in swept.items():
        runs = {"learned": lrn, **{f"{kind}{k}": r.episodes() for k, r in enumerate(rows)}}

        def at_rate(f, rows=rows, kind=kind):
            v = _interpolate([(f[f"{kind}{k}"]["interaction_rate"], f[f"{kind}{k}"]["success"])
                              for k in range(len(rows))], f["learned"]["interaction_rate"])
            return None if math.isnan(v) else v

        if not rows:
            out.update({f"{kind}_interpolated_success_lo": None, f"{kind}_interpolated_success_hi": None,
                        f"learned_minus_{kind}": None})
            continue
        read = bootstrap_readings({"at": at_rate, "minus": lambda f, at=at_rate: None if at(f) is None else
                                   f["learned"]["success"] - at(f)}, runs, ("success", "interaction_rate"))
        at, minus = read["at"], read["minus"]
        out.update({f"{kind}_interpolated_success_lo": at.lo, f"{kind}_interpolated_success_hi": at.hi,
                    f"{kind}_interpolated_success_unreached": at.unreached,
                    f"learned_minus_{kind}": minus.value, f"learned_minus_{kind}_lo": minus.lo,
                    f"learned_minus_{kind}_hi": minus.hi, f"learned_minus_{kind}_unreached": minus.unreached})
    return out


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
